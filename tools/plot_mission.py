#!/usr/bin/env python3
"""Plots of one SIL mission (the output folder of `snbv_sil mission --out DIR`).

    tools/plot_mission.py DIR

Reads DIR/summary.json, DIR/timeseries.csv, DIR/views.csv and DIR/scene.json and writes
    DIR/roi.png          ROI reconstruction progress and ROI-to-full ratio over time
    DIR/directivity.png  perspective directivity of the selected views on the paper's bins
    DIR/trajectory.png   top-down flight over the floor plan: target(s), chosen views and
                         their RGB frusta, coloured by mode (search / acquisition)
    DIR/mission.png      the three together with the summary figures
Needs python3-matplotlib (Debian); exits with status 3 and a message when it is missing.
"""

import csv
import json
import math
import os
import sys

EXIT_NO_MATPLOTLIB = 3

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon, Rectangle, Wedge
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D
except ImportError:  # pragma: no cover - depends on the machine
    plt = None

MODE_COLOURS = {"search": "#2b7bba", "acquisition": "#e8710a", "done": "#6a6a6a"}
PLANNER_NAMES = {"snbv": "S-NBV", "rhnbv": "RH-NBV", "frontier": "Frontier"}
BINS = [(-1.0, -0.5), (-0.5, 0.0), (0.0, 0.5), (0.5, 1.0)]
BIN_LABELS = ["[−1, −0.5)", "[−0.5, 0)", "[0, 0.5)", "[0.5, 1]"]
TARGET_COLOURS = ["#d62728", "#9467bd", "#2ca02c", "#8c564b"]
CLASS_COLOURS = {
    "background": "#c9c3b8",
    "person": "#d62728",
    "chair": "#b8a27a",
    "couch": "#a58f6b",
    "dining table": "#a7865a",
    "refrigerator": "#8fa9bf",
    "sink": "#93b7c7",
    "oven": "#9e9e9e",
    "microwave": "#a9a9a9",
    "bed": "#b9a2a2",
    "tv": "#707070",
    "potted plant": "#7fae7f",
    "toilet": "#b5c7d3",
}


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(row, key, default=float("nan")):
    v = row.get(key, "")
    try:
        return float(v) if v != "" else default
    except ValueError:
        return default


def load(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    scene = None
    scene_path = os.path.join(run_dir, "scene.json")
    if os.path.exists(scene_path):
        with open(scene_path) as f:
            scene = json.load(f)
    ts = read_csv(os.path.join(run_dir, "timeseries.csv"))
    views = read_csv(os.path.join(run_dir, "views.csv"))
    return summary, scene, ts, views


def target_names(summary, scene):
    n = int(summary.get("targets", 0))
    if scene and scene.get("targets"):
        return [t["class"] for t in scene["targets"]][:n] + ["target %d" % (k + 1) for k in range(len(scene["targets"]), n)]
    return ["target %d" % (k + 1) for k in range(n)]


def title_of(summary):
    planner = PLANNER_NAMES.get(summary.get("planner", ""), summary.get("planner", "?"))
    return "%s · %s · seed %s" % (summary.get("mission", "?"), planner, summary.get("seed", "?"))


def mode_spans(ts):
    """[(t0, t1, mode)] of the time series' mode column."""
    spans = []
    prev_t = 0.0
    for row in ts:
        t, mode = num(row, "t_s"), row.get("mode", "search")
        if spans and spans[-1][2] == mode:
            spans[-1][1] = t
        else:
            spans.append([prev_t, t, mode])
        prev_t = t
    return spans


def shade_modes(ax, ts):
    for t0, t1, mode in mode_spans(ts):
        if mode == "acquisition":
            ax.axvspan(t0, t1, color=MODE_COLOURS["acquisition"], alpha=0.10, lw=0)


def mark_detections(ax, summary, names):
    for k, t in enumerate(summary.get("time_to_detection_s", [])):
        if t is not None and t >= 0:
            ax.axvline(t, color=TARGET_COLOURS[k % len(TARGET_COLOURS)], ls=":", lw=1.2)
            ax.annotate("%s found\n%.0f s" % (names[k], t), xy=(t, 0.98), xycoords=("data", "axes fraction"),
                        xytext=(3, -2), textcoords="offset points", va="top", fontsize=8,
                        color=TARGET_COLOURS[k % len(TARGET_COLOURS)])


def plot_series(ax, summary, scene, ts, key, ylabel, title):
    names = target_names(summary, scene)
    t = [num(r, "t_s") for r in ts]
    shade_modes(ax, ts)
    for k in range(int(summary.get("targets", 0))):
        y = [num(r, "%s_%d" % (key, k)) for r in ts]
        ax.plot(t, y, color=TARGET_COLOURS[k % len(TARGET_COLOURS)], lw=2, label=names[k])
    mark_detections(ax, summary, names)
    ax.set_xlabel("simulated time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=11)
    ax.set_xlim(0, max(t) if t else 1)
    ax.set_ylim(0, 1.02 if key == "roi_progress" else max(0.05, 1.15 * max([num(r, "%s_%d" % (key, k)) for r in ts
                                                                              for k in range(int(summary.get("targets", 0)))] or [0.05])))
    ax.grid(alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    handles.append(Rectangle((0, 0), 1, 1, color=MODE_COLOURS["acquisition"], alpha=0.2))
    labels.append("acquisition mode")
    ax.legend(handles, labels, loc="lower right", fontsize=8, framealpha=0.9)


def plot_directivity(ax, summary, views):
    counts = {m: [0, 0, 0, 0] for m in ("search", "acquisition")}
    for v in views:
        d = num(v, "directivity")
        if math.isnan(d):
            continue
        b = 0 if d < -0.5 else 1 if d < 0.0 else 2 if d < 0.5 else 3
        counts["acquisition" if v.get("mode") == "acquisition" else "search"][b] += 1
    total = sum(sum(c) for c in counts.values())
    if total == 0:  # no views.csv: the summary's histogram
        counts["search"] = list(summary.get("directivity_histogram", [0, 0, 0, 0]))
        total = sum(counts["search"])
    x = range(4)
    bottom = [0.0] * 4
    for mode in ("search", "acquisition"):
        frac = [c / total if total else 0.0 for c in counts[mode]]
        if any(frac):
            ax.bar(x, frac, bottom=bottom, color=MODE_COLOURS[mode], width=0.7, label=mode, edgecolor="white")
        bottom = [b + f for b, f in zip(bottom, frac)]
    for i, b in enumerate(bottom):
        ax.text(i, b + 0.015, "%.0f%%" % (100 * b), ha="center", va="bottom", fontsize=9)
    ax.set_xticks(list(x))
    ax.set_xticklabels(BIN_LABELS)
    ax.set_ylim(0, max(bottom + [0.1]) * 1.18)
    ax.set_xlabel("perspective directivity $D_{tgt}$ (eq. 9)")
    ax.set_ylabel("fraction of selected views")
    ax.set_title("directivity: mean %.2f ± %.2f over %d views" % (summary.get("directivity_mean", 0.0),
                                                                 summary.get("directivity_std", 0.0), total), fontsize=11)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")


def draw_floor_plan(ax, scene):
    lo, hi = scene["room"]["min"], scene["room"]["max"]
    ax.add_patch(Rectangle((lo[0], lo[1]), hi[0] - lo[0], hi[1] - lo[1], facecolor="#faf8f4", edgecolor="none", zorder=0))
    target_instances = {(t["class"], t["instance"]) for t in scene.get("targets", [])}
    # Tall things last, so a table top covers the floor clutter under it.
    objects = sorted(scene.get("objects", []), key=lambda o: (not o.get("shell", False), o.get("z_max", 0.0)))
    for o in objects:
        is_target = (o["class"], o["instance"]) in target_instances
        colour = "#4a4a4a" if o.get("shell") else CLASS_COLOURS.get(o["class"], "#b0a89c")
        for part in o.get("parts", []):
            if len(part["xy"]) < 3:
                continue
            z0, z1 = part["z"]
            if z0 > hi[2] - 0.05 and not o.get("shell"):  # on the ceiling: not in the way
                continue
            # Lower parts lighter: the floor clutter stays readable under furniture.
            alpha = 1.0 if o.get("shell") else 0.45 + 0.5 * min(1.0, max(0.0, z1 / max(hi[2], 1e-6)))
            ax.add_patch(Polygon(part["xy"], closed=True, facecolor=colour, alpha=alpha,
                                 edgecolor="#d62728" if is_target else "#5e5a52", lw=1.6 if is_target else 0.4,
                                 zorder=2 if is_target else 1))
    for k, t in enumerate(scene.get("targets", [])):
        c = TARGET_COLOURS[k % len(TARGET_COLOURS)]
        rmin, rmax = t["roi_min"], t["roi_max"]
        ax.add_patch(Rectangle((rmin[0], rmin[1]), rmax[0] - rmin[0], rmax[1] - rmin[1], fill=False, ls="--",
                               lw=1.2, edgecolor=c, zorder=3))
        ax.plot([t["p"][0]], [t["p"][1]], marker="*", ms=16, color=c, mec="white", mew=1.0, zorder=9)
        near_top = t["p"][1] > hi[1] - 1.0  # keep the label off the wall
        ax.annotate("%s %d" % (t["class"], k + 1), (t["p"][0], t["p"][1]), xytext=(8, -16 if near_top else 8),
                    textcoords="offset points", fontsize=9, color=c, weight="bold", zorder=9,
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.7))
    ax.set_xlim(lo[0] - 0.3, hi[0] + 0.3)
    ax.set_ylim(lo[1] - 0.3, hi[1] + 0.3)


def plot_trajectory(ax, summary, scene, ts, views):
    if scene:
        draw_floor_plan(ax, scene)
        hfov = math.radians(scene.get("camera", {}).get("rgb_hfov_deg", 68.0))
        start = scene.get("start", {}).get("p")
    else:
        hfov, start = math.radians(68.0), None
    # The flown path, coloured by mode.
    pts = [(num(r, "x_m"), num(r, "y_m")) for r in ts]
    modes = [r.get("mode", "search") for r in ts]
    if len(pts) >= 2:
        segs = [[pts[i], pts[i + 1]] for i in range(len(pts) - 1)]
        cols = [MODE_COLOURS.get(modes[i + 1], "#333333") for i in range(len(pts) - 1)]
        ax.add_collection(LineCollection(segs, colors=cols, linewidths=2.0, zorder=5, alpha=0.9))
    # The chosen views and their RGB frusta (horizontal field of view, drawn 0.9 m long).
    reach = 0.9
    for v in views:
        x, y, yaw = num(v, "x_m"), num(v, "y_m"), num(v, "yaw_rad")
        c = MODE_COLOURS.get(v.get("mode"), "#333333")
        ax.add_patch(Wedge((x, y), reach, math.degrees(yaw - hfov / 2), math.degrees(yaw + hfov / 2), facecolor=c,
                           alpha=0.10, edgecolor=c, lw=0.5, zorder=4))
        ax.plot([x], [y], marker="o", ms=3.5, color=c, mec="white", mew=0.4, zorder=6)
    if start:
        ax.plot([start[0]], [start[1]], marker="s", ms=9, color="white", mec="black", mew=1.5, zorder=8)
        ax.annotate("start", (start[0], start[1]), xytext=(6, -12), textcoords="offset points", fontsize=8, zorder=8)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (east)")
    ax.set_ylabel("y [m] (north)")
    ax.set_title("top-down: path %.1f m, %d views (%d in acquisition)" % (
        summary.get("path_length_m", 0.0), summary.get("views", 0), summary.get("views_acquisition", 0)), fontsize=11)
    legend = [Line2D([0], [0], color=MODE_COLOURS["search"], lw=2, label="search"),
              Line2D([0], [0], color=MODE_COLOURS["acquisition"], lw=2, label="acquisition"),
              Line2D([0], [0], marker="*", color="w", markerfacecolor=TARGET_COLOURS[0], ms=12, label="target (truth)"),
              Rectangle((0, 0), 1, 1, fill=False, ls="--", edgecolor=TARGET_COLOURS[0], label="ROI")]
    ax.legend(handles=legend, loc="upper right", fontsize=8, framealpha=0.9)


def summary_text(summary, names):
    lines = []
    for k, name in enumerate(names):
        det = summary["time_to_detection_s"][k]
        lines.append("%s: %s, ROI progress %.1f%%, ROI-to-full %.3f (mean %.3f)" % (
            name, "found at %.0f s" % det if det >= 0 else "not found", 100 * summary["final_roi_progress"][k],
            summary["final_roi_to_full"][k], summary.get("mean_roi_to_full", [0.0] * len(names))[k]))
    lines.append("%.0f s simulated, %d plans (median %.2f s, p95 %.2f s), %d collisions%s" % (
        summary["sim_time_s"], summary["plans"], summary["planning_median_s"], summary["planning_p95_s"],
        summary["collisions"], ", LIMITS EXCEEDED" if summary.get("limits_exceeded") else ", limits held"))
    return "\n".join(lines)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 64
    run_dir = argv[1]
    if plt is None:
        print("plot_mission: python3-matplotlib is not installed (apt-get install python3-matplotlib); no plots",
              file=sys.stderr)
        return EXIT_NO_MATPLOTLIB
    try:
        summary, scene, ts, views = load(run_dir)
    except (OSError, ValueError) as e:
        print("plot_mission: cannot read %s: %s" % (run_dir, e), file=sys.stderr)
        return 1
    names = target_names(summary, scene)
    plt.rcParams.update({"font.size": 9, "axes.spines.top": False, "axes.spines.right": False})
    written = []

    def save(fig, name):
        path = os.path.join(run_dir, name)
        fig.savefig(path, dpi=130)
        plt.close(fig)
        written.append(path)

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), constrained_layout=True)
    plot_series(axes[0], summary, scene, ts, "roi_progress", "normalised ROI reconstruction volume",
                "ROI reconstruction progress")
    plot_series(axes[1], summary, scene, ts, "roi_to_full", "ROI / full reconstruction", "ROI-to-full reconstruction ratio")
    fig.suptitle(title_of(summary), fontsize=12, weight="bold")
    save(fig, "roi.png")

    fig, ax = plt.subplots(figsize=(6, 4.2), constrained_layout=True)
    plot_directivity(ax, summary, views)
    fig.suptitle(title_of(summary), fontsize=12, weight="bold")
    save(fig, "directivity.png")

    fig, ax = plt.subplots(figsize=(8, 8), constrained_layout=True)
    plot_trajectory(ax, summary, scene, ts, views)
    fig.suptitle(title_of(summary), fontsize=12, weight="bold")
    save(fig, "trajectory.png")

    fig = plt.figure(figsize=(16, 9), constrained_layout=True)
    grid = fig.add_gridspec(3, 2, width_ratios=[1.0, 1.05])
    plot_trajectory(fig.add_subplot(grid[:, 1]), summary, scene, ts, views)
    plot_series(fig.add_subplot(grid[0, 0]), summary, scene, ts, "roi_progress", "ROI progress",
                "ROI reconstruction progress")
    plot_series(fig.add_subplot(grid[1, 0]), summary, scene, ts, "roi_to_full", "ROI / full", "ROI-to-full ratio")
    plot_directivity(fig.add_subplot(grid[2, 0]), summary, views)
    fig.suptitle(title_of(summary) + "\n" + summary_text(summary, names), fontsize=10)
    save(fig, "mission.png")

    for path in written:
        print("wrote %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

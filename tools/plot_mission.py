#!/usr/bin/env python3
"""Plots of one SIL mission (the output folder of `snbv_sil mission --out DIR`).

    tools/plot_mission.py DIR

Reads DIR/summary.json, DIR/timeseries.csv, DIR/views.csv and DIR/scene.json and writes
    DIR/roi.png          normalised ROI volume, ROI surface coverage and ROI progress, and the
                         ROI-to-full ratios (volume, surfaces) over time
    DIR/directivity.png  perspective directivity of the selected views on the paper's bins
    DIR/trajectory.png   top-down flight over the floor plan: target(s), chosen views and
                         their RGB frusta, coloured by mode (search / acquisition)
    DIR/mission.png      the three together with the summary figures
Needs python3-matplotlib (Debian); exits with status 3 and a message when it is missing.
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import (BIN_LABELS, MODE_COLOURS, PLANNER_NAMES, TARGET_COLOURS, directivity_bin,  # noqa: E402
                         load, num, plot_trajectory, plt, Rectangle, run_main, save_figure)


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


# Line style per series of one panel; the colour is the target's.
SERIES_STYLES = ["-", "--", ":"]


def plot_series(ax, summary, scene, ts, series, ylabel, title, fraction=False):
    """series: [(timeseries key prefix, label)], one line per target and series."""
    names = target_names(summary, scene)
    t = [num(r, "t_s") for r in ts]
    shade_modes(ax, ts)
    top = 0.05
    for j, (key, label) in enumerate(series):
        for k in range(int(summary.get("targets", 0))):
            y = [num(r, "%s_%d" % (key, k)) for r in ts]
            top = max([top] + [v for v in y if not math.isnan(v)])
            ax.plot(t, y, color=TARGET_COLOURS[k % len(TARGET_COLOURS)], lw=2, ls=SERIES_STYLES[j % len(SERIES_STYLES)],
                    label="%s, %s" % (names[k], label) if len(series) > 1 else names[k])
    mark_detections(ax, summary, names)
    ax.set_xlabel("simulated time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=11)
    ax.set_xlim(0, max(t) if t else 1)
    ax.set_ylim(0, 1.02 if fraction else 1.15 * top)
    ax.grid(alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    handles.append(Rectangle((0, 0), 1, 1, color=MODE_COLOURS["acquisition"], alpha=0.2))
    labels.append("acquisition mode")
    ax.legend(handles, labels, loc="lower right", fontsize=8, framealpha=0.9)


ROI_SERIES = [("roi_volume", "normalised volume"), ("roi_surface_coverage", "surface coverage"),
              ("roi_progress", "progress")]
RATIO_SERIES = [("roi_to_full_volume", "volume"), ("roi_to_full_surface", "surfaces")]


def plot_directivity(ax, summary, views):
    counts = {m: [0, 0, 0, 0] for m in ("search", "acquisition")}
    for v in views:
        d = num(v, "directivity")
        if math.isnan(d):
            continue
        counts["acquisition" if v.get("mode") == "acquisition" else "search"][directivity_bin(d)] += 1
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
    ax.set_title("directivity: mean %.2f ± %.2f over %d views; from first detection %.2f (%d views)" % (
        summary.get("directivity_mean", 0.0), summary.get("directivity_std", 0.0), total,
        summary.get("directivity_from_detection_mean", 0.0), summary.get("directivity_from_detection_count", 0)),
        fontsize=10)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")


def summary_text(summary, names):
    lines = []
    for k, name in enumerate(names):
        det = summary["time_to_detection_s"][k]
        lines.append("%s: %s, normalised ROI volume %.1f%%, ROI surface coverage %.1f%%, ROI progress %.1f%%, "
                     "mean ROI-to-full %.3f (volume) %.3f (surfaces)" % (
                         name, "found at %.0f s" % det if det >= 0 else "not found",
                         100 * summary["final_roi_volume"][k], 100 * summary["final_roi_surface_coverage"][k],
                         100 * summary["final_roi_progress"][k], summary["mean_roi_to_full_volume"][k],
                         summary["mean_roi_to_full_surface"][k]))
    lines.append("%.0f s simulated, %d plans (median %.2f s, p95 %.2f s), %d collisions%s" % (
        summary["sim_time_s"], summary["plans"], summary["planning_median_s"], summary["planning_p95_s"],
        summary["collisions"], ", LIMITS EXCEEDED" if summary.get("limits_exceeded") else ", limits held"))
    return "\n".join(lines)


def plot_run(run_dir):
    try:
        summary, scene, ts, views = load(run_dir)
    except (OSError, ValueError) as e:
        print("plot_mission: cannot read %s: %s" % (run_dir, e), file=sys.stderr)
        return 1
    names = target_names(summary, scene)
    written = []

    def save(fig, name):
        save_figure(fig, os.path.join(run_dir, name), 130, written)

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), constrained_layout=True)
    plot_series(axes[0], summary, scene, ts, ROI_SERIES, "fraction of the ROI", "ROI reconstruction", fraction=True)
    plot_series(axes[1], summary, scene, ts, RATIO_SERIES, "ROI / full reconstruction",
                "ROI-to-full reconstruction ratio")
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
    plot_series(fig.add_subplot(grid[0, 0]), summary, scene, ts, ROI_SERIES, "fraction of the ROI",
                "ROI reconstruction", fraction=True)
    plot_series(fig.add_subplot(grid[1, 0]), summary, scene, ts, RATIO_SERIES, "ROI / full", "ROI-to-full ratio")
    plot_directivity(fig.add_subplot(grid[2, 0]), summary, views)
    fig.suptitle(title_of(summary) + "\n" + summary_text(summary, names), fontsize=10)
    save(fig, "mission.png")

    for path in written:
        print("wrote %s" % path)
    return 0


def main(argv):
    return run_main(argv, __doc__, "plot_mission", plot_run)


if __name__ == "__main__":
    sys.exit(main(sys.argv))

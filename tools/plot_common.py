#!/usr/bin/env python3
"""What the SIL plot scripts share (tools/plot_mission.py, tools/plot_compare.py): the
readers of a run folder (summary.json, timeseries.csv, views.csv, scene.json), the colours
and style, the directivity bins, the floor plan with the flown path and chosen views, and
the scripts' command line. Not a script itself.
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
    Polygon = Rectangle = Wedge = LineCollection = Line2D = None

MODE_COLOURS = {"search": "#2b7bba", "acquisition": "#e8710a", "done": "#6a6a6a"}
PLANNER_NAMES = {"snbv": "S-NBV", "snbv_random_yaw": "S-NBV random yaw", "rhnbv": "RH-NBV", "frontier": "Frontier"}
BIN_LABELS = ["[−1, −0.5)", "[−0.5, 0)", "[0, 0.5)", "[0.5, 1]"]
COLLISION_COLOUR = "#ff00cc"  # used for nothing else, so a test can find it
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


# The figures' common style.
STYLE = {"font.size": 9, "axes.spines.top": False, "axes.spines.right": False}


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


def directivity_bin(d):
    """Index of the paper's directivity bin [−1,−0.5), [−0.5,0), [0,0.5), [0.5,1] of d."""
    return 0 if d < -0.5 else 1 if d < 0.0 else 2 if d < 0.5 else 3


def save_figure(fig, path, dpi, written):
    """Writes fig to path, closes it and appends path to the list `written`."""
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    written.append(path)


def run_main(argv, doc, name, body):
    """The scripts' command line `<name> DIR`: --help prints doc; without matplotlib exit 3
    with a message; otherwise the style is set and body(DIR) gives the exit status."""
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(doc.strip())
        return 0 if len(argv) == 2 else 64
    if plt is None:
        print("%s: python3-matplotlib is not installed (apt-get install python3-matplotlib); no plots" % name,
              file=sys.stderr)
        return EXIT_NO_MATPLOTLIB
    plt.rcParams.update(STYLE)
    return body(argv[1])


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
    # Collisions (summary.json "collision_events"): where, what was hit and how deep, with
    # the trajectory segment that was being flown.
    events = summary.get("collision_events", [])
    for e in events:
        p = e.get("p_W", [0.0, 0.0, 0.0])
        if e.get("segment", -1) >= 0:
            a, b = e.get("segment_from_W", p), e.get("segment_to_W", p)
            ax.plot([a[0], b[0]], [a[1], b[1]], ls="--", color=COLLISION_COLOUR, lw=1.2, zorder=7)
        ax.plot([p[0]], [p[1]], marker="X", ms=12, color=COLLISION_COLOUR, mec="black", mew=0.8, zorder=9)
        ax.annotate("%s (part %d), t %.1f s, %.0f mm deep, plan %d" % (
            e.get("object", "?"), e.get("part", -1), e.get("t_s", 0.0), 1000.0 * e.get("penetration_m", 0.0),
            e.get("plan", -1)), (p[0], p[1]), xytext=(8, 6), textcoords="offset points", fontsize=7,
            color=COLLISION_COLOUR, zorder=9)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (east)")
    ax.set_ylabel("y [m] (north)")
    ax.set_title("top-down: path %.1f m, %d views (%d in acquisition)" % (
        summary.get("path_length_m", 0.0), summary.get("views", 0), summary.get("views_acquisition", 0)), fontsize=11)
    legend = [Line2D([0], [0], color=MODE_COLOURS["search"], lw=2, label="search"),
              Line2D([0], [0], color=MODE_COLOURS["acquisition"], lw=2, label="acquisition"),
              Line2D([0], [0], marker="*", color="w", markerfacecolor=TARGET_COLOURS[0], ms=12, label="target (truth)"),
              Rectangle((0, 0), 1, 1, fill=False, ls="--", edgecolor=TARGET_COLOURS[0], label="ROI")]
    if events:
        legend.append(Line2D([0], [0], marker="X", color="w", markerfacecolor=COLLISION_COLOUR, mec="black", ms=11,
                             label="collision (%d)" % summary.get("collisions", len(events))))
    ax.legend(handles=legend, loc="upper right", fontsize=8, framealpha=0.9)

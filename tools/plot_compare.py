#!/usr/bin/env python3
"""Figures of a planner comparison (the output folder of `snbv_sil compare --out DIR`).

    tools/plot_compare.py DIR

Reads DIR/runs.csv and each successful run's timeseries.csv, views.csv (and scene.json) and
writes, in the shape of the paper's Figure 3 (one row per setting):
    DIR/fig3_<mission>.png   (a) normalised ROI reconstruction volume and (b) ROI-to-full
                             volume ratio over time (the paper's forms), one curve per planner,
                             mean over seeds with a ± std band;
                             (c) directivity distribution on [−1,−0.5), [−0.5,0), [0,0.5), [0.5,1]
    DIR/fig3.png             all settings together
    DIR/trajectories_<mission>.png  seed 1 of every planner over the floor plan (Figure 2 shape)
A multi-target run's curve is the mean over its targets. Needs python3-matplotlib; exits
with status 3 and a message when it is missing.
"""

import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_common as pm  # noqa: E402  (the readers, colours, floor plan and command line)
from plot_common import plt  # noqa: E402

# The paper's Figure 2 colours: green S-NBV, red RH-NBV, blue Frontier.
# The ablation (S-NBV with a random yaw) in a paler green.
PLANNER_COLOURS = {"snbv": "#2ca02c", "snbv_random_yaw": "#98df8a", "rhnbv": "#d62728", "frontier": "#1f77b4"}
ORDER = ["snbv", "snbv_random_yaw", "rhnbv", "frontier"]


def runs_of(out):
    rows = pm.read_csv(os.path.join(out, "runs.csv"))
    return [r for r in rows if r.get("ok") == "1"]


def curves(run_dir, n_targets_hint=None):
    ts = pm.read_csv(os.path.join(run_dir, "timeseries.csv"))
    if not ts:
        return [], [], []
    keys = [k for k in ts[0].keys() if k.startswith("roi_volume_")]
    t = [pm.num(r, "t_s") for r in ts]
    volume = [sum(pm.num(r, k) for k in keys) / max(1, len(keys)) for r in ts]
    ratio = [sum(pm.num(r, k.replace("roi_volume", "roi_to_full_volume")) for k in keys) / max(1, len(keys))
             for r in ts]
    return t, volume, ratio


def on_grid(t, y, grid):
    """y(t) sampled on grid; the last value holds after the run ended, 0 before its first sample."""
    out, j = [], 0
    for g in grid:
        while j + 1 < len(t) and t[j + 1] <= g:
            j += 1
        out.append(0.0 if not t or g < t[0] else y[j])
    return out


def mean_std(columns):
    n = len(columns)
    m = [sum(c[i] for c in columns) / n for i in range(len(columns[0]))]
    s = [math.sqrt(sum((c[i] - m[i]) ** 2 for c in columns) / n) for i in range(len(columns[0]))]
    return m, s


def directivity_fractions(run_dir):
    views = pm.read_csv(os.path.join(run_dir, "views.csv"))
    counts = [0, 0, 0, 0]
    for v in views:
        d = pm.num(v, "directivity")
        if not math.isnan(d):
            counts[pm.directivity_bin(d)] += 1
    total = sum(counts)
    return [c / total for c in counts] if total else None


def plot_setting(axes, out, mission, runs, letter0):
    by_planner = {}
    for r in runs:
        if r["mission"] == mission:
            by_planner.setdefault(r["planner"], []).append(os.path.join(out, r["dir"]))
    planners = [p for p in ORDER if p in by_planner] + sorted(p for p in by_planner if p not in ORDER)
    t_max = 0.0
    data = {}
    for p in planners:
        data[p] = [curves(d) for d in by_planner[p]]
        for t, _, _ in data[p]:
            if t:
                t_max = max(t_max, t[-1])
    grid = [float(i) for i in range(int(math.ceil(t_max)) + 1)]
    for ax, idx, ylabel, title in ((axes[0], 1, "normalised ROI reconstruction volume", "normalised ROI volume"),
                                   (axes[1], 2, "ROI / full reconstruction (volume)", "ROI-to-full volume ratio")):
        for p in planners:
            cols = [on_grid(c[0], c[idx], grid) for c in data[p] if c[0]]
            if not cols:
                continue
            m, s = mean_std(cols)
            colour = PLANNER_COLOURS.get(p, "#555555")
            ax.plot(grid, m, color=colour, lw=2, label="%s (%d seeds)" % (pm.PLANNER_NAMES.get(p, p), len(cols)))
            ax.fill_between(grid, [a - b for a, b in zip(m, s)], [a + b for a, b in zip(m, s)], color=colour,
                            alpha=0.18, lw=0)
        ax.set_xlim(0, max(grid[-1], 1.0))
        ax.set_ylim(bottom=0)
        if idx == 1:
            ax.set_ylim(0, 1.02)
        ax.set_xlabel("simulated time [s]")
        ax.set_ylabel(ylabel)
        ax.set_title("(%s) %s: %s" % (chr(ord(letter0) + idx - 1), mission, title), fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left" if idx == 1 else "upper right")
    ax = axes[2]
    width = 0.8 / max(1, len(planners))
    for i, p in enumerate(planners):
        fr = [f for f in (directivity_fractions(d) for d in by_planner[p]) if f]
        if not fr:
            continue
        m, s = mean_std(fr)
        xs = [b + (i - (len(planners) - 1) / 2) * width for b in range(4)]
        ax.bar(xs, m, width=width * 0.95, yerr=s if len(fr) > 1 else None, capsize=2,
               color=PLANNER_COLOURS.get(p, "#555555"), label=pm.PLANNER_NAMES.get(p, p), edgecolor="white")
    ax.set_xticks(range(4))
    ax.set_xticklabels(pm.BIN_LABELS)
    ax.set_ylim(0, 1.0)
    ax.set_xlabel("perspective directivity $D_{tgt}$")
    ax.set_ylabel("fraction of selected views")
    ax.set_title("(%s) %s: directivity distribution" % (chr(ord(letter0) + 2), mission), fontsize=10)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    return planners, by_planner


def plot_trajectories(out, mission, planners, by_planner):
    cols = [(p, sorted(by_planner[p])[0]) for p in planners if by_planner.get(p)]
    if not cols:
        return None
    aspect = 1.0
    first_scene = pm.load(cols[0][1])[1]
    if first_scene:
        lo, hi = first_scene["room"]["min"], first_scene["room"]["max"]
        aspect = (hi[1] - lo[1] + 0.6) / max(0.1, hi[0] - lo[0] + 0.6)
    fig, axes = plt.subplots(1, len(cols), figsize=(6.2 * len(cols), 6.2 * aspect + 1.0), constrained_layout=True,
                             squeeze=False)
    for ax, (p, d) in zip(axes[0], cols):
        summary, scene, ts, views = pm.load(d)
        pm.plot_trajectory(ax, summary, scene, ts, views)
        ax.set_title("%s, %s: path %.1f m, directivity %.2f (from first detection %.2f)" % (
            pm.PLANNER_NAMES.get(p, p), os.path.basename(d), summary.get("path_length_m", 0.0),
            summary.get("directivity_mean", 0.0), summary.get("directivity_from_detection_mean", 0.0)), fontsize=10)
    fig.suptitle("%s: flown paths and chosen views (blue search, orange acquisition)" % mission, fontsize=12, weight="bold")
    path = os.path.join(out, "trajectories_%s.png" % mission)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_comparison(out):
    runs = runs_of(out)
    if not runs:
        print("plot_compare: no successful runs in %s/runs.csv" % out, file=sys.stderr)
        return 1
    missions = []
    for r in runs:
        if r["mission"] not in missions:
            missions.append(r["mission"])
    written = []
    big, big_axes = plt.subplots(len(missions), 3, figsize=(17, 4.3 * len(missions)), constrained_layout=True,
                                 squeeze=False)
    for i, m in enumerate(missions):
        fig, axes = plt.subplots(1, 3, figsize=(17, 4.5), constrained_layout=True)
        planners, by_planner = plot_setting(axes, out, m, runs, "a")
        pm.save_figure(fig, os.path.join(out, "fig3_%s.png" % m), 120, written)
        plot_setting(big_axes[i], out, m, runs, chr(ord("a") + 3 * i))
        t = plot_trajectories(out, m, planners, by_planner)
        if t:
            written.append(t)
    pm.save_figure(big, os.path.join(out, "fig3.png"), 100, written)
    for p in written:
        print("wrote %s" % p)
    return 0


def main(argv):
    return pm.run_main(argv, __doc__, "plot_compare", plot_comparison)


if __name__ == "__main__":
    sys.exit(main(sys.argv))

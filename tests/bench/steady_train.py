#!/usr/bin/env python3
"""The steady wave train along a flume: the zero up-crossing height H at every gauge, averaged
over the whole waves of a window, with its wave-to-wave scatter, for one or more runs side by
side (issue 37: the absorbing piston against the re-reflecting one).

  python3 tests/bench/steady_train.py RUN_DIR... [--from T0] [--to T1] [--target H] [--out STEM]
                                      [--gauges G1,G2,...] [--empty EMPTY_RUN_DIR [--gauge transmitted]]

Each RUN_DIR holds a run's gauges.csv. Writes STEM.md (the table) and STEM.png (H along the
flume with the 95 % interval of each gauge's mean) and prints the table. With --empty, each run
also gets Kt = H_t / H_empty at --gauge with the 95 % interval that the two means' wave-to-wave
spreads give (their relative intervals added in quadrature)."""
import argparse
import csv
import math
import os
import sys

import numpy as np


def read_gauges(run):
    with open(os.path.join(run, "gauges.csv")) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    data = np.array([[float(x) if x not in ("", "nan") else np.nan for x in r] for r in rows[1:]])
    return head, data


def zero_up_crossing_heights(t, level, t0, t1):
    """Heights of the whole waves between consecutive up-crossings of the window's mean level."""
    m = (t >= t0) & (t <= t1) & np.isfinite(level)
    t, y = t[m], level[m] - np.mean(level[m])
    ups = [i for i in range(1, len(y)) if y[i - 1] < 0.0 <= y[i]]
    return [float(np.max(y[a:b]) - np.min(y[a:b])) for a, b in zip(ups, ups[1:])]


def student95(n):
    """The two-sided 95 % Student t factor for n - 1 degrees of freedom (table; 1.96 beyond)."""
    table = {2: 12.71, 3: 4.30, 4: 3.18, 5: 2.78, 6: 2.57, 7: 2.45, 8: 2.36, 9: 2.31, 10: 2.26, 11: 2.23, 12: 2.20, 13: 2.18,
             14: 2.16, 15: 2.14, 16: 2.13, 17: 2.12, 18: 2.11, 19: 2.10, 20: 2.09}
    return table.get(n, 1.96 if n > 20 else math.nan)


def gauge_table(run, t0, t1, only=None):
    head, data = read_gauges(run)
    t = data[:, 0]
    out = []
    for i, name in enumerate(head[1:], start=1):
        if name.endswith("_level") or name.endswith("_correction"):
            continue  # the absorbing piston's own record
        if only and name not in only:
            continue
        H = zero_up_crossing_heights(t, data[:, i], t0, t1)
        n = len(H)
        mean = float(np.mean(H)) if n else math.nan
        sd = float(np.std(H, ddof=1)) if n > 1 else math.nan
        out.append((name, n, mean, sd, student95(n) * sd / math.sqrt(n) if n > 1 else math.nan))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("runs", nargs="+")
    p.add_argument("--from", dest="t0", type=float, default=32.0)
    p.add_argument("--to", dest="t1", type=float, default=72.0)
    p.add_argument("--target", type=float, default=1.5, help="the target wave height (m)")
    p.add_argument("--out", default=None, help="output stem (default: steady_train beside the first run)")
    p.add_argument("--gauges", default=None, help="comma-separated columns to read (default: all; a scene's probes are pressures)")
    p.add_argument("--empty", default=None, help="the empty flume's run: Kt of every run against it")
    p.add_argument("--gauge", default="transmitted", help="the gauge of Kt (default transmitted)")
    a = p.parse_args()
    stem = a.out or os.path.join(os.path.dirname(os.path.abspath(a.runs[0])), "steady_train")
    lines = [f"Zero up-crossing H over {a.t0:g}-{a.t1:g} s (target {a.target:g} m): mean over the window's whole waves, "
             "the wave-to-wave standard deviation and the 95 % interval of the mean.", ""]
    only = a.gauges.split(",") if a.gauges else None
    tables = {run: gauge_table(run, a.t0, a.t1, only) for run in a.runs}
    for run, rows in tables.items():
        lines += [f"### {os.path.basename(os.path.normpath(run))}", "", "| gauge | waves | H (m) | vs target | sd (m) | 95 % of mean (m) |",
                  "|---|---|---|---|---|---|"]
        for name, n, mean, sd, ci in rows:
            lines.append(f"| {name} | {n} | {mean:.3f} | {100 * (mean / a.target - 1):+.1f} % | {sd:.3f} | ±{ci:.3f} |")
        means = [r[2] for r in rows if r[1] > 0]
        if means:
            lines += ["", f"spread of the gauges' means: {min(means):.3f}-{max(means):.3f} m "
                      f"({100 * (max(means) - min(means)) / a.target:.1f} % of the target)", ""]
    if a.empty:
        empty = {r[0]: r for r in gauge_table(a.empty, a.t0, a.t1)}[a.gauge]
        lines += [f"### Kt at '{a.gauge}' against {os.path.basename(os.path.normpath(a.empty))} "
                  f"(H {empty[2]:.3f} ± {empty[4]:.3f} m, {empty[1]} waves)", "", "| run | waves | H_t (m) | Kt | 95 % |", "|---|---|---|---|---|"]
        for run, rows in tables.items():
            r = {x[0]: x for x in rows}[a.gauge]
            kt = r[2] / empty[2]
            ci = kt * math.hypot(r[4] / r[2], empty[4] / empty[2])
            lines.append(f"| {os.path.basename(os.path.normpath(run))} | {r[1]} | {r[2]:.3f} ± {r[4]:.3f} | {kt:.3f} | ±{ci:.3f} |")
        lines.append("")
    text = "\n".join(lines)
    with open(stem + ".md", "w") as f:
        f.write(text + "\n")
    print(text)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot", file=sys.stderr)
        return
    fig, ax = plt.subplots(figsize=(8, 4))
    names = []  # every run's gauges on one axis, in the order they first appear
    for rows in tables.values():
        names += [r[0] for r in rows if r[0] not in names]
    for run, rows in tables.items():
        x = [names.index(r[0]) for r in rows]
        ax.errorbar(x, [r[2] for r in rows], yerr=[r[4] for r in rows], capsize=3, marker="o",
                    label=os.path.basename(os.path.normpath(run)))
    ax.set_xticks(list(range(len(names))), names)
    ax.axhline(a.target, color="k", lw=0.8, ls="--", label="target")
    ax.axhspan(0.98 * a.target, 1.02 * a.target, color="0.9", label="±2 %")
    ax.set_ylabel("zero up-crossing H (m)")
    ax.set_title(f"H along the flume, waves of {a.t0:g}-{a.t1:g} s (95 % interval of the mean)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(stem + ".png", dpi=110)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The seed's study converged in dp (issue 12): Kt, run-up and plate forces of breakwater A and B
at several dp, with the Richardson-extrapolated value and its uncertainty, and whether the A/B
difference survives resolution.

    /usr/bin/python3 states/convergence_report.py RUN_DIR... [--window 21.6 29.6]
                     [--sphflume build/core/sphflume] [--out out/convergence.md]

The table goes to --out (OUT.md), the plot of every quantity against dp beside it (OUT.png), and
the transmitted level of every run over the window (OUT_transmitted.png).

Each RUN_DIR is searched for finished runs (a summary.json beside a gauges.csv): the folders
of `sphflume run` or `resume`, of tests/bench/flume_gpu_device.sh, or of states/flume_report.py.
Runs are grouped by dp; at each dp Kt = H_t(breakwater) / H_t(flume_empty) at the gauge
'transmitted' (zero up-crossing mean height over the window, `sphflume analyze`), and Kt1,
the same ratio of the first harmonics (2 a1 at the paddle frequency), which the harmonics
that one wave's height carries do not move. The plate forces are the net horizontal force on
each row (N/m, upstream face less downstream face, from the face probes through `sphflume
analyze --plate-forces`): its largest value over the window, its significant peak F1/3 (the mean
crest of the highest third of its waves, one a paddle period between up-crossings of its first
harmonic, which a single sample's spike does not move; none under three whole waves) and its
first harmonic's amplitude.

With three dp (f1 the finest, ratios r21 = dp2/dp1 and r32 = dp3/dp2) the observed order p
solves Celik et al.'s (2008) equation, p = ln((f3 - f2) / (f2 - f1)) / ln r at a constant
ratio r. With p' = min(p, 2), the scheme's formal order, the extrapolated value is
f1 + (f1 - f2) / (r21^p' - 1) and the uncertainty Roache's grid convergence index
1.25 |f1 - f2| / (r21^p' - 1). With two dp, or when the differences change sign (no monotone
convergence) or grow towards the finest dp (diverging), the uncertainty is |f1 - f2| and
nothing is extrapolated. The A/B difference survives when |Kt_A - Kt_B| at the finest dp
exceeds the sum of the two uncertainties.
"""
import argparse
import json
import math
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SAFETY_FACTOR = 1.25  # Roache's, for three grids
FORMAL_ORDER = 2.0  # the Wendland kernel with the kernel correction: second order at best


def observed_order(e21, e32, r21, r32):
    """The observed order p of three levels with refinement ratios r21 = h2/h1 and r32 = h3/h2
    (e21 = f1 - f2, e32 = f2 - f3, same sign): Celik et al.'s (2008, J. Fluids Eng. 130, 078001)
    p = (ln(e32/e21) + ln((r21^p - 1)/(r32^p - 1))) / ln r21 by fixed-point iteration, which is
    ln(e32/e21) / ln r at a constant ratio. Without Celik's absolute value, so that differences
    that grow towards the finest dp give p <= 0 (diverging), returned as soon as it appears.
    None when it does not settle."""
    log_ratio = math.log(e32 / e21)
    p = log_ratio / math.log(r21)
    for _ in range(200):
        if p <= 0.0:
            return p
        nxt = (log_ratio + math.log((r21 ** p - 1.0) / (r32 ** p - 1.0))) / math.log(r21)
        if abs(nxt - p) < 1e-12:
            return nxt
        p = nxt
    return None


def richardson(values):
    """values: [(dp, f)], any order. Returns a dict: finest, extrapolated (None unless three
    levels converge monotonically), order (the observed one), uncertainty, note. The
    extrapolation and Roache's GCI use the observed order, or the scheme's formal order where
    the observed one exceeds it (Roache's advice: an order above the formal one is luck in the
    data, and would shrink the uncertainty to nothing)."""
    pts = sorted(values)  # finest first
    if len(pts) < 2:
        return {"finest": pts[0][1] if pts else None, "extrapolated": None, "order": None, "uncertainty": None,
                "note": "one dp: no convergence estimate"}
    (h1, f1), (h2, f2) = pts[0], pts[1]
    out = {"finest": f1, "extrapolated": None, "order": None, "uncertainty": abs(f1 - f2),
           "note": "two dp: uncertainty |f1 - f2|"}
    if len(pts) < 3:
        return out
    h3, f3 = pts[2]
    r21, r32 = h2 / h1, h3 / h2
    e21, e32 = f1 - f2, f2 - f3
    if e21 == 0.0:
        out.update(extrapolated=f1, uncertainty=0.0, note="the two finest agree exactly")
        return out
    if e32 == 0.0 or e32 / e21 <= 0.0:
        out["note"] = "no monotone convergence (the differences change sign): uncertainty |f1 - f2|"
        return out
    p = observed_order(e21, e32, r21, r32)
    if p is None:
        out["note"] = "the observed order does not settle: uncertainty |f1 - f2|"
        return out
    if p <= 0.0:
        out["note"] = "diverging (observed order %.2f): uncertainty |f1 - f2|" % p
        return out
    used = min(p, FORMAL_ORDER)
    gain = r21 ** used - 1.0
    how = "three dp, ratios %.3g and %.3g: Richardson, GCI" % (r21, r32)
    if used < p:
        how += " with the formal order %g" % FORMAL_ORDER
    out.update(extrapolated=f1 + e21 / gain, order=p, uncertainty=SAFETY_FACTOR * abs(e21) / gain, note=how)
    return out


def difference_survives(a, b):
    """a, b: richardson() results. True when the finest values differ by more than the sum of
    their uncertainties; None when either has no uncertainty."""
    if a["uncertainty"] is None or b["uncertainty"] is None:
        return None
    return abs(a["finest"] - b["finest"]) > a["uncertainty"] + b["uncertainty"]


def find_runs(roots):
    runs = []
    for root in roots:
        for d, _, files in os.walk(root):
            if "summary.json" in files and "gauges.csv" in files:
                with open(os.path.join(d, "summary.json")) as f:
                    s = json.load(f)
                if "scene" in s and "dp" in s:
                    # The CLI names the scene; run_scene.py (and so flume_report.py) gives its file,
                    # the --set pairs and the dp the run used, which place its face probes.
                    scene = os.path.splitext(os.path.basename(s["scene"]))[0]
                    overrides = s["overrides"] + ["dp=%g" % s["dp"]] if "overrides" in s else []
                    runs.append({"dir": d, "scene": scene, "dp": float(s["dp"]), "end": float(s.get("sim_time", 0.0)),
                                 "overrides": overrides})
    return runs


class AnalysisError(Exception):
    """`sphflume analyze` refused a record; the message is its own."""


def sphflume_analyze(cmd):
    """The JSON of one `sphflume analyze` command line; AnalysisError with its message if it fails."""
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise AnalysisError("%s: %s" % (cmd[2], done.stderr.strip() or "exit %d" % done.returncode))
    return json.loads(done.stdout)


def analyze(sphflume, run, window, extra=()):
    cmd = [sphflume, "analyze", os.path.join(run["dir"], "gauges.csv"), "--from", "%g" % window[0], "--to", "%g" % window[1]] + list(extra)
    return sphflume_analyze(cmd)


def scene_path(scene):
    return os.path.join(REPO, "states", "scenes", scene + ".json")


def plate_forces(sphflume, run, window):
    """{row: {"max": largest net force, "significant_peak": F1/3, "peak_waves": the whole waves
    F1/3 is taken over, "first_harmonic": its amplitude}} (N/m), or {} when the run's samples
    have no face probes (a scene without face_probe_spacing, an older run). F1/3 and the first
    harmonic are None where the window holds too few waves for them."""
    try:
        sets = sum((["--set", kv] for kv in run["overrides"]), [])
        forces = analyze(sphflume, run, window, ["--scene", scene_path(run["scene"]), "--plate-forces"] + sets)["plate_forces"]
    except AnalysisError as e:
        print("convergence_report: %s: no plate forces (%s)" % (run["dir"], e), file=sys.stderr)
        return {}
    return {row: {"max": f["net"]["max"], "significant_peak": f["net"].get("significant_peak"), "peak_waves": f["net"]["peak_waves"],
                  "first_harmonic": f["net"].get("first_harmonic")} for row, f in forces.items()}


def read_scene(scene):
    with open(scene_path(scene)) as f:
        return json.load(f)


def still_water_level(spec):
    """The top of the water at rest (m above the bed at z = 0) of a scene's fluid boxes."""
    return max(b["box"]["max"][1] for b in spec["fluid"])


def wavemaker(spec):
    """(index in solids, motion.wave) of the scene's one piston wavemaker; ValueError naming
    the count when the scene has none or several."""
    found = [(i, s["motion"]["wave"]) for i, s in enumerate(spec.get("solids", [])) if "wave" in s.get("motion", {})]
    if len(found) != 1:
        raise ValueError("the scene needs exactly one solid with motion.wave (a piston wavemaker), it has %d" % len(found))
    return found[0]


def wavenumber(period, depth):
    """k of linear dispersion, omega^2 = g k tanh(k d), by Newton's method from the deep-water k."""
    omega = 2 * math.pi / period
    k = omega * omega / 9.81
    for _ in range(100):
        f = 9.81 * k * math.tanh(k * depth) - omega * omega
        df = 9.81 * math.tanh(k * depth) + 9.81 * k * depth / math.cosh(k * depth) ** 2
        k -= f / df
    return k


def paddle_period(spec):
    """The period (s) of a scene's piston wave."""
    return wavemaker(spec)[1]["period"]


def first_harmonic_height(run, gauge, window, period):
    """2 a1 at the paddle frequency (series_harmonics). One wave's zero up-crossing height
    also moves with the harmonics that the plates shed."""
    return 2 * series_harmonics(gauge_series(run, gauge, window), period, (1,))[0]


def gauge_series(run, gauge, window):
    """[(t, level)] of one gauge column of the run's gauges.csv, window[0] <= t < window[1]."""
    import csv
    with open(os.path.join(run["dir"], "gauges.csv")) as f:
        rows = [(float(r["time"]), float(r[gauge])) for r in csv.DictReader(f)]
    return [(t, z) for t, z in rows if window[0] <= t < window[1]]


def series_harmonics(rows, period, orders):
    """[a_n for n in orders], the amplitudes at n times the paddle frequency of the samples
    [(t, level)]: the Fourier projection (exact for each harmonic when the samples span whole
    periods, as 21.6-29.6 s spans two of 4 s)."""
    amplitudes = []
    for n in orders:
        w = 2 * math.pi * n / period
        c = sum(z * math.cos(w * t) for t, z in rows) * 2 / len(rows)
        s = sum(z * math.sin(w * t) for t, z in rows) * 2 / len(rows)
        amplitudes.append(math.hypot(c, s))
    return amplitudes


def measure(a, runs):
    """{variant: [{dp, kt, kt1, runup, forces}]} from the runs whose window lies inside their run."""
    by_dp = {}
    for r in runs:
        if r["end"] + 1e-6 < a.window[1]:
            print("convergence_report: %s ends at %g s, before the window: skipped" % (r["dir"], r["end"]), file=sys.stderr)
            continue
        by_dp.setdefault(r["dp"], {})[r["scene"]] = r
    table = {}
    for dp, scenes in sorted(by_dp.items()):
        # H_t and 2 a1 behind a breakwater stand alone; Kt and Kt1 also need the empty flume at this dp.
        empty = scenes.get("flume_empty")
        if empty is None:
            print("convergence_report: no flume_empty at dp %g: its Kt cannot be formed, only H_t" % dp, file=sys.stderr)
        else:
            h_empty = analyze(a.sphflume, empty, a.window)["columns"]["transmitted"]["mean_height"]
            h1_empty = first_harmonic_height(empty, "transmitted", a.window, paddle_period(read_scene(empty["scene"])))
        for v in ("A", "B"):
            run = scenes.get("breakwater_" + v)
            if run is None:
                continue
            c = analyze(a.sphflume, run, a.window)["columns"]
            spec = read_scene(run["scene"])
            ht = c["transmitted"]["mean_height"]
            ht1 = first_harmonic_height(run, "transmitted", a.window, paddle_period(spec))
            runup = c.get("runup_%s_row1" % v, {}).get("max")
            table.setdefault(v, []).append({"dp": dp, "run": run, "empty": empty, "ht": ht, "ht1": ht1,
                                            "kt": None if empty is None else ht / h_empty,
                                            "kt1": None if empty is None else ht1 / h1_empty,
                                            "runup": None if runup is None else runup - still_water_level(spec),
                                            "forces": plate_forces(a.sphflume, run, a.window)})
    return table


# The transmission quantities, as the rows of measure() carry them: (key, name in the tables,
# panel of the plot, symbol and where, in the A/B verdict). One list, so that a name cannot
# change in the tables without the verdict.
TRANSMISSION = (("kt", "Kt", "Kt", "Kt", "at the finest dp with an empty flume"),
                ("kt1", "Kt1", "Kt", "Kt1", "at the finest dp with an empty flume"),
                ("ht", "H_t (m)", "H_t (m)", "H_t", "at the finest dp"),
                ("ht1", "2 a1 transmitted (m)", "H_t (m)", "2a1", "at the finest dp"))


def quantities(rows):
    """[(name, panel, [(dp, value)])] of every quantity the rows carry: Kt, Kt1 (at the dp with an
    empty flume), the transmitted H_t and 2 a1 behind the plates, run-up, and per
    row of plates its peak net force, its significant peak F1/3 and its first-harmonic amplitude
    (kN/m). The panel is the plot's: Kt beside Kt1, a row's force beside the other variant's same
    row."""
    def series(key):
        return [(r["dp"], r[key]) for r in rows if r[key] is not None]
    out = [(name, panel, series(key)) for key, name, panel, _, _ in TRANSMISSION] + [("run-up (m)", "run-up (m)", series("runup"))]
    for row in sorted({k for r in rows for k in r["forces"]}):
        for key, label in (("max", "peak net force"), ("significant_peak", "significant peak net force F1/3"),
                           ("first_harmonic", "net force, 1st harmonic")):
            pts = [(r["dp"], r["forces"][row][key] / 1000.0) for r in rows if r["forces"].get(row, {}).get(key) is not None]
            out.append(("%s %s (kN/m)" % (row, label), "%s %s (kN/m)" % (row.rsplit("_", 1)[-1], label), pts))
    return [q for q in out if q[2]]


def fmt(x, spec="%.3f"):
    return "-" if x is None else spec % x


def kn(newtons):
    """A force per metre (N/m, or None) in kN/m to one decimal, '-' for none."""
    return fmt(None if newtons is None else newtons / 1000.0, "%.1f")


def verdict(results, what, symbol, finest):
    """One sentence: whether A and B's values of the quantity `what` differ beyond their
    uncertainties at the finest dp that has it."""
    a, b = results[("A", what)], results[("B", what)]
    judged = {True: "survives resolution: it exceeds the two uncertainties together",
              False: "does not survive resolution: it lies within the two uncertainties together",
              None: "cannot be judged: one dp only"}[difference_survives(a, b)]
    return "- %s_A - %s_B %s = %+.3f: the A/B difference %s." % (symbol, symbol, finest, a["finest"] - b["finest"], judged)


def report(a, table):
    lines = ["# Kt of the seed's study against dp", "",
             "Kt = H_t / H_empty at the gauge 'transmitted', zero up-crossing mean height over t = %g-%g s." % tuple(a.window), "",
             "Kt1 is the same ratio of the first harmonics (2 a1 at the paddle frequency). The plate forces are the net horizontal "
             "force on each row (upstream face less downstream face, kN per metre of width): its peak over the window (one "
             "sample), its significant peak F1/3 (the mean crest of the highest third of the force's waves, one a paddle period "
             "between up-crossings of its first harmonic, none under three whole waves in the window; the number of whole waves "
             "in brackets) and the "
             "amplitude of its first harmonic.", "",
             "H_t and 2 a1 are the transmitted zero up-crossing mean height and first harmonic's height behind the plates, which need "
             "no empty flume: where a dp has none, its Kt and Kt1 are '-'.", "",
             "| variant | dp (m) | Kt | Kt1 | H_t (m) | 2 a1 (m) | run-up H_P (m) | peak net force per row (kN/m) "
             "| F1/3 net force per row (kN/m) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for v, rows in sorted(table.items()):
        for r in sorted(rows, key=lambda r: -r["dp"]):
            by_row = sorted(r["forces"].items())
            forces = ", ".join("%s %s" % (row, kn(f["max"])) for row, f in by_row) or "-"
            significant = ", ".join("%s %s (%d waves)" % (row, kn(f["significant_peak"]), f["peak_waves"]) for row, f in by_row) or "-"
            lines.append("| %s | %g | %s | %s | %.3f | %.3f | %s | %s | %s |" % (
                v, r["dp"], fmt(r["kt"]), fmt(r["kt1"]), r["ht"], r["ht1"], fmt(r["runup"], "%.2f"), forces, significant))
    lines += ["", "| variant | quantity | finest | extrapolated | observed order | uncertainty | how |", "|---|---|---|---|---|---|---|"]
    results = {}
    for v, rows in sorted(table.items()):
        for what, _, pts in quantities(rows):
            res = richardson(pts)
            results[(v, what)] = res
            lines.append("| %s | %s | %s | %s | %s | %s | %s |" % (v, what, fmt(res["finest"]), fmt(res["extrapolated"]), fmt(res["order"], "%.2f"),
                                                             fmt(res["uncertainty"]), res["note"]))
    judged = [verdict(results, what, symbol, finest) for _, what, _, symbol, finest in TRANSMISSION
              if ("A", what) in results and ("B", what) in results]
    if judged:
        lines += [""] + judged + ["", "The seed: Kt_A about 0.43, Kt_B about 0.63 from its transmitted heights; both variants "
                                      "have porosity 0.5."]
    return "\n".join(lines) + "\n"


def plot(table, path):
    """convergence.png: each quantity against dp per variant, with its extrapolated value at
    dp = 0 and its uncertainty as an error bar."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = {}
    for v, rows in sorted(table.items()):
        for what, panel, pts in quantities(rows):
            panels.setdefault(panel, []).append((v, what, pts))
    cols = min(3, len(panels))
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.4 * cols, 3.4 * rows), squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    for ax, (key, series) in zip(axes.flat, sorted(panels.items())):
        for v, what, pts in series:
            pts = sorted(pts)
            line, = ax.plot([d for d, _ in pts], [f for _, f in pts], "o-", label="%s %s" % (v, what.split(" (")[0]))
            res = richardson(pts)
            if res["extrapolated"] is not None:
                ax.errorbar([0.0], [res["extrapolated"]], yerr=[res["uncertainty"]], fmt="s", color=line.get_color(), capsize=4)
        ax.set_xlabel("dp (m)")
        coarsest = max(d for _, _, pts in series for d, _ in pts)
        ax.set_xlim(-0.05 * coarsest, 1.1 * coarsest)  # dp = 0 and the coarsest run both inside the frame
        ax.set_title(key, fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("The seed's study against dp (squares at dp = 0: Richardson-extrapolated, bars: uncertainty)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_transmitted(table, window, path):
    """OUT_transmitted.png: the level at the gauge 'transmitted' behind each variant at every dp (and
    the empty flume's, dashed, at each dp that has one) over the window and 2 s either side, where
    one sees which crests move H_t from one dp to the next."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    span = (window[0] - 2.0, window[1] + 2.0)
    fig, axes = plt.subplots(len(table), 1, figsize=(10, 3.2 * len(table)), sharex=True, squeeze=False)
    for ax, (v, rows) in zip(axes[:, 0], sorted(table.items())):
        for r in sorted(rows, key=lambda r: -r["dp"]):
            pts = gauge_series(r["run"], "transmitted", span)
            line, = ax.plot([t for t, _ in pts], [z for _, z in pts], label="%s, dp %g: H_t %.3f m" % (v, r["dp"], r["ht"]))
            if r["empty"] is not None:
                pts = gauge_series(r["empty"], "transmitted", span)
                ax.plot([t for t, _ in pts], [z for _, z in pts], "--", lw=0.8, color=line.get_color(), label="empty flume, dp %g" % r["dp"])
        ax.axvspan(window[0], window[1], color="0.9", zorder=0)
        ax.set_ylabel("level at 'transmitted' (m)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    axes[-1, 0].set_xlabel("t (s); shaded: the window")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plots(table, window, stem):
    """STEM.png (every quantity against dp) and STEM_transmitted.png (the level behind each
    variant at every dp); returns their paths."""
    png, levels = stem + ".png", stem + "_transmitted.png"
    plot(table, png)
    plot_transmitted(table, window, levels)
    return png, levels


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="+", metavar="RUN_DIR")
    p.add_argument("--window", type=float, nargs=2, default=[21.6, 29.6], metavar=("T0", "T1"))
    p.add_argument("--sphflume", default=os.path.join(REPO, "build", "core", "sphflume"))
    p.add_argument("--out", default=os.path.join(REPO, "out", "convergence.md"))
    a = p.parse_args()
    missing = [d for d in a.runs if not os.path.isdir(d)]
    if missing:
        print("convergence_report: no such folder: %s" % ", ".join(missing), file=sys.stderr)
        return 2
    try:
        table = measure(a, find_runs(a.runs))
    except AnalysisError as e:
        print("convergence_report: the analysis failed: %s" % e, file=sys.stderr)
        return 4
    if not table:
        print("convergence_report: no finished breakwater run under %s" % " ".join(a.runs), file=sys.stderr)
        return 2
    text = report(a, table)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        f.write(text)
    png, levels = plots(table, a.window, os.path.splitext(a.out)[0])
    print(text, end="")
    print("convergence_report: written to", a.out, "with", png, "and", levels)
    return 0


if __name__ == "__main__":
    sys.exit(main())

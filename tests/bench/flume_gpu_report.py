#!/usr/bin/env python3
"""Figures of the whole flume runs made on the GPU machine (issues 5 and 6).

    /usr/bin/python3 tests/bench/flume_gpu_report.py RUNS_DIR [--sphflume build/core/sphflume]
                                                     [--out RUNS_DIR/flume_gpu.md]

RUNS_DIR holds one folder per run, as tests/bench/flume_gpu_device.sh leaves them (summary.json,
gauges.csv, log). Every number comes from the run's own files through `sphflume analyze`:
  - each run's size, steps, wall time and particle-steps/s (VALIDATION §6);
  - Kt = H_t / H_empty at the gauge 10 m behind the structure, the empty flume at the same dp,
    over the last 8 s (two periods); the run-up on the upstream row and the reflection in front;
    Kt of each variant against its finest run;
  - flume_long: the wave height along 5 wavelengths, each gauge over the same part of the wave
    train (the window moves with the group velocity);
  - flume_short: H at L1 against the target (H/dp >= 20), and the second harmonic split into
    its bound and free waves with first- and second-order (Madsen) piston motion.
"""
import argparse
import json
import math
import os
import sys

import numpy

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
SCENES = os.path.join(REPO, "states", "scenes")
sys.path.insert(0, os.path.join(REPO, "states"))
from convergence_report import first_harmonic_height, gauge_series, series_harmonics, sphflume_analyze, wavenumber  # noqa: E402  (2 a1, the measure the study uses too)
STILL_WATER = 6.0  # m, the depth of every flume scene
STEADY_PERIODS = 3  # periods between the group front's passage at L4 and the steady-train window
PAPER_MAX_TRANSMITTED = {"breakwater_A": 0.65, "breakwater_B": 0.95}  # m, Rosic et al. (2021)


def parse():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs")
    p.add_argument("--sphflume", default=os.path.join(REPO, "build", "core", "sphflume"))
    # Beside the runs by default: a committed table in results/ is replaced only when asked for.
    p.add_argument("--out")
    a = p.parse_args()
    a.out = a.out or os.path.join(a.runs, "flume_gpu.md")
    return a


def load_runs(root):
    runs = []
    for label in sorted(os.listdir(root)):
        d = os.path.join(root, label)
        path = os.path.join(d, "summary.json")
        if not os.path.isfile(path):
            print("flume_gpu_report: %s has no summary.json (the run did not finish writing); skipped" % label, file=sys.stderr)
            continue
        with open(path) as f:
            s = json.load(f)
        runs.append({"label": label, "dir": d, "summary": s, "scene": s["scene"], "dp": s["dp"], "end": s["sim_time"]})
    return runs


def analyze(a, run, t0, t1, extra=()):
    cmd = [a.sphflume, "analyze", os.path.join(run["dir"], "gauges.csv"), "--from", "%g" % t0, "--to", "%g" % t1]
    cmd += list(extra)
    if extra:
        cmd += ["--scene", os.path.join(SCENES, run["scene"] + ".json")]
    return sphflume_analyze(cmd)


def group_velocity(period, depth):
    k = wavenumber(period, depth)
    c = 2 * math.pi / period / k
    return c * 0.5 * (1 + 2 * k * depth / math.sinh(2 * k * depth)), 2 * math.pi / k


def fmt(x, spec="%.3f"):
    return spec % x if x is not None and not (isinstance(x, float) and math.isnan(x)) else "-"


def speed_table(runs):
    lines = ["| run | scene | dp (m) | particles | steps | simulated s | wall s | particle-steps/s | sampling s | status |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        s = r["summary"]
        lines.append("| %s | %s | %g | %d | %d | %.2f | %.1f | %.3g | %.2f | %s |" % (
            r["label"], r["scene"], r["dp"], s["particles"], s["steps"], s["sim_time"], s["wall_s"], s["particle_steps_per_s"],
            s.get("sample_seconds", float("nan")), s["status"]))
    devices = sorted({r["summary"]["device"] for r in runs})
    return lines + ["", "Device: " + "; ".join(devices) + ". Wall time is the time spent advancing (generation and "
                    "file writing excluded); sampling is the part of it spent on gauges and probes."]


def transmission(a, runs):
    full = [r for r in runs if r["scene"] in ("flume_empty", "breakwater_A", "breakwater_B") and r["end"] >= 29.9]
    empty = {r["dp"]: r for r in full if r["scene"] == "flume_empty"}
    lines = ["| scene | dp (m) | H at L1 (m) | H transmitted (m) | Kt | max transmitted H (m) | paper max (m) | run-up H_P (m) | Kr |",
             "|---|---|---|---|---|---|---|---|---|"]
    kts = {}
    if not full:
        return []
    for r in sorted(full, key=lambda r: (r["scene"], -r["dp"])):
        t0, t1 = r["end"] - 8.0, r["end"]
        st = analyze(a, r, t0, t1, ["--reflection", "mf1,mf2,mf3"])
        c = st["columns"]
        ht = c["transmitted"]["mean_height"]
        kt = None
        if r["scene"] != "flume_empty" and r["dp"] in empty:
            he = analyze(a, empty[r["dp"]], t0, t1)["columns"]["transmitted"]["mean_height"]
            kt = ht / he if ht and he else None
            kts.setdefault(r["scene"], []).append((r["dp"], kt))
        runup = [v["max"] for k, v in c.items() if k.startswith("runup_") and k.endswith("_row1")]
        lines.append("| %s | %g | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scene"], r["dp"], fmt(c["L1"]["mean_height"], "%.2f"), fmt(ht, "%.2f"), fmt(kt, "%.2f"),
            fmt(c["transmitted"]["max_height"], "%.2f"), PAPER_MAX_TRANSMITTED.get(r["scene"], "-"),
            fmt(runup[0] - STILL_WATER if runup and runup[0] is not None else None, "%.2f"),
            fmt(st["reflection"]["coefficient"], "%.3f")))
    lines += ["", "Statistics over the last 8 s (two periods) of each 30 s run; Kt = H_t / H_empty at x = 54 m with the "
              "empty flume at the same dp; run-up: highest level 2h upstream of the upstream row above still water; Kr from "
              "mf1-mf3 (Mansard & Funke)."]
    for scene, points in sorted(kts.items()):
        points.sort(key=lambda p: p[0])
        finest = points[0]
        if len(points) > 1 and finest[1]:
            lines += ["", "Kt of %s against its finest run (dp %g m, Kt %.3f): " % (scene, finest[0], finest[1]) + ", ".join(
                "dp %g m: %.3f (%+.1f %%)" % (dp, kt, 100 * (kt / finest[1] - 1)) for dp, kt in points[1:] if kt)]
    return lines


def decay(a, runs):
    lines = []
    for r in [r for r in runs if r["scene"] == "flume_long"]:
        with open(os.path.join(SCENES, "flume_long.json")) as f:
            scene = json.load(f)
        wave = next(s["motion"]["wave"] for s in scene["solids"] if "motion" in s)
        cg, length = group_velocity(wave["period"], wave["depth"])
        piston = 2.0  # m, the piston's rest face
        gauges = [g for g in scene["gauges"] if g["name"] in ("L1", "L2", "L3", "L4", "L5")]
        # The window at L1 starts after the ramp (6 s) and the travel to L1; each further gauge
        # looks at the same part of the train, cg later.
        start_l1 = wave["ramp"] + (gauges[0]["x"] - piston) / cg + wave["period"]
        rows, heights = [], []
        for g in gauges:
            t0 = start_l1 + (g["x"] - gauges[0]["x"]) / cg
            t1 = t0 + 2 * wave["period"]
            wavelengths = (g["x"] - piston) / length
            if t1 > r["end"] + 1e-6:
                rows.append("| %s | %.1f | %.2f | window %.1f-%.1f s is past the run's end |  |  |" % (g["name"], g["x"], wavelengths, t0, t1))
                continue
            h = analyze(a, r, t0, t1)["columns"][g["name"]]["mean_height"]
            h1 = first_harmonic_height(r, g["name"], (t0, t1), wave["period"])  # the window holds two whole periods
            heights.append((g["name"], wavelengths, h, h1))
            rows.append("| %s | %.1f | %.2f | %.1f-%.1f | %.3f (%+.1f %% of H) | %.3f |" % (
                g["name"], g["x"], wavelengths, t0, t1, h, 100 * (h / wave["height"] - 1), h1))
        lines += ["### %s (%s)" % (r["label"], r["summary"]["scheme"]), "",
                  "dp %g m, %.0f s: group velocity %.2f m/s, L = %.1f m." % (r["dp"], r["end"], cg, length), "",
                  "| gauge | x (m) | wavelengths from the piston | window (s) | H, zero up-crossing (m) | first harmonic 2 a1 (m) |",
                  "|---|---|---|---|---|---|"] + rows
        if len(heights) >= 2:
            (n0, _, h0, f0), (n1, _, h1, f1) = heights[0], heights[-1]
            lines += ["", "Decay %s -> %s: %.1f %% (first harmonic: %.1f %%); %s against the target H = %.2f m: %+.1f %%." % (
                n0, n1, 100 * (1 - h1 / h0), 100 * (1 - f1 / f0), n1, wave["height"], 100 * (h1 / wave["height"] - 1)),
                "The 2-period window holds one whole wave, whose zero up-crossing height also moves with the "
                "harmonics (bound and free second harmonics beat along the flume); 2 a1, the amplitude at the paddle "
                "frequency, does not, and for a Stokes wave it equals the linear (Biesel) target."]
        fit = [(x, f) for name, x, h, f in heights if name in ("L1", "L2", "L3", "L4")]
        if len(fit) == 4:  # the speed-against-error report's flume_long axis, the same fit
            lines += ["", "2 a1 lost per wavelength, least-squares slope of ln 2 a1 against x over L1-L4: %.2f %%." % (
                loss_per_wavelength(fit))]
        lines += steady_train(a, r, wave, scene["gauges"], piston, cg, length)
    return lines


def loss_per_wavelength(points):
    """points: [(x in wavelengths, height)]; the fraction lost per wavelength, in %, from the
    least-squares slope of ln height against x."""
    return loss_with_error(points)[0]


def loss_with_error(points):
    """(loss per wavelength in %, its standard error in %) from the least-squares slope of ln
    height against x; the error from the residuals (n - 2 degrees of freedom), None for two
    points."""
    x = numpy.array([p[0] for p in points])
    y = numpy.log([p[1] for p in points])
    slope, icpt = numpy.polyfit(x, y, 1)
    se = None
    if len(points) > 2:
        res = y - (slope * x + icpt)
        se = 100 * math.sqrt((res ** 2).sum() / (len(points) - 2) / ((x - x.mean()) ** 2).sum())
    return 100 * (1 - math.exp(slope)), se


def steady_train(a, run, wave, gauges, piston, cg, length):
    """Every gauge from L1 to L4 over one common window in the steady train. The windows that
    follow the group front by one period see, at the far gauges, the dispersive front of the
    train (a leading wave 10 % high, then one 15 % low, about 2.5 periods long at L4), which hides
    part of the loss: NOTES_WAVES, 2026-12-19 (4). This window opens STEADY_PERIODS after the
    front has passed L4 and lasts three periods; the gauges one wavelength apart see the same
    phase of any standing pattern the absorber's small reflection makes. a2 and a3 show the
    free harmonics the paddle sheds beating against the bound ones (NOTES_WAVES, 2026-12-20
    (2)): H moves with them, 2 a1 hardly."""
    ends = [g for g in gauges if g["name"] in ("L1", "L4")]
    t0 = wave["ramp"] + (ends[-1]["x"] - piston) / cg + STEADY_PERIODS * wave["period"]
    t1 = t0 + 3 * wave["period"]
    if t1 > run["end"] + 1e-6:
        return ["", "Steady train: the window %.1f-%.1f s is past the run's end (run flume_long to %.0f s)." % (t0, t1, math.ceil(t1))]
    stats = analyze(a, run, t0, t1)["columns"]
    between = sorted((g for g in gauges if ends[0]["x"] <= g["x"] <= ends[-1]["x"]), key=lambda g: g["x"])
    rows, h_fit, a_fit, rms_fit = [], {}, {}, {}
    for g in between:
        h = stats[g["name"]]["mean_height"]
        series = gauge_series(run, g["name"], (t0, t1))  # one read for the harmonics and the rms
        a1, a2, a3 = series_harmonics(series, wave["period"], (1, 2, 3))
        h1 = 2 * a1
        x = (g["x"] - piston) / length
        rms = numpy.std([z for _, z in series])  # every harmonic's energy: a loss of it is dissipation, not a hand-over
        h_fit[g["name"]], a_fit[g["name"]], rms_fit[g["name"]] = (x, h), (x, h1), (x, rms)
        rows.append("| %s | %.1f | %.3f (%+.1f %% of H) | %.3f | %.3f | %.3f | %.4f |" % (
            g["name"], g["x"], h, 100 * (h / wave["height"] - 1), h1, a2, a3, rms))
    four = [n for n in ("L1", "L2", "L3", "L4") if n in h_fit]
    h_all, a_all = loss_with_error(list(h_fit.values())), loss_with_error(list(a_fit.values()))
    rms_all = loss_with_error(list(rms_fit.values()))
    return ["", "Steady train, every gauge over %.1f-%.1f s:" % (t0, t1), "",
            "| gauge | x (m) | H, zero up-crossing (m) | first harmonic 2 a1 (m) | a2 (m) | a3 (m) | surface rms (m) |",
            "|---|---|---|---|---|---|---|"] + rows + [
            "", "Lost per wavelength over L1-L4 in the steady train: H %.2f %%, 2 a1 %.2f %%." % (
                loss_per_wavelength([h_fit[n] for n in four]), loss_per_wavelength([a_fit[n] for n in four])),
            "Over all %d gauges from L1 to L4 (slope and its standard error): H %.2f +- %.2f %%, 2 a1 %.2f +- %.2f %%, "
            "surface rms %.2f +- %.2f %% (the square root of the wave energy: what the rms loses is dissipated, what 2 a1 "
            "loses beyond it went to other frequencies)." % (
                len(rows), h_all[0], h_all[1], a_all[0], a_all[1], rms_all[0], rms_all[1])]


def harmonics(a, runs):
    lines = []
    short = [r for r in runs if r["scene"] == "flume_short"]
    if not short:
        return lines
    lines += ["| run | dp (m) | H/dp | H at L1, 18-28 s (m) | vs 1.5 m | bound 2nd harmonic (m) | free 2nd harmonic (m) | Stokes bound (m) |",
              "|---|---|---|---|---|---|---|---|"]
    for r in short:
        h = analyze(a, r, 18.0, 28.0)["columns"]["L1"]["mean_height"]
        sh = analyze(a, r, 24.0, min(36.0, r["end"]), ["--harmonics", "h08,h12,h16,h20,L1"])["second_harmonic"]
        lines.append("| %s | %g | %.0f | %.3f | %+.1f %% | %.4f | %.4f | %.4f |" % (
            r["label"], r["dp"], 1.5 / r["dp"], h, 100 * (h / 1.5 - 1), sh["bound_amplitude"], sh["free_amplitude"], sh["stokes_bound_amplitude"]))
    return lines + ["", "Second harmonic: least-squares split over gauges h08, h12, h16, h20, L1, t = 24-36 s "
                    "(`sphflume analyze --harmonics`)."]


def main():
    a = parse()
    runs = load_runs(a.runs)
    if not runs:
        sys.exit("flume_gpu_report: no finished runs in " + a.runs)
    out = ["# Whole flume runs on the GPU", "", "Made by `tests/bench/flume_gpu_device.sh` on the GPU machine and "
           "`tests/bench/flume_gpu_report.py` here.", "", "## Speed", ""] + speed_table(runs)
    for title, part in (("Transmission (issue 5)", transmission(a, runs)), ("Wave height along 5 wavelengths", decay(a, runs)),
                        ("Generation at H/dp >= 20, and Madsen's correction", harmonics(a, runs))):
        if part:
            out += ["", "## " + title, ""] + part
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(out) + "\n")
    print("\n".join(out))


if __name__ == "__main__":
    main()

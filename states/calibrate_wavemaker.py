#!/usr/bin/python3
"""Calibrate a scene's wavemaker as a laboratory does: run the flume, measure the wave height at
a gauge, scale the piston's height_gain, and repeat until the gauge reads the scene's target H.

  /usr/bin/python3 states/calibrate_wavemaker.py SCENE.json --gauge L1 [L2 ...] --window 21.6 29.6 \\
      [--tolerance 0.005] [--iterations 4] \\
      [--sphflume build/core/sphflume] [--backend auto|cpu|cuda] [--threads N] \\
      [--set KEY=VALUE]... [--out out/calibration]

Why: wavemaker theory (Biesel, second order, stream function) gives the stroke of an ideal
piston; a steep wave comes out a few per cent low (the flume's H 1.5 m, H/L 0.065: 3.8 % at L1),
as in laboratory flumes, which calibrate their transfer the same way.

Each iteration is a whole `sphflume run` to the window's end (in OUT/iterN), with
solids.I.motion.wave.height_gain set; the measure is the zero up-crossing mean height H of the
gauge over the window (`sphflume analyze`), the height the scene asks for; with several gauges,
the mean of their H, which averages out the beat of a free second harmonic along the flume (H
at one gauge can sit in a dip of it). The first new gain is
the old one times target / measured, later ones come from the secant through the last two. It
stops when the measure is within --tolerance (relative) of the target.

OUT holds calibration.json (every iteration so far: a rerun with the same OUT continues from it
and reruns nothing), calibration.md (the table and the line to use), calibration.png (the
gauge's record per iteration and the measure against the gain) and, once converged,
calibrated.json: the scene with the gain written in.
Exit codes: 0 converged, 2 bad input, 3 not converged (within --iterations, or the next gain
would leave the scene's range; the results are kept), 4 a run or its analysis failed (named).
"""
import argparse
import hashlib
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from convergence_report import gauge_series, wavemaker  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def fail(message, code=2):
    print("calibrate_wavemaker: " + message, file=sys.stderr)
    sys.exit(code)


def run_iteration(a, index, gain, folder):
    os.makedirs(folder, exist_ok=True)
    cmd = [a.sphflume, "run", a.scene, "--out", folder, "--backend", a.backend,
           "--set", "run.end_time=%g" % a.window[1], "--set", "solids.%d.motion.wave.height_gain=%.6f" % (index, gain)]
    for kv in a.set:
        cmd += ["--set", kv]
    if a.threads:
        cmd += ["--threads", str(a.threads)]
    log = os.path.join(folder, "run.log")
    with open(log, "w") as f:
        rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT).returncode
    if rc != 0:
        fail("the run with height_gain %.6f failed (exit %d); see %s" % (gain, rc, log), 4)


def gauges_named(a):
    return a.gauge[0] if len(a.gauge) == 1 else "the mean of " + ", ".join(a.gauge)


def measure(a, folder):
    """The mean of the gauges' H over the window, and each gauge's H."""
    cmd = [a.sphflume, "analyze", os.path.join(folder, "gauges.csv"), "--from", "%g" % a.window[0], "--to", "%g" % a.window[1]]
    analyzed = subprocess.run(cmd, capture_output=True, text=True)
    if analyzed.returncode != 0:
        fail("sphflume analyze failed on %s: %s" % (folder, analyzed.stderr.strip()), 4)
    columns = json.loads(analyzed.stdout)["columns"]
    heights = {}
    for g in a.gauge:
        column = columns[g]
        if not column.get("waves") or not isinstance(column.get("mean_height"), (int, float)) or not column["mean_height"] > 0:
            fail("gauge '%s' records no whole wave over %g-%g s in %s: start the window later or run longer"
                 % (g, a.window[0], a.window[1], folder), 4)
        heights[g] = column["mean_height"]
    return sum(heights.values()) / len(heights), heights


def next_gain(history, target):
    g1, h1 = history[-1]["gain"], history[-1]["measured"]
    if len(history) >= 2:
        g0, h0 = history[-2]["gain"], history[-2]["measured"]
        if abs(g1 - g0) > 1e-4 and (h1 - h0) * (g1 - g0) > 0:  # the secant, while the gauge rises with the gain
            return g1 + (target - h1) * (g1 - g0) / (h1 - h0)
    return g1 * target / h1


def report(a, history, target, converged, index, scene):
    label, several = "H", len(a.gauge) > 1
    lines = ["# Wavemaker calibration of %s" % os.path.basename(a.scene), "",
             "Target %s %.4g m at %s over %g-%g s; tolerance %.2g %%; overrides: %s." %
             (label, target, gauges_named(a), a.window[0], a.window[1], 100 * a.tolerance, " ".join(a.set) or "none"), "",
             "| iteration | height_gain | %s (m) | error |%s" % (label, "".join(" %s at %s (m) |" % (label, g) for g in a.gauge) if several else ""),
             "|---|---|---|---|" + "---|" * (len(a.gauge) if several else 0)]
    for i, h in enumerate(history):
        lines.append("| %d | %.4f | %.4f | %+.2f %% |" % (i + 1, h["gain"], h["measured"], 100 * (h["measured"] / target - 1))
                     + ("".join(" %.4f |" % h["heights"][g] for g in a.gauge) if several else ""))
    best = history[-1]
    lines += ["", ("Converged: use `--set solids.%d.motion.wave.height_gain=%.4f` (written into calibrated.json)."
                   % (index, best["gain"])) if converged else
              "Not converged in %d iterations; rerun with a larger --iterations and the same --out to go on." % len(history)]
    with open(os.path.join(a.out, "calibration.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    if converged:
        scene["solids"][index]["motion"]["wave"]["height_gain"] = round(best["gain"], 4)
        with open(os.path.join(a.out, "calibrated.json"), "w") as f:
            json.dump(scene, f, indent=2)
    plot(a, history, target, label)


def plot(a, history, target, label):
    try:
        import matplotlib
    except ImportError:  # a headless GPU machine: the table is the result, the plot can be made later
        print("calibrate_wavemaker: no matplotlib here, so no calibration.png", file=sys.stderr)
        return
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.2))
    for i, h in enumerate(history):
        rows = gauge_series({"dir": h["dir"]}, a.gauge[0], a.window)
        left.plot([t for t, _ in rows], [z for _, z in rows], lw=1, label="gain %.4f: %s %.4f m" % (h["gain"], label, h.get("heights", {}).get(a.gauge[0], h["measured"])))
    left.set_xlabel("t (s)")
    left.set_ylabel("level at %s (m)" % a.gauge[0])
    left.set_title("record at %s per iteration" % a.gauge[0])
    left.legend(fontsize=8)
    right.plot([h["gain"] for h in history], [h["measured"] for h in history], "o-")
    right.axhline(target, color="k", lw=1, label="target %.4g m" % target)
    right.axhspan(target * (1 - a.tolerance), target * (1 + a.tolerance), color="g", alpha=0.15, label="tolerance")
    right.set_xlabel("height_gain")
    right.set_ylabel("%s, %s (m)" % (label, gauges_named(a)))
    right.set_title("measure against the gain")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "calibration.png"), dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scene")
    p.add_argument("--gauge", required=True, nargs="+", help="one gauge, or several whose mean H is calibrated")
    p.add_argument("--window", nargs=2, type=float, required=True, metavar=("T0", "T1"))
    p.add_argument("--tolerance", type=float, default=0.005)
    p.add_argument("--iterations", type=int, default=4)
    p.add_argument("--sphflume", default=os.path.join(REPO, "build", "core", "sphflume"))
    p.add_argument("--backend", default="auto")
    p.add_argument("--threads", type=int)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--out", default=os.path.join("out", "calibration"))
    a = p.parse_args()
    if not os.path.isfile(a.scene):
        fail("no scene file %s" % a.scene)
    if not (0 < a.tolerance < 0.2) or a.iterations < 1 or not (0 <= a.window[0] < a.window[1]):
        fail("need 0 < --tolerance < 0.2, --iterations >= 1 and 0 <= T0 < T1 for --window")
    if any(".motion" in kv.split("=")[0] for kv in a.set):
        fail("--set may not change the wavemaker (%s): the target and the gain come from the scene file; edit it instead"
             % ", ".join(kv for kv in a.set if ".motion" in kv.split("=")[0]))
    if not os.access(a.sphflume, os.X_OK):
        fail("no sphflume at %s (build it, or pass --sphflume)" % a.sphflume)
    with open(a.scene) as f:
        scene = json.load(f)
    try:
        index, wave = wavemaker(scene)
    except ValueError as e:
        fail(str(e))
    names = [g["name"] for g in scene.get("gauges", [])]
    for g in a.gauge:
        if g not in names:
            fail("the scene has no gauge '%s' (its gauges: %s)" % (g, ", ".join(names)))
    if len(set(a.gauge)) != len(a.gauge):
        fail("--gauge names a gauge twice (%s)" % " ".join(a.gauge))
    checked = subprocess.run([a.sphflume, "check", a.scene] + sum((["--set", kv] for kv in a.set), []),
                             capture_output=True, text=True)
    if checked.returncode != 0:
        fail("the scene does not read: " + checked.stderr.strip())
    target = wave["height"]
    os.makedirs(a.out, exist_ok=True)
    state_path = os.path.join(a.out, "calibration.json")
    with open(a.scene, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    setup = {"scene": os.path.abspath(a.scene), "scene_sha256": digest, "gauge": a.gauge[0] if len(a.gauge) == 1 else a.gauge,
             "window": a.window, "set": a.set, "backend": a.backend}
    history = []
    if os.path.exists(state_path):
        with open(state_path) as f:
            state = json.load(f)
        if state["setup"] != setup:
            fail("%s holds a calibration of another set-up (%s); pass another --out" % (state_path, state["setup"]))
        history = state["history"]
        print("calibrate_wavemaker: %d iteration(s) read from %s" % (len(history), state_path))
    converged = bool(history) and abs(history[-1]["measured"] / target - 1) <= a.tolerance
    while not converged and len(history) < a.iterations:
        gain = next_gain(history, target) if history else wave.get("height_gain", 1.0)
        if not (0.8 <= gain <= 1.25):
            report(a, history, target, False, index, scene)
            fail("the next height_gain %.4f is outside the scene's range [0.8, 1.25]: the gauge does not follow the piston "
                 "(look at %s)" % (gain, os.path.join(a.out, "calibration.png")), 3)
        folder = os.path.abspath(os.path.join(a.out, "iter%d" % (len(history) + 1)))
        print("calibrate_wavemaker: iteration %d: running with height_gain %.4f in %s" % (len(history) + 1, gain, folder), flush=True)
        run_iteration(a, index, gain, folder)
        measured, heights = measure(a, folder)
        history.append({"gain": gain, "measured": measured, "heights": heights, "dir": folder})
        with open(state_path, "w") as f:
            json.dump({"setup": setup, "history": history}, f, indent=1)
        converged = abs(measured / target - 1) <= a.tolerance
        print("calibrate_wavemaker: iteration %d: height_gain %.4f -> %.4f m, %s (target %.4g m, %+.2f %%)"
              % (len(history), gain, measured, gauges_named(a), target, 100 * (measured / target - 1)), flush=True)
    report(a, history, target, converged, index, scene)
    print("calibrate_wavemaker: %s; %s" % ("converged" if converged else "not converged", os.path.join(a.out, "calibration.md")))
    sys.exit(0 if converged else 3)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""states/calibrate_wavemaker.py on a real run: a laboratory flume (tests/python/scenes/lab_flume.json,
H 0.06 m, T 1.2 s in 0.4 m, H/dp 3) whose coarse particles deliver too little height at its two
gauges must be calibrated, on their mean H, to within 1 % of the target in at most three runs, the calibrated
scene must read back with its gain, a rerun with the same folder must rerun nothing, and bad
input must be refused with its name.
    test_calibrate_wavemaker.py SPHFLUME SOURCE_DIR"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

sphflume, source = sys.argv[1], sys.argv[2]
script = os.path.join(source, "states", "calibrate_wavemaker.py")
scene = os.path.join(source, "tests", "python", "scenes", "lab_flume.json")


def calibrate(out, *extra):
    cmd = [sys.executable, script, scene, "--gauge", "L1", "near", "--window", "3.6", "7.2", "--tolerance", "0.01",
           "--iterations", "3", "--sphflume", sphflume, "--backend", "cpu", "--out", out] + list(extra)
    return subprocess.run(cmd, capture_output=True, text=True)


with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "cal")
    r = calibrate(out)
    print(r.stdout + r.stderr)
    check(r.returncode == 0, "the calibration converges (exit %d)" % r.returncode)
    with open(os.path.join(out, "calibration.json")) as f:
        history = json.load(f)["history"]
    first, last = history[0], history[-1]
    check(first["gain"] == 1.0 and first["measured"] < 0.06 * 0.99,
          "the uncalibrated piston falls short by more than the tolerance (%.4f m of 0.06)" % first["measured"])
    check(all(abs(h["measured"] - 0.5 * (h["heights"]["L1"] + h["heights"]["near"])) < 1e-12 for h in history),
          "the measure is the mean of the two gauges' H")
    check(2 <= len(history) <= 3 and abs(last["measured"] / 0.06 - 1) <= 0.01,
          "within 1 %% of 0.06 m after %d runs (%.4f m at gain %.4f)" % (len(history), last["measured"], last["gain"]))
    with open(os.path.join(out, "calibrated.json")) as f:
        calibrated = json.load(f)
    gain = calibrated["solids"][1]["motion"]["wave"]["height_gain"]
    check(abs(gain - last["gain"]) < 1e-4, "calibrated.json carries the gain %.4f" % gain)
    shown = subprocess.run([sphflume, "check", os.path.join(out, "calibrated.json")], capture_output=True, text=True)
    check(shown.returncode == 0 and "height_gain %g" % gain in shown.stdout, "sphflume check reads the calibrated scene back")
    check(os.path.exists(os.path.join(out, "calibration.png")) and os.path.exists(os.path.join(out, "calibration.md")),
          "the table and the plot are written")
    again = calibrate(out)
    check(again.returncode == 0 and "read from" in again.stdout and "running" not in again.stdout
          and not os.path.exists(os.path.join(out, "iter%d" % (len(history) + 1))), "a rerun with the same folder reruns nothing")
    other = calibrate(out, "--set", "physics.alpha=0.02")
    check(other.returncode == 2 and "another set-up" in other.stderr, "a folder of another set-up is refused: " + other.stderr.strip())
    own = calibrate(os.path.join(tmp, "own"), "--set", "solids.1.motion.wave.height_gain=1.1")
    check(own.returncode == 2 and "may not change the wavemaker" in own.stderr, "a --set of the wavemaker is refused: " + own.stderr.strip())
    bad = subprocess.run([sys.executable, script, scene, "--gauge", "L9", "--window", "3.6", "7.2", "--sphflume", sphflume,
                          "--out", os.path.join(tmp, "bad")], capture_output=True, text=True)
    check(bad.returncode == 2 and "no gauge 'L9'" in bad.stderr and "near, L1" in bad.stderr,
          "an unknown gauge is refused with the scene's gauges: " + bad.stderr.strip())
    twice = subprocess.run([sys.executable, script, scene, "--gauge", "L1", "L1", "--window", "3.6", "7.2", "--sphflume", sphflume,
                            "--out", os.path.join(tmp, "twice")], capture_output=True, text=True)
    check(twice.returncode == 2 and "names a gauge twice" in twice.stderr, "a gauge named twice is refused: " + twice.stderr.strip())

finish()

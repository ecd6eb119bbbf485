#!/usr/bin/env python3
"""states/convergence_report.py: Richardson extrapolation and the A/B verdict on known data.
    test_convergence_report.py SPHFLUME SOURCE_DIR
Kt_A(dp) = 0.5 + 40 dp^2 and Kt_B(dp) = 0.7 + 20 dp (second and first order) must come back
from synthetic gauge records (sine waves of those heights, through `sphflume analyze`) with
the extrapolated 0.5 and 0.7 and orders 2 and 1; oscillating and two-level data must not be
extrapolated."""
import json
import math
import os
import subprocess
import sys
import tempfile

sphflume, source = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(source, "states"))
import convergence_report as C  # noqa: E402

failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


# The functions alone.
r = C.richardson([(0.05, 0.5 + 40 * 0.05 ** 2), (0.025, 0.5 + 40 * 0.025 ** 2), (0.0125, 0.5 + 40 * 0.0125 ** 2)])
check(abs(r["extrapolated"] - 0.5) < 1e-12 and abs(r["order"] - 2) < 1e-9, "second-order data extrapolate to 0.5, order 2 (%s)" % r)
r = C.richardson([(0.05, 0.80), (0.025, 0.70), (0.0125, 0.75)])
check(r["extrapolated"] is None and abs(r["uncertainty"] - 0.05) < 1e-12, "oscillating data: no extrapolation, uncertainty |f1 - f2|")
r = C.richardson([(0.05, 0.80), (0.025, 0.70)])
check(r["extrapolated"] is None and abs(r["uncertainty"] - 0.10) < 1e-12, "two dp: uncertainty |f1 - f2|")
close = C.difference_survives({"finest": 0.60, "uncertainty": 0.05}, {"finest": 0.68, "uncertainty": 0.05})
apart = C.difference_survives({"finest": 0.50, "uncertainty": 0.02}, {"finest": 0.70, "uncertainty": 0.03})
check(close is False and apart is True, "a difference of 0.08 within uncertainties 0.05 + 0.05 does not survive; 0.20 against 0.05 does")

# End to end, through sphflume analyze on synthetic records.
kt = {"A": lambda dp: 0.5 + 40 * dp * dp, "B": lambda dp: 0.7 + 20 * dp}
h_empty, period = 1.5, 4.0
with tempfile.TemporaryDirectory() as tmp:
    for dp in (0.05, 0.025, 0.0125):
        for scene, height in (("flume_empty", h_empty), ("breakwater_A", h_empty * kt["A"](dp)), ("breakwater_B", h_empty * kt["B"](dp))):
            d = os.path.join(tmp, "dp%g" % dp, scene)
            os.makedirs(d)
            with open(os.path.join(d, "summary.json"), "w") as f:
                json.dump({"scene": scene, "dp": dp, "sim_time": 30.0, "status": "done"}, f)
            with open(os.path.join(d, "gauges.csv"), "w") as f:
                f.write("time,transmitted,runup_A_row1,runup_B_row1\n")
                for k in range(1501):
                    t = 0.02 * k
                    z = 6.0 + 0.5 * height * math.sin(2 * math.pi * t / period)
                    f.write("%.2f,%.6f,%.6f,%.6f\n" % (t, z, 7.0, 7.2))
    out = os.path.join(tmp, "convergence.md")
    p = subprocess.run([sys.executable, os.path.join(source, "states", "convergence_report.py"), tmp, "--sphflume", sphflume, "--out", out],
                       capture_output=True, text=True)
    print(p.stdout[-3000:], p.stderr[-2000:])
    check(p.returncode == 0, "convergence_report.py exits 0")
    text = open(out).read() if os.path.exists(out) else ""
    rows = {line.split("|")[1].strip() + " " + line.split("|")[2].strip(): line for line in text.splitlines() if line.startswith("| A |") or line.startswith("| B |")}
    a_kt, b_kt, a_kt1 = rows.get("A Kt", ""), rows.get("B Kt", ""), rows.get("A Kt1", "")
    check("| 0.500 |" in a_kt and "| 2.00 |" in a_kt, "A: Kt extrapolated 0.500, order 2.00 (%s)" % a_kt)
    check("| 0.700 |" in b_kt and "| 1.00 |" in b_kt, "B: Kt extrapolated 0.700, order 1.00 (%s)" % b_kt)
    check("| 0.500 |" in a_kt1 and "| 2.00 |" in a_kt1, "A: the first harmonics' Kt1 the same for a pure sine (%s)" % a_kt1)
    check("survives resolution: it exceeds" in text, "the A/B difference (0.506 against 0.950) survives")
    check("| A | 0.05 | 0.600 | 0.600 | 1.00 |" in text, "run-up of A is the record's 7.0 m less the still water's 6 m")
    bad = subprocess.run([sys.executable, os.path.join(source, "states", "convergence_report.py"), os.path.join(tmp, "nope"), "--sphflume", sphflume],
                         capture_output=True, text=True)
    check(bad.returncode == 2 and "no such folder" in bad.stderr, "a missing folder: exit 2, named")
sys.exit(1 if failures else 0)

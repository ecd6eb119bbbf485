#!/usr/bin/env python3
"""states/convergence_report.py: Richardson extrapolation and the A/B verdict on known data.
    test_convergence_report.py SPHFLUME SOURCE_DIR
Kt_A(dp) = 0.5 + 40 dp^2 and Kt_B(dp) = 0.7 + 20 dp (second and first order) must come back
from synthetic gauge records (sine waves of those heights, through `sphflume analyze`) with
the extrapolated 0.5 and 0.7 and orders 2 and 1; oscillating and two-level data must not be
extrapolated. The plate forces come back the same way: a uniform pressure on A's first row's
upstream faces whose net force, S (1 + c_k sin wt) over wave k, peaks at 30 + 4000 dp^2 kN/m in
a wave the window cuts must extrapolate to 30; its six whole waves' significant peak F1/3 (the
two highest crests, c = 0.45 and 0.40) to 28.5 and its first harmonic to 7. A finer dp without
an empty flume adds its transmitted heights H_t = 1.5 Kt(dp), which extrapolate to 0.75 and 1.05,
and leaves Kt to the three dp that have one."""
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

sphflume, source = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(source, "states"))
import convergence_report as C  # noqa: E402


# The functions alone.
r = C.richardson([(0.05, 0.5 + 40 * 0.05 ** 2), (0.025, 0.5 + 40 * 0.025 ** 2), (0.0125, 0.5 + 40 * 0.0125 ** 2)])
check(abs(r["extrapolated"] - 0.5) < 1e-12 and abs(r["order"] - 2) < 1e-9, "second-order data extrapolate to 0.5, order 2 (%s)" % r)
f = lambda dp: 0.5 + 40 * dp ** 2
r = C.richardson([(0.033, f(0.033)), (0.025, f(0.025)), (0.01875, f(0.01875))])
check(abs(r["extrapolated"] - 0.5) < 1e-9 and abs(r["order"] - 2) < 1e-6,
      "second-order data at the study's ratios 1.32 and 1.33 extrapolate to 0.5, order 2 (%s)" % r)
f = lambda dp: 0.5 + 40 * dp ** 2 + 4e5 * dp ** 4
r = C.richardson([(0.05, f(0.05)), (0.025, f(0.025)), (0.0125, f(0.0125))])
gain = 2.0 ** 2 - 1.0
check(r["order"] > 2.2 and abs(r["extrapolated"] - (f(0.0125) + (f(0.0125) - f(0.025)) / gain)) < 1e-12
      and abs(r["uncertainty"] - 1.25 * abs(f(0.0125) - f(0.025)) / gain) < 1e-12,
      "an observed order above 2 extrapolates and bounds with the formal order 2 (%s)" % r)
r = C.richardson([(0.033, 0.80), (0.025, 0.79), (0.01875, 0.75)])
check(r["extrapolated"] is None and r["order"] is None and abs(r["uncertainty"] - 0.04) < 1e-12,
      "differences that grow towards the finest dp (diverging): no extrapolation, uncertainty |f1 - f2| (%s)" % r)
r = C.richardson([(0.05, 0.80), (0.025, 0.70), (0.0125, 0.75)])
check(r["extrapolated"] is None and abs(r["uncertainty"] - 0.05) < 1e-12, "oscillating data: no extrapolation, uncertainty |f1 - f2|")
r = C.richardson([(0.05, 0.80), (0.025, 0.70)])
check(r["extrapolated"] is None and abs(r["uncertainty"] - 0.10) < 1e-12, "two dp: uncertainty |f1 - f2|")
close = C.difference_survives({"finest": 0.60, "uncertainty": 0.05}, {"finest": 0.68, "uncertainty": 0.05})
apart = C.difference_survives({"finest": 0.50, "uncertainty": 0.02}, {"finest": 0.70, "uncertainty": 0.03})
check(close is False and apart is True, "a difference of 0.08 within uncertainties 0.05 + 0.05 does not survive; 0.20 against 0.05 does")

# End to end, through sphflume analyze on synthetic records, over seven periods: 1.6-29.59 s
# holds 1400 samples both for the report's Fourier projection (t < T1) and for sphflume's fit
# (t <= T1), so both are exact, and the force's six whole waves 4-28 s give a third of two.
kt = {"A": lambda dp: 0.5 + 40 * dp * dp, "B": lambda dp: 0.7 + 20 * dp}
h_empty, period, window = 1.5, 4.0, ["1.6", "29.59"]
# The force's relative amplitude c_k in the wave k of t in [4k, 4k + 4): the waves the window
# cuts (k = 0 and 7) carry the single peak 1.5 S, and as one whole wave between them they keep
# the first harmonic S mean(c_0..c_6) = 0.35 S exact. F1/3 = S (1 + (0.45 + 0.40) / 2).
force_wave = [0.5, 0.2, 0.45, 0.3, 0.4, 0.25, 0.35, 0.5]
with tempfile.TemporaryDirectory() as tmp:
    for dp in (0.05, 0.025, 0.0125, 0.00625):
        scenes = [("breakwater_A", h_empty * kt["A"](dp)), ("breakwater_B", h_empty * kt["B"](dp))]
        for scene, height in scenes + ([("flume_empty", h_empty)] if dp > 0.01 else []):
            d = os.path.join(tmp, "dp%g" % dp, scene)
            os.makedirs(d)
            with open(os.path.join(d, "summary.json"), "w") as f:
                json.dump({"scene": scene, "dp": dp, "sim_time": 30.0, "status": "done"}, f)
            # Breakwater A's face probes every 0.1 m over 3-8 m (its ten plates 0.25 m tall, 2.5 m
            # in all): on row 1's upstream faces P (1 + c_k sin wt), everywhere else 0.
            probes = [] if scene != "breakwater_A" else [
                ("A_row%d_%s_z%.3f" % (row, side, 3.0 + 0.1 * k), row == 1 and side == "up")
                for row in (1, 2) for side in ("up", "down") for k in range(51)]
            peak_force = (30.0 + 4000.0 * dp * dp) * 1000.0  # N/m
            p0 = peak_force / (2.5 * 1.5)
            with open(os.path.join(d, "gauges.csv"), "w") as f:
                f.write(",".join(["time", "transmitted", "runup_A_row1", "runup_B_row1"] + [n for n, _ in probes]) + "\n")
                for k in range(1501):
                    t = 0.02 * k
                    wave = math.sin(2 * math.pi * t / period)
                    z = 6.0 + 0.5 * height * wave
                    pressure = "%.6f" % (p0 * (1 + force_wave[k // 200] * wave))  # 200 samples a period
                    f.write(",".join(["%.2f" % t, "%.6f" % z, "7.0", "7.2"] + [pressure if loaded else "0" for _, loaded in probes]) + "\n")
    out = os.path.join(tmp, "convergence.md")
    p = subprocess.run([sys.executable, os.path.join(source, "states", "convergence_report.py"), tmp, "--sphflume", sphflume, "--out", out,
                        "--window"] + window, capture_output=True, text=True)
    print(p.stdout[-3000:], p.stderr[-2000:])
    check(p.returncode == 0, "convergence_report.py exits 0")
    text = open(out).read() if os.path.exists(out) else ""
    rows = {line.split("|")[1].strip() + " " + line.split("|")[2].strip(): line for line in text.splitlines() if line.startswith("| A |") or line.startswith("| B |")}
    a_kt, b_kt, a_kt1 = rows.get("A Kt", ""), rows.get("B Kt", ""), rows.get("A Kt1", "")
    check("| 0.500 |" in a_kt and "| 2.00 |" in a_kt, "A: Kt extrapolated 0.500, order 2.00 (%s)" % a_kt)
    check("| 0.700 |" in b_kt and "| 1.00 |" in b_kt, "B: Kt extrapolated 0.700, order 1.00 (%s)" % b_kt)
    check("| 0.500 |" in a_kt1 and "| 2.00 |" in a_kt1, "A: the first harmonics' Kt1 the same for a pure sine (%s)" % a_kt1)
    check("Kt_A - Kt_B at the finest dp with an empty flume = -0.444: the A/B difference survives resolution" in text,
          "the A/B difference of Kt at dp 0.0125 (0.506 against 0.950) survives")
    a_ht, b_ht = rows.get("A H_t (m)", ""), rows.get("B H_t (m)", "")
    check("| A | 0.00625 | - | - | %.3f | %.3f |" % (1.5 * kt["A"](0.00625), 1.5 * kt["A"](0.00625)) in text
          and "no flume_empty at dp 0.00625" in p.stderr, "dp 0.00625 without an empty flume: its H_t and 2 a1, no Kt, and a message")
    check("| 0.750 |" in a_ht and "| 2.00 |" in a_ht and "| 1.050 |" in b_ht and "| 1.00 |" in b_ht,
          "H_t from the finest three dp extrapolates to 1.5 x 0.5 and 1.5 x 0.7, orders 2 and 1 (%s; %s)" % (a_ht, b_ht))
    check("H_t_A - H_t_B at the finest dp = -0.485: the A/B difference survives" in text, "the A/B verdict on H_t at dp 0.00625")
    check("| A | 0.05 | 0.600 | 0.600 | 0.900 | 0.900 | 1.00 | A_row1 40.0, A_row2 0.0 | A_row1 38.0 (6 waves), A_row2 - (0 waves) |" in text,
          "run-up of A is the record's 7.0 m less the still water's 6 m; row 1's peak net force 30 + 4000 dp^2 = 40 kN/m, "
          "its F1/3 0.95 of that over six waves; row 2 has no force, so no waves and no F1/3")
    peak, harmonic = rows.get("A A_row1 peak net force (kN/m)", ""), rows.get("A A_row1 net force, 1st harmonic (kN/m)", "")
    significant = rows.get("A A_row1 significant peak net force F1/3 (kN/m)", "")
    check("| 30.000 |" in peak and "| 2.00 |" in peak, "A row 1: peak net force extrapolated to 30 kN/m, order 2 (%s)" % peak)
    check("| 28.500 |" in significant and "| 2.00 |" in significant,
          "A row 1: F1/3, 1.425 S = 0.95 of the peak, extrapolated to 28.5 kN/m, order 2 (%s)" % significant)
    check("| 7.000 |" in harmonic, "A row 1: the force's first harmonic, 0.35 S, extrapolated to 7 kN/m (%s)" % harmonic)
    check("A A_row2 significant peak net force F1/3 (kN/m)" not in rows, "A row 2: no F1/3 without waves, no row for it")
    check("B A_row1 peak net force (kN/m)" not in rows and "| B | 0.05 | 1.700 | 1.700 | 2.550 | 2.550 | 1.20 | - |" in text,
          "B's records have no face probes: no forces, the rest of its rows kept")
    png = os.path.join(tmp, "convergence.png")
    check(os.path.getsize(png) > 10000 if os.path.exists(png) else False, "the plot beside the table (%s)" % png)
    levels = os.path.join(tmp, "convergence_transmitted.png")
    check(os.path.getsize(levels) > 10000 if os.path.exists(levels) else False, "the transmitted levels beside the table, named from it (%s)" % levels)
    bad = subprocess.run([sys.executable, os.path.join(source, "states", "convergence_report.py"), os.path.join(tmp, "nope"), "--sphflume", sphflume],
                         capture_output=True, text=True)
    check(bad.returncode == 2 and "no such folder" in bad.stderr, "a missing folder: exit 2, named")
finish()

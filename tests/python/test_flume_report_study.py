#!/usr/bin/env python3
"""states/flume_report.py --dp DP1 DP2 DP3: the seed's study at several dp, its convergence table,
and the reuse of finished runs.
    test_flume_report_study.py SPHFLUME SOURCE_DIR
The ParaView run (run_scene, pvbatch) is replaced by synthetic records written where and as
run_scene.py writes them (summary.json, gauges.csv): progressive sine waves at every gauge,
H 1.5 m in the empty flume and H Kt(dp) behind the structure with Kt_A = 0.5 + 40 dp^2 and
Kt_B = 0.7 + 20 dp (second and first order), so the report must extrapolate Kt to 0.500 and
0.700 through `sphflume analyze`, as test_convergence_report.py does for the CLI's runs. The
rest is flume_report's own: the folders per dp, each dp's report, the overrides it hands the
runs, running nothing again that has finished, and the main job's --quick report (Kt = 2 a1 /
H_I, the incident height from Mansard & Funke) on the same kind of records."""
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

sphflume, source = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(source, "states"))
import flume_report as F  # noqa: E402
from convergence_report import wavenumber  # noqa: E402


KT = {"": lambda dp: 1.0, "A": lambda dp: 0.5 + 40 * dp * dp, "B": lambda dp: 0.7 + 20 * dp}
PERIOD, DEPTH, H = 4.0, 6.0, 1.5
calls = []


def fake_run_scene(a, scene, variant):
    """What run_scene.py leaves in OUT/<scene>/ for a run to a.end_time, without ParaView."""
    calls.append((scene, a.dp))
    spec = F.read_scene(scene)
    out = os.path.join(a.out, scene)
    os.makedirs(out, exist_ok=True)
    k, w = wavenumber(PERIOD, DEPTH), 2 * math.pi / PERIOD
    gauges = [(g["name"], g["x"]) for g in spec["gauges"]]
    # Face probes at the scene's spacing over the plates' 3-8 m on both rows and faces, pressure
    # on row 1's upstream faces only.
    spacing = spec["breakwaters"][0]["face_probe_spacing"] if variant else 1.0
    probes = [("%s_row%d_%s_z%.3f" % (variant, row, side, 3.0 + spacing * n), row == 1 and side == "up")
              for row in (1, 2) for side in ("up", "down") for n in range(int(round(5.0 / spacing)) + 1)] if variant else []
    runup = ["runup_%s_row1" % variant] if variant else []
    with open(os.path.join(out, "gauges.csv"), "w") as f:
        f.write(",".join(["time"] + [n for n, _ in gauges] + runup + [n for n, _ in probes]) + "\n")
        for step in range(int(round(a.end_time / 0.02)) + 1):
            t = 0.02 * step
            levels = []
            for name, x in gauges:
                height = H * (KT[variant](a.dp) if name == "transmitted" else 1.0)
                levels.append("%.6f" % (DEPTH + 0.5 * height * math.cos(k * x - w * t)))
            pressure = "%.3f" % (2000.0 * (1 + 0.5 * math.sin(w * t)))
            f.write(",".join(["%.2f" % t] + levels + ["7.0"] * len(runup) + [pressure if loaded else "0" for _, loaded in probes]) + "\n")
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump({"scene": os.path.join(source, "states", "scenes", scene + ".json"), "overrides": F.scene_overrides(a, scene, variant),
                   "backend": "cpu", "status": "ok", "frames": 61, "last_time": a.end_time, "sim_time": a.end_time,
                   "wall_s": 1.0, "files": [], "dp": a.dp, "particles": 1000}, f)
    return out, 1.0


F.run_scene = fake_run_scene


def report(argv):
    sys.argv = ["flume_report.py", "--sphflume", sphflume] + argv
    F.main()


ladder = ["0.033", "0.025", "0.01875"]
with tempfile.TemporaryDirectory() as tmp:
    report(["--dp"] + ladder + ["--out", tmp])
    check(len(calls) == 9 and {dp for _, dp in calls} == {0.033, 0.025, 0.01875},
          "three scenes at each of three dp: 9 runs (%d)" % len(calls))
    for dp in ladder:
        check(os.path.exists(os.path.join(tmp, "dp" + dp, "report.md")) and os.path.exists(os.path.join(tmp, "dp" + dp, "hydrographs.png")),
              "dp %s: its own report and hydrographs in dp%s/" % (dp, dp))
    text = open(os.path.join(tmp, "report.md")).read()
    rows = {line.split("|")[1].strip() + " " + line.split("|")[2].strip(): line for line in text.splitlines()
            if line.startswith("| A |") or line.startswith("| B |")}
    a_kt, b_kt = rows.get("A Kt", ""), rows.get("B Kt", "")
    check("| 0.500 |" in a_kt and "| 2.00 |" in a_kt, "A: Kt = 0.5 + 40 dp^2 extrapolates to 0.500 at order 2 (%s)" % a_kt)
    check("| 0.700 |" in b_kt and "| 1.00 |" in b_kt, "B: Kt = 0.7 + 20 dp extrapolates to 0.700 at order 1 (%s)" % b_kt)
    check("| A | 0.033 | %.3f |" % KT["A"](0.033) in text, "A's Kt at dp 0.033 in the table (%.3f)" % KT["A"](0.033))
    # 3000 Pa at its peak on row 1's upstream faces, 2.5 m of plate in each variant.
    check(all("| %s | 0.033 | %.3f | %.3f | %.3f | %.3f | 1.00 | %s_row1 7.5, %s_row2 0.0 |"
              % (v, KT[v](0.033), KT[v](0.033), H * KT[v](0.033), H * KT[v](0.033), v, v) in text for v in "AB"),
          "Kt, Kt1, the transmitted H_t and 2 a1 (H Kt), run-up 1 m and the peak net force of row 1, 3 kPa over 2.5 m of "
          "plate = 7.5 kN/m, from the runs' face probes")
    dp_report = open(os.path.join(tmp, "dp0.025", "report.md")).read()
    check("| row1 7.5 / -, row2 0.0 / - |" in dp_report and "F1/3, the mean crest of the highest third" in dp_report,
          "dp 0.025's own table: row 1's peak 7.5 kN/m beside its F1/3, none over 22-30 s (one whole wave), and the caption says what F1/3 is")
    check("Kt_A - Kt_B at the finest dp" in text and "survives resolution" in text, "the A/B verdict")
    check(os.path.getsize(os.path.join(tmp, "convergence.png")) > 10000, "the plot beside the report")
    check(os.path.getsize(os.path.join(tmp, "convergence_transmitted.png")) > 10000 and "(convergence_transmitted.png)" in text,
          "the transmitted levels beside the report, linked from it")
    check(all("dp%s/report.md" % dp in text for dp in ladder), "the report links each dp's report")

    calls.clear()
    report(["--dp", "0.025", "0.033", "--out", tmp])
    check(not calls, "a study over finished runs runs nothing again (%d runs)" % len(calls))
    check("two dp: uncertainty" in open(os.path.join(tmp, "report.md")).read(), "the report covers the dp asked for, two here")
    calls.clear()
    report(["--dp", "0.033", "--out", os.path.join(tmp, "dp0.033"), "--set", "physics.cfl=0.15"])
    check(len(calls) == 3, "other overrides: the runs run again (%d runs)" % len(calls))
    a_sets = json.load(open(os.path.join(tmp, "dp0.033", "breakwater_A", "summary.json")))["overrides"]
    check([kv for kv in a_sets if kv.startswith("breakwaters.0.")] == ["breakwaters.0.thickness=0.1", "breakwaters.0.face_probe_spacing=0.1"],
          "the plates keep the scene's thickness and probe spacing (0.1 m) where they exceed 2 dp and dp (%s)" % a_sets)
    calls.clear()
    report(["--quick", "--variants", "B", "--out", os.path.join(tmp, "thick"), "--set", "breakwaters.0.thickness=1"])
    b_sets = json.load(open(os.path.join(tmp, "thick", "breakwater_B_quick", "summary.json")))["overrides"]
    check([kv for kv in b_sets if "thickness" in kv] == ["breakwaters.0.thickness=1"],
          "a plate thickness the user sets reaches the run, and nothing after it changes it (%s)" % b_sets)
    calls.clear()
    report(["--dp", "0.025", "--out", os.path.join(tmp, "dp0.025"), "--rerun"])
    check(len(calls) == 3, "--rerun: the runs run again (%d runs)" % len(calls))
    calls.clear()
    report(["--quick", "--variants", "B", "--out", os.path.join(tmp, "quick")])
    quick = open(os.path.join(tmp, "quick", "report.md")).read()
    expected = "| 1.50 | 0.00 | 0.00 | %.2f | %.2f |" % (H * KT["B"](0.125), KT["B"](0.125))
    check(calls == [("breakwater_B_quick", 0.125)] and expected in quick,
          "--quick (the main job): one run at the scene's dp; Mansard & Funke find the whole 1.5 m incident "
          "and Kt = 2 a1 / H_I (%s in the report)" % expected)
    try:
        report(["--dp", "0.033", "--end-time", "0.04", "--out", os.path.join(tmp, "short")])
        stopped = ""
    except SystemExit as e:
        stopped = str(e.code)
    check("the analysis failed" in stopped and "too few samples" in stopped,
          "a window without waves: the analysis' own reason, no traceback (%s)" % stopped)
finish()

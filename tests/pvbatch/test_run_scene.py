# states/run_scene.py, the README's headless main job, on a small still tank: it writes the
# particle series, the tables and the plots, and its gauges.csv is the CLI's.
import csv
import json
import os
import subprocess
import sphtest as T

a = T.args()
out = os.path.join(a.out, "run")
common = ["--set", "dp=0.05", "--set", "run.end_time=0.5"]
r = subprocess.run([a.pvbatch, os.path.join(a.source_dir, "states", "run_scene.py"), "--plugin", a.plugin,
                    "--scene", T.scene(a, "still_tank"), "--out", out, "--backend", "cpu", "--threads", "1",
                    "--plate-box", "1.0", "1.5", "0", "1"] + common, capture_output=True, text=True)
print(r.stdout[-2000:], r.stderr[-2000:])
T.check(r.returncode == 0, "pvbatch states/run_scene.py exits 0")
summary = json.load(open(os.path.join(out, "summary.json")))
T.check(summary["status"] == "ok" and summary["frames"] == 6, "6 frames to t = 0.5 s, status ok")
for f in ("particles.pvd", "free_surface.pvd", "gauges.csv", "wave_statistics.csv", "plate_pressure.csv",
          "plate_forces.csv", "hydrographs.png", "pressure_profiles.png"):
    T.check(os.path.getsize(os.path.join(out, f)) > 100, "%s written" % f)
pvd = open(os.path.join(out, "particles.pvd")).read()
T.check(pvd.count("<DataSet") == 6 and all(os.path.exists(os.path.join(out, "particles", "particles_%04d.vtp" % k)) for k in range(6)),
        "particles.pvd lists 6 .vtp frames")
# Read back with VTK's own reader, as ParaView opens them (appended data broke on Debian 12).
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
for sub in ("particles", "free_surface"):
    counts = []
    for k in range(6):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(out, sub, "%s_%04d.vtp" % (sub, k)))
        reader.Update()
        counts.append(reader.GetOutput().GetNumberOfPoints())
    T.check(min(counts) > 0, "every %s frame reads back with vtkXMLPolyDataReader (points %s)" % (sub, counts))
T.check(any(f.startswith("snapshot_velocity_") for f in os.listdir(out)), "a velocity snapshot plot")
forces = list(csv.DictReader(open(os.path.join(out, "plate_forces.csv"))))
T.check(len(forces) == 6 and all(T.close(float(f["force_upstream"]), 0.5 * 1000 * 9.81 * 0.25, rel=0.03) for f in forces),
        "the right wall's force stays rho0 g d^2/2 within 3 % in every frame")
if a.cli:
    cli = os.path.join(a.out, "cli")
    r = subprocess.run([a.cli, "run", T.scene(a, "still_tank"), "--backend", "cpu", "--threads", "1", "--out", cli] + common,
                       capture_output=True, text=True)
    T.check(r.returncode == 0, "the CLI runs the same scene")
    ours = open(os.path.join(out, "gauges.csv")).read().split()
    theirs = open(os.path.join(cli, "gauges.csv")).read().split()
    T.check(ours == theirs, "run_scene.py's gauges.csv equals the CLI's, digit for digit (%d lines)" % len(theirs))
    theirs = json.load(open(os.path.join(cli, "summary.json")))
    T.check(summary.get("particles") == theirs["particles"]
            and all(T.close(summary.get(k, 0.0), theirs[k], rel=1e-6) for k in ("dp", "sim_time")),
            "summary.json's dp, particles and sim_time are the CLI's (%s against %s), so convergence_report.py reads both"
            % ([summary.get(k) for k in ("dp", "particles", "sim_time")], [theirs[k] for k in ("dp", "particles", "sim_time")]))

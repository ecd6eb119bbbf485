# The CLI, the source's own samples and the wave-gauge filter agree to the last digit on
# the same run: same scene, same backend and threads, output times on the gauge grid.
import csv
import os
import subprocess
import sphtest as T
from paraview.simple import *

a = T.args()
if not a.cli:
    raise SystemExit(T.SKIP)
T.load(a, globals())
path = T.scene(a, "still_tank")
end, dp = 0.5, 0.05
out = os.path.join(a.out, "cli")
os.makedirs(out, exist_ok=True)
r = subprocess.run([a.cli, "run", path, "--backend", "cpu", "--threads", "1", "--set", "dp=%r" % dp,
                    "--set", "run.end_time=%r" % end, "--out", out], capture_output=True, text=True)
T.check(r.returncode == 0, "sphflume run exits 0 (%s)" % r.stderr.strip().splitlines()[-1])
with open(os.path.join(out, "gauges.csv")) as f:
    rows = list(csv.reader(f))
header, cli_rows = rows[0], rows[1:]

src = SPHFlume(SceneFile=path, Backend="cpu", Threads=1, Dp=dp, EndTime=end)
src.UpdatePipelineInformation()
times = list(src.TimestepValues)
table = T.table_columns(T.output(src, end, 1))
T.check([c for c in header] == list(table.keys()), "the source's sample table has the CLI's columns: %s" % header)
T.check(len(cli_rows) == len(table["time"]), "and as many rows (%d)" % len(cli_rows))
# The CLI writes 9 significant digits: the source's doubles must print the same.
mismatch = [(i, c) for i, row in enumerate(cli_rows) for c, v in enumerate(row)
            if "%.9g" % table[header[c]][i] != "%.9g" % float(v)]
T.check(not mismatch, "every CLI gauge and probe value equals the source's to the CLI's 9 digits (%d mismatches)" % len(mismatch))

# The filter on the source's particles, at each output time, gives the run's own samples bit for bit.
gauge = SPHWaveGauge(Input=src)
names = header[1:]  # gauges (levels) and probes (pressures)
worst = 0.0
for t in times:
    lev = T.table_columns(T.output(gauge, t))
    i = min(range(len(table["time"])), key=lambda k: abs(table["time"][k] - t))
    T.check(abs(table["time"][i] - t) < 1e-12, "the run sampled at the output time %g" % t)
    for n in names:
        worst = max(worst, abs(lev[n][0] - table[n][i]))
T.check(worst == 0.0, "SPH Wave Gauge levels and probe pressures equal the run's samples exactly at all %d output times" % len(times))

# Over all time steps: the hydrograph is those same values.
hydro = SPHWaveGauge(Input=src, ComputeOverAllTimeSteps=1)
hydro.UpdatePipeline()
h = T.table_columns(hydro.GetClientSideObject().GetOutputDataObject(0))
T.check(h["time"] == times, "the hydrograph has one row per time step")
exact = all(h[n][k] == table[n][min(range(len(table["time"])), key=lambda j: abs(table["time"][j] - t))]
            for n in names for k, t in enumerate(times))
T.check(exact, "and its levels equal the run's samples exactly")
stats = T.table_columns(hydro.GetClientSideObject().GetOutputDataObject(1))
gauge_names = [n for n in names if n.startswith("level")]
T.check(stats["gauge"] == gauge_names and all(T.close(m, 0.5, rel=0.02) for m in stats["mean_level"]),
        "wave statistics per gauge; the still tank's mean level is d = 0.5 m within 2 %%: %s" % stats["mean_level"])
T.check(len(stats["waves"]) == len(gauge_names), "wave counts reported: %s" % stats["waves"])

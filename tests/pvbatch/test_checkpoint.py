# The SPH Flume source started from a checkpoint of the command line goes on as the
# uninterrupted run: the same samples to the CLI's last digit and the same step count; times
# before the checkpoint are computed from t = 0; a scene that no longer matches and a damaged
# file are errors naming the problem.
import csv
import os
import shutil
import subprocess
import sphtest as T
from paraview.simple import *

a = T.args()
if not a.cli:
    raise SystemExit(T.SKIP)
T.load(a, globals())
scene = os.path.join(a.source_dir, "tests", "pvbatch", "scenes", "paddle_tank.json")  # a moving paddle
end = 1.0


def cli(*args):
    r = subprocess.run([a.cli, *args, "--backend", "cpu", "--threads", "1"], capture_output=True, text=True)
    T.check(r.returncode == 0, "sphflume %s exits 0" % " ".join(args[:1] + args[-2:]))


full, part = os.path.join(a.out, "full"), os.path.join(a.out, "part")
cli("run", scene, "--set", "run.end_time=%r" % end, "--out", full)
cli("run", scene, "--checkpoint-every", "0.2", "--out", part)  # to the scene's end, 0.5 s
checkpoint = os.path.join(part, "checkpoint")
with open(os.path.join(full, "gauges.csv")) as f:
    rows = list(csv.reader(f))
header, cli_rows = rows[0], rows[1:]
full_steps = T.read_json(os.path.join(full, "summary.json"))["steps"]

errors = T.ErrorLog()


def flume(**kw):
    """A source of the scene whose errors errors.said() returns."""
    proxy = errors.listen(SPHFlume())
    for key, value in dict(SceneFile=scene, Backend="cpu", Threads=1, EndTime=end, **kw).items():
        setattr(proxy, key, value)
    return proxy


src = flume(CheckpointFile=checkpoint)
d = T.output(src, end)
T.check(not errors.said(), "no error from a matching checkpoint")
T.check(T.info(src, "RunStartTime") == 0.5, "the run started from the checkpoint at t = 0.5 s")
T.check(abs(T.field(d, "SimulationTime") - end) < 1e-12 and T.field(d, "Steps") == full_steps,
        "and reached t = %g s in the uninterrupted run's %d steps" % (end, full_steps))
table = T.table_columns(src.GetClientSideObject().GetOutputDataObject(1))
T.check(list(table.keys()) == header and len(table["time"]) == len(cli_rows),
        "the sample table has the CLI's columns and %d rows, the checkpoint's and the resumed run's" % len(cli_rows))
mismatch = [(i, c) for i, row in enumerate(cli_rows) for c, v in enumerate(row)
            if "%.9g" % table[header[c]][i] != "%.9g" % float(v)]
T.check(not mismatch, "every sample equals the uninterrupted CLI run's to its 9 digits (%d mismatches)" % len(mismatch))

d = T.output(src, 0.25)
T.check(T.info(src, "RunStartTime") == 0.0 and T.info(src, "RunStarts") == 2 and T.field(d, "SimulationTime") == 0.25,
        "a time before the checkpoint is computed by a run from t = 0")

other = flume(CheckpointFile=checkpoint, Dp=0.05)
other.UpdatePipeline(end)
said = errors.said()
T.check("no longer matches" in said and "/dp is 0.04 in the checkpoint, 0.05 in the scene" in said,
        "a scene that no longer matches the checkpoint is an error naming the field")

damaged = os.path.join(a.out, "damaged")
shutil.copy(checkpoint, damaged)
with open(damaged, "r+b") as f:
    f.seek(os.path.getsize(damaged) // 2)
    byte = f.read(1)
    f.seek(-1, 1)
    f.write(bytes([byte[0] ^ 0xFF]))
bad = flume(CheckpointFile=damaged)
bad.UpdatePipeline(end)
said = errors.said()
T.check("checksum does not match" in said, "a corrupt checkpoint is an error saying so")

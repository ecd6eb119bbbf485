# Errors come through VTK's error mechanism with the core's message; nothing crashes; after
# an unstable run the last good frame stays the output.
import sphtest as T
from paraview.simple import *

a = T.args()
T.load(a, globals())
errors = T.ErrorLog()
said = errors.said


def flume(**kw):
    """An SPH Flume source whose vtkErrorMacro messages said() returns."""
    proxy = errors.listen(SPHFlume())
    for key, value in kw.items():
        setattr(proxy, key, value)
    return proxy


src = flume(SceneFile="/no/such/scene.json")
src.UpdatePipeline()
T.check("cannot be opened" in said(), "a missing scene file: the core's 'cannot be opened' message")

src = flume(SceneFile=T.scene(a, "still_tank"), Overrides=["physics.cfl=-1"])
src.UpdatePipeline()
T.check("physics.cfl" in said(), "a bad override: the core's message names the field")

src = flume(SceneFile=T.scene(a, "still_tank"), Overrides=["no_equals_sign"])
src.UpdatePipeline()
T.check(said() != "", "an override without '=' is reported")

src = flume(SceneFile=T.scene(a, "still_tank"), Backend="cuda", Dp=0.05, EndTime=0.1)
src.UpdatePipeline(0.1)
text = said()
d = src.GetClientSideObject().GetOutputDataObject(0)
T.check(("cuda" in text.lower() and "backend" in text) or (not text and d.GetNumberOfPoints() > 0),
        "Backend cuda either runs (a usable GPU) or reports why not: %s" % (text.strip()[-300:] or "ran on a GPU"))

# Unstable: the dam break with a far too small speed of sound leaves the domain at t = 0.14 s.
src = flume(SceneFile=T.scene(a, "dam_break"), Backend="cpu", Threads=1, Dp=0.02,
            Overrides=["physics.c0_coefficient=1"])
src.UpdatePipelineInformation()
times = list(src.TimestepValues)
src.UpdatePipeline(times[-1])
text = said()
T.check("run stopped" in text, "an unstable run reports the core's RunError")
d = src.GetClientSideObject().GetOutputDataObject(0)
status = T.field(d, "RunStatus")
T.check("run stopped" in status, "the output's RunStatus holds the message")
t_last = T.field(d, "SimulationTime")
T.check(d.GetNumberOfPoints() > 0 and 0.0 < t_last < 0.2, "the output is the last good frame (t = %g s)" % t_last)
samples = T.table_columns(src.GetClientSideObject().GetOutputDataObject(1))
stop = float(status.split("run stopped at t = ")[1].split(" s")[0])
T.check(samples["time"][-1] >= t_last and abs(samples["time"][-1] - stop) < 1e-3,
        "the samples run up to the stop (%.4f s; the run stopped at %g s)" % (samples["time"][-1], stop))
src.UpdatePipeline(times[-2])
T.check("run stopped" in said(), "a later time after the stop reports the error again, without rerunning")
d2 = T.output(src, times[2])
T.check(T.field(d2, "RunStatus") == "ok" and abs(T.field(d2, "SimulationTime") - times[2]) < 1e-12,
        "earlier frames stay available")
T.check(T.info(src, "RunStarts") == 1, "from memory")

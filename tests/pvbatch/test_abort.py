# Long work reports progress and honours abort: an observer of ProgressEvent (what
# ParaView's progress bar listens to) stops the run; asking again resumes it from where it
# stopped, without restarting, and gives the frame an uninterrupted run gives.
import sphtest as T
from paraview.simple import *

a = T.args()
T.load(a, globals())
path = T.scene(a, "dam_break")
kw = dict(SceneFile=path, Backend="cpu", Threads=1, Dp=0.02)
src = SPHFlume(**kw)
algo = src.GetClientSideObject()
progress = []


def on_progress(obj, event):
    progress.append(obj.GetProgress())
    if len(progress) == 4:
        obj.SetAbortExecute(1)


tag = algo.AddObserver("ProgressEvent", on_progress)
src.UpdatePipelineInformation()
end = src.TimestepValues[-1]
src.UpdatePipeline(end)
T.check(len(progress) >= 4 and all(0.0 <= p <= 1.0 for p in progress), "progress reported (%s)" % ["%.2f" % p for p in progress])
stopped = T.info(src, "SimulationTime")
T.check(0.0 < stopped < end, "the abort stopped the run at t = %.4f s, before %g s" % (stopped, end))
d = algo.GetOutputDataObject(0)
T.check(T.field(d, "RunStatus") == "aborted", "the output says the run was aborted")
algo.RemoveObserver(tag)

src.UpdatePipeline(end - 1e-9)
d = T.output(src, end)
T.check(abs(T.field(d, "SimulationTime") - end) < 1e-12 and T.field(d, "RunStatus") == "ok", "asking again resumes to the end")
T.check(T.info(src, "RunStarts") == 1, "without restarting the run")
resumed = [d.GetPoint(i) for i in range(d.GetNumberOfPoints())]
fresh = SPHFlume(**kw)
f = T.output(fresh, end)
T.check(resumed == [f.GetPoint(i) for i in range(f.GetNumberOfPoints())], "the resumed run's last frame equals an uninterrupted run's")

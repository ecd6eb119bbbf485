# The source reports the scene's output times as its time steps; changing a property resets.
import sphtest as T
from paraview.simple import *

a = T.args()
T.load(a, globals())
path = T.scene(a, "still_tank")
sc = T.read_json(path)
end, dt = sc["run"]["end_time"], sc["run"]["output_interval"]
src = SPHFlume(SceneFile=path, Backend="cpu", Dp=0.05)
src.UpdatePipelineInformation()
times = list(src.TimestepValues)
n = int(round(end / dt)) + 1
T.check(len(times) == n, "%d time steps for end %g s every %g s (got %d)" % (n, end, dt, len(times)))
T.check(all(abs(t - k * dt) < 1e-12 for k, t in enumerate(times)), "time steps are k * output_interval")
T.check(times[0] == 0.0 and abs(times[-1] - end) < 1e-12, "time steps run from 0 to the end time")

scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
T.check(len(GetTimeKeeper().TimestepValues) == n, "the animation sees the source's time steps")

src.EndTime = 0.35
src.OutputInterval = 0.05
src.UpdatePipelineInformation()
times = list(src.TimestepValues)
T.check(len(times) == 8 and abs(times[-1] - 0.35) < 1e-12, "EndTime/OutputInterval give 0, 0.05, ..., 0.35")

src.Overrides = ["run.end_time=0.5", "run.output_interval=0.25"]
src.EndTime = 0
src.OutputInterval = 0
src.UpdatePipelineInformation()
T.check(list(src.TimestepValues) == [0.0, 0.25, 0.5], "Overrides in k=v form change the scene")

d = T.output(src, 0.25)
T.check(abs(T.field(d, "SimulationTime") - 0.25) < 1e-12, "a later time runs the scene to it")
src.Overrides = ["run.end_time=0.5", "run.output_interval=0.25", "physics.alpha=0.05"]
src.UpdatePipelineInformation()
T.check(T.info(src, "KeptFrames") == 0 and T.info(src, "SimulationTime") == 0.0, "a changed property resets the run")

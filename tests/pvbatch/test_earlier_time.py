# Scrubbing back: a kept frame comes back unchanged; a frame no longer kept is recomputed by
# rerunning from t = 0 and is identical to the first time (never interpolated).
import sphtest as T
from paraview.simple import *

a = T.args()
T.load(a, globals())
src = SPHFlume(SceneFile=T.scene(a, "still_tank"), Backend="cpu", Threads=1, Dp=0.05, EndTime=0.5)


def snapshot(t):
    d = T.output(src, t)
    return {n: T.point_array(d, n) for n in ("Velocity", "Pressure", "Density")}, \
        [d.GetPoint(i) for i in range(d.GetNumberOfPoints())], T.field(d, "SimulationTime")


first02 = snapshot(0.2)
first03 = snapshot(0.3)
later = snapshot(0.5)
T.check(abs(later[2] - 0.5) < 1e-12, "t = 0.5 s reached")
T.check(first03[1] != later[1], "particles moved between 0.3 and 0.5 s (the frames differ)")
again03 = snapshot(0.3)
T.check(again03 == first03, "t = 0.3 s after t = 0.5 s returns the same frame")
T.check(T.info(src, "RunStarts") == 1, "from the kept frames, without rerunning")
T.check(T.info(src, "KeptFrames") == 6, "all 6 frames up to 0.5 s are kept within the default budget")

src.FrameMemoryBudget = 0
again05 = snapshot(0.5)
T.check(T.info(src, "KeptFrames") <= 1, "a zero budget keeps only the frame shown")
rerun02 = snapshot(0.2)
T.check(T.info(src, "RunStarts") == 2, "t = 0.2 s, no longer kept, is recomputed from t = 0")
T.check(rerun02 == first02, "the recomputed frame is identical to the first")
T.check(abs(T.info(src, "SimulationTime") - 0.2) < 1e-12, "and the run stands at t = 0.2 s")

# The AbsorbingPiston property: "absorbing" switches a scene's piston to absorb (the Gauges table
# gains its level and correction columns, the piston moves with the correction), "re-reflecting"
# switches it off again, and "as the scene says" keeps the scene's own setting.
import sphtest as T
from paraview.simple import *

a = T.args()
T.load(a, globals())
path = T.scene(a, "closed_flume")  # absorbing in its file
src = SPHFlume(SceneFile=path, Backend="cpu", Dp=0.04, EndTime=2.0, OutputInterval=1.0,
               Overrides=["solids.1.box.min=[0.18, 0]"])  # the piston 2h thick at dp 0.04
src.UpdatePipelineInformation()


def columns_at(t):
    return T.table_columns(T.output(src, t, port=1))


cols = columns_at(2.0)
T.check("piston_correction" in cols and "piston_level" in cols, "the scene's absorbing piston records its columns")
moved = max(abs(v) for v in cols["piston_correction"])
T.check(moved > 0.0, "the correction moved the piston (largest %.2g m)" % moved)

src.AbsorbingPiston = "re-reflecting"
src.UpdatePipelineInformation()
cols = columns_at(1.0)
T.check("piston_correction" not in cols, "re-reflecting: no absorber columns (got %s)" % sorted(cols))

src.AbsorbingPiston = "absorbing"
src.UpdatePipelineInformation()
cols = columns_at(1.0)
T.check("piston_correction" in cols, "absorbing: the columns are back")

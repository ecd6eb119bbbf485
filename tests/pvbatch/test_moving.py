# Moving boundaries: a paddle with the prescribed motion x(t) = 0.05 sin(2 pi t) min(t/0.5, 1)
# comes out as Type 2 particles of its own Part, displaced and moving exactly as prescribed;
# fixed boundary particles stay put.
import math
import os
import sphtest as T
from paraview.simple import *

a = T.args()
T.load(a, globals())
path = os.path.join(a.source_dir, "tests", "pvbatch", "scenes", "paddle_tank.json")
src = SPHFlume(SceneFile=path, Backend="cpu", Threads=1)


def frame(t):
    d = T.output(src, t)
    names = d.GetFieldData().GetAbstractArray("PartNames")
    return ([d.GetPoint(i) for i in range(d.GetNumberOfPoints())], T.point_array(d, "Type"), T.point_array(d, "Part"),
            T.point_array(d, "Velocity"), [names.GetValue(i) for i in range(names.GetNumberOfValues())])


p0, type0, part0, v0, names = frame(0.0)
p1, type1, part1, v1, _ = frame(0.25)
T.check(names == ["water", "tank", "paddle"], "PartNames: %s" % names)
T.check(set(type0) == {0, 1, 2}, "fluid, fixed and moving boundary particles (Type 0, 1, 2)")
moving = [i for i, t in enumerate(type0) if t == 2]
T.check(len(moving) == 52 and all(names[part0[i]] == "paddle" for i in moving), "the 52 moving particles are the paddle's")
T.check(type0 == type1 and part0 == part1, "types and parts keep their particle order over time")
dx = 0.05 * math.sin(2 * math.pi * 0.25) * min(0.25 / 0.5, 1.0)
T.check(all(abs((p1[i][0] - p0[i][0]) - dx) < 1e-5 and abs(p1[i][2] - p0[i][2]) < 1e-6 for i in moving),
        "at t = 0.25 s every paddle particle is displaced by x(0.25) = %.4f m, z unchanged" % dx)
vx = 0.05 * (2 * math.pi * math.cos(2 * math.pi * 0.25) * 0.5 + math.sin(2 * math.pi * 0.25) / 0.5)
T.check(all(abs(v1[i][0] - vx) < 1e-4 and v1[i][2] == 0.0 for i in moving), "and moves at dx/dt = %.4f m/s" % vx)
fixed = [i for i, t in enumerate(type0) if t == 1]
T.check(all(p1[i] == p0[i] for i in fixed), "fixed boundary particles stay where they were")

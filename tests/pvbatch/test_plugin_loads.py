# The plugin loads and provides its source and three filters, documented.
import sphtest as T
from paraview import servermanager
from paraview.simple import *

a = T.args()
T.load(a, globals())
for name in ("SPHFlume", "SPHFreeSurface", "SPHWaveGauge", "SPHPlatePressure"):
    T.check(name in globals(), "paraview.simple provides %s" % name)
src = SPHFlume()
for prop in ("SceneFile", "Dp", "EndTime", "OutputInterval", "Backend", "Overrides", "FrameMemoryBudget"):
    T.check(src.GetProperty(prop) is not None, "SPH Flume has the property %s" % prop)
    doc = src.GetProperty(prop).GetDocumentation()
    T.check(doc is not None and len(doc.GetDescription().strip()) > 20, "%s is documented" % prop)
T.check(src.GetXMLLabel() == "SPH Flume", "the source is labelled 'SPH Flume'")
T.check(list(src.Backend.Available) == ["auto", "cpu", "cuda"], "Backend offers auto, cpu, cuda")

# Every property of the filters is documented too (the Python help() and the GUI tooltips).
for name in ("SPHFreeSurface", "SPHWaveGauge", "SPHPlatePressure"):
    f = globals()[name](Input=src)
    undocumented = [p for p in f.ListProperties()
                    if f.GetProperty(p).GetDocumentation() is None or not f.GetProperty(p).GetDocumentation().GetDescription().strip()]
    T.check(not undocumented, "every property of %s is documented %s" % (name, undocumented or ""))

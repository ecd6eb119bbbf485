# states/run_scene.py loaded as a state, as the GUI's File > Load State does (no arguments):
# it builds the pipeline for SPHFLUME_SCENE, shows it, and writes nothing.
import os
import sphtest as T

a = T.args()
os.environ["SPHFLUME_SCENE"] = T.scene(a, "still_tank")
os.environ["SPHFLUME_PLUGIN"] = a.plugin
state = os.path.join(a.source_dir, "states", "run_scene.py")
import sys
sys.argv = ["paraview"]
g = {"__name__": "__main__", "__file__": state}
exec(compile(open(state).read(), state, "exec"), g)
from paraview.simple import FindSource, GetActiveView, SaveScreenshot, GetSources
names = sorted(k[0] for k in GetSources())
T.check(names == ["Free Surface", "Plate Pressure", "SPH Flume", "Wave Gauges"] or names == ["Free Surface", "SPH Flume", "Wave Gauges"],
        "the state builds the pipeline: %s" % names)
src = FindSource("SPH Flume")
T.check(os.path.samefile(src.SceneFile, os.environ["SPHFLUME_SCENE"]), "for the scene SPHFLUME_SCENE names")
os.makedirs(a.out, exist_ok=True)
view = GetActiveView()
view.ViewTime = 0.0
shot = os.path.join(a.out, "state.png")
SaveScreenshot(shot, view, ImageResolution=[600, 300])
T.check(os.path.getsize(shot) > 1000, "and it renders (%s)" % shot)

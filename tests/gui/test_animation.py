# The plugin as a user meets it in the ParaView window (run by run_gui_test.sh under a
# virtual X server): load the plugin, create the SPH Flume source for the still tank, Apply,
# play the animation with the toolbar's Play, go back to the first frame, and look at the
# screenshot. Settings come from the environment (paraview --script passes no arguments);
# the script writes SPHFLUME_GUI_RESULT only when every check passed.
import os

from paraview.simple import *  # noqa: F401,F403

plugin = os.environ["SPHFLUME_PLUGIN"]
scene_file = os.environ["SPHFLUME_SCENE"]
out = os.environ["SPHFLUME_GUI_OUT"]
result = os.environ["SPHFLUME_GUI_RESULT"]
checks = []


def check(ok, what):
    # Also to a log as we go: in the GUI an exception only reaches the Output Messages window.
    checks.append(("ok: " if ok else "FAIL: ") + what)
    with open(os.path.join(out, "checks.txt"), "a") as f:
        f.write(checks[-1] + "\n")
    if not ok:
        raise SystemExit(checks[-1])


LoadPlugin(plugin, remote=False, ns=globals())
src = SPHFlume(registrationName="SPH Flume", SceneFile=scene_file, Backend="cpu", EndTime=0.3)
view = GetActiveViewOrCreate("RenderView")
display = Show(src, view)  # Apply
ColorBy(display, ("POINTS", "Pressure"))
display.PointSize = 4.0
view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = [0.5, -5, 0.4], [0.5, 0, 0.4], [0, 0, 1]
view.CameraParallelProjection = 1
view.OrientationAxesVisibility = 0  # only the particles on screen
view.CameraParallelScale = 0.5
times = list(src.TimestepValues)
check(times == [0.0, 0.1, 0.2, 0.3], "the source offers the scene's output times %s" % times)
animation = GetAnimationScene()
animation.UpdateAnimationUsingDataTimeSteps()
keeper = GetTimeKeeper()
check(list(keeper.TimestepValues) == times, "the animation toolbar steps through them: %s" % list(keeper.TimestepValues))
animation.Play()
check(abs(view.ViewTime - times[-1]) < 1e-12, "Play ends on the last time (view time %g)" % view.ViewTime)
last = src.GetClientSideObject().GetOutputDataObject(0)
status = last.GetFieldData().GetAbstractArray("RunStatus").GetValue(0)
check(status == "ok", "the run is healthy at the last frame (%s)" % status)
animation.AnimationTime = times[0]
check(abs(view.ViewTime) < 1e-12, "First Frame goes back to t = 0")
animation.AnimationTime = times[-1]
shot = os.path.join(out, "animation_last_frame.png")
SaveScreenshot(shot, view, ImageResolution=[800, 400])
from vtkmodules.vtkIOImage import vtkPNGReader

reader = vtkPNGReader()
reader.SetFileName(shot)
reader.Update()
image = reader.GetOutput()
pixels = image.GetPointData().GetScalars()
width, height = image.GetDimensions()[0], image.GetDimensions()[1]
background = pixels.GetTuple(0)
drawn = [(i % width, i // width) for i in range(pixels.GetNumberOfTuples()) if pixels.GetTuple(i) != background]
xs = [x for x, _ in drawn]
# The view is 2 m wide (parallel scale 0.5 m, 2:1): the 1 m tank with its walls is a bit over
# half the image wide, centred.
span = (max(xs) - min(xs)) / width
check(0.5 < span < 0.6, "the screenshot shows the tank, %.2f of the view wide (about 1.1 m of 2 m)" % span)
# Colour by pressure: the bed (high pressure, red end of the map) below, the surface (low,
# blue end) above, in the water column in the middle of the tank (VTK images start at the bottom).
middle = [(x, y) for x, y in drawn if abs(x - width // 2) < 20]
low, high = min(y for _, y in middle), max(y for _, y in middle)
def mean_colour(rows):
    cs = [pixels.GetTuple(y * width + x) for x, y in middle if rows[0] <= y <= rows[1]]
    return [sum(c[k] for c in cs) / len(cs) for k in range(3)]
bed = mean_colour((low, low + 0.1 * (high - low)))
surface = mean_colour((high - 0.1 * (high - low), high))
check(bed[0] > bed[2] and surface[2] > surface[0],
      "pressure grows with depth on screen: red at the bed %s, blue at the surface %s" % (
          [round(c) for c in bed], [round(c) for c in surface]))
with open(result, "w") as f:
    f.write("\n".join(checks) + "\n")

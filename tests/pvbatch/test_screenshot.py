# A screenshot under xvfb-run compared with a baseline drawn from the analytic configuration:
# a still tank seen from -y with a known orthographic camera, water (fluid particles, blue)
# filling [0, W] x [0, d], air (white) above, the free surface (red) at z = d. The baseline is
# computed from W, d and the camera alone, never from a previous run.
import os
import numpy as np
import sphtest as T
from paraview.simple import *
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util import numpy_support

a = T.args()
T.load(a, globals())
os.makedirs(a.out, exist_ok=True)
path = T.scene(a, "still_tank")
sc = T.read_json(path)
d, width, top = sc["fluid"][0]["box"]["max"][1], sc["fluid"][0]["box"]["max"][0], sc["domain"]["max"][1]
dp, t = 0.05, 0.5
W, H = 500, 300                       # pixels
cx, cz, scale = 0.5 * width, 0.4, 0.5  # camera focal point (m) and parallel scale (half height, m)
px_per_m = H / (2 * scale)

src = SPHFlume(SceneFile=path, Backend="cpu", Threads=1, Dp=dp, EndTime=t, OutputInterval=t)
surface = SPHFreeSurface(Input=src)
view = T.white_render_view([W, H], t)
view.OrientationAxesVisibility = 0
view.UseFXAA = 0
disp = Show(src, view)
ColorBy(disp, ("POINTS", "Type"))
lut = GetColorTransferFunction("Type")
lut.InterpretValuesAsCategories = 1
lut.Annotations = ["0", "fluid", "1", "fixed", "2", "moving"]
lut.IndexedColors = [0, 0, 1, 0.5, 0.5, 0.5, 0, 0.6, 0]
disp.SetScalarBarVisibility(view, False)
disp.PointSize = int(px_per_m * dp) + 2  # squares a little wider than dp: a closed water body
disp.Ambient, disp.Diffuse = 1.0, 0.0
sdisp = Show(surface, view)
sdisp.ColorArrayName = ["POINTS", ""]
sdisp.AmbientColor = sdisp.DiffuseColor = [1, 0, 0]
sdisp.Ambient, sdisp.Diffuse = 1.0, 0.0
sdisp.LineWidth = 3
sdisp.Position = [0, -0.5, 0]  # in front of the particles (the camera looks along +y)
view.CameraParallelProjection = 1
view.CameraFocalPoint = [cx, 0, cz]
view.CameraPosition = [cx, -5, cz]
view.CameraViewUp = [0, 0, 1]
view.CameraParallelScale = scale
shot = os.path.join(a.out, "still_tank_render.png")
SaveScreenshot(shot, view, ImageResolution=[W, H], TransparentBackground=0)

r = vtkPNGReader()
r.SetFileName(shot)
r.Update()
img = r.GetOutput()
nx, ny, _ = img.GetDimensions()
rgb = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(ny, nx, -1)[::-1, :, :3].astype(int)
T.check((nx, ny) == (W, H), "the screenshot is %dx%d" % (nx, ny))

# The analytic baseline: pixel (row, col) <-> (x, z) through the camera.
cols, rows = np.meshgrid(np.arange(W) + 0.5, np.arange(H) + 0.5)
x = cx + (cols - W / 2) / px_per_m
z = cz - (rows - H / 2) / px_per_m
water = (x > 0) & (x < width) & (z > 0) & (z < d)
air = (x > 0) & (x < width) & (z > d) & (z < top)
base = np.full((H, W, 3), 255, dtype=np.uint8)
base[water] = [0, 0, 255]
line = np.abs(z - d) < 1.5 / px_per_m
base[line & (x > 0) & (x < width)] = [255, 0, 0]
w = vtkImageData()
w.SetDimensions(W, H, 1)
w.GetPointData().SetScalars(numpy_support.numpy_to_vtk(base[::-1].reshape(-1, 3).copy(), deep=1))
pw = vtkPNGWriter()
pw.SetFileName(os.path.join(a.out, "still_tank_baseline.png"))
pw.SetInputData(w)
pw.Write()

# Compare class by class, ignoring a band of dp (plus the line) around every edge of the
# baseline: the particles' squares and the interpolated surface are dp-scale objects.
margin = dp + 3 / px_per_m
inner = (x > margin) & (x < width - margin)
is_blue = (rgb[..., 2] > 150) & (rgb[..., 0] < 100) & (rgb[..., 1] < 100)
is_white = (rgb > 200).all(axis=-1)
is_red = (rgb[..., 0] > 150) & (rgb[..., 1] < 100) & (rgb[..., 2] < 100)
wet = water & inner & (z > margin) & (z < d - margin)
dry = air & inner & (z > d + margin) & (z < top - margin)
T.check(is_blue[wet].mean() > 0.99, "water pixels are blue where the baseline has water (%.2f %%)" % (100 * is_blue[wet].mean()))
T.check(is_white[dry].mean() > 0.99, "air pixels are white where the baseline has air (%.2f %%)" % (100 * is_white[dry].mean()))
red_rows = [rr for rr in range(H) if is_red[rr, inner[rr]].sum() > 0.5 * inner[rr].sum()]
expected = H / 2 - (d - cz) * px_per_m
T.check(red_rows and abs(np.mean(red_rows) - expected) <= 2.0,
        "the free-surface line runs along row %.1f, the baseline's %.1f (+-2 px)" % (np.mean(red_rows) if red_rows else -1, expected))

# Screenshots from several pvbatch runs at once through states/xvfb.sh (the README's way to
# render headless). Under plain `xvfb-run -a` most of them abort with SIGABRT ("bad X server
# connection": Xvfb resets when ParaView closes its OpenGL probe window). Each child loads the
# plugin, runs a still tank, applies SPH Free Surface, shows both and saves a screenshot; every
# child must exit 0 with the water in its picture.
import os
import subprocess
import sys
import sphtest as T

CHILDREN = 3
a = T.args()
if "--child" in sys.argv:
    from paraview.simple import *
    T.load(a, globals())
    shot = sys.argv[sys.argv.index("--child") + 1]
    src = SPHFlume(SceneFile=T.scene(a, "still_tank"), Backend="cpu", Threads=1, Dp=0.05, EndTime=0.1, OutputInterval=0.1)
    view = T.white_render_view([300, 200], 0.1)
    disp = Show(src, view)
    ColorBy(disp, None)
    disp.AmbientColor = disp.DiffuseColor = [0, 0, 1]
    disp.PointSize = 6
    Show(SPHFreeSurface(Input=src), view)
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = [0.5, -5, 0.3], [0.5, 0, 0.3], [0, 0, 1]
    ResetCamera(view)
    SaveScreenshot(shot, view, ImageResolution=[300, 200])
else:
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util import numpy_support

    os.makedirs(a.out, exist_ok=True)
    wrapper = os.path.join(a.source_dir, "states", "xvfb.sh")
    shots = [os.path.join(a.out, "parallel_%d.png" % k) for k in range(CHILDREN)]
    for s in shots:
        if os.path.exists(s):
            os.remove(s)
    children = [subprocess.Popen(["bash", wrapper, a.pvbatch, os.path.abspath(__file__), "--plugin", a.plugin, "--source-dir", a.source_dir,
                                  "--child", s], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True) for s in shots]
    for k, c in enumerate(children):
        log, _ = c.communicate(timeout=200)
        T.check(c.returncode == 0, "child %d of %d, started together, exits 0 (got %d)%s" % (k + 1, CHILDREN, c.returncode,
                                                                                         "" if c.returncode == 0 else ":\n" + log[-1500:]))
    for s in shots:
        r = vtkPNGReader()
        r.SetFileName(s)
        r.Update()
        rgb = numpy_support.vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
        blue = ((rgb[:, 2] > 150) & (rgb[:, 0] < 100)).mean()
        T.check(blue > 0.05, "%s shows the water (%.0f %% blue pixels)" % (os.path.basename(s), 100 * blue))

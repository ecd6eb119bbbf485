# The filters on another code's particles: DualSPHysics 5.4 PartVTK files of a 2-D dam break
# (column 1 m x 2 m, dp 0.02 m, h = sqrt(2) dp, Wendland), arrays Vel, Rhop, Press, Type
# (3 = fluid), Mk. At t = 0 the water is still: level 2 m, hydrostatic wall pressure; at
# t = 0.6 s the column has collapsed. The two frames are shipped in tests/data.
import glob
import os
import sphtest as T
from paraview.simple import *

a = T.args()
folder = os.path.join(a.data, "dualsphysics-dambreak2d")
files = sorted(glob.glob(os.path.join(folder, "PartAll_*.vtk")))
T.load(a, globals())
T.check(len(files) >= 2, "the shipped DualSPHysics frames (t = 0 and 0.6 s) are in %s (found %d)" % (folder, len(files)))
rho0, g, dp = 1000.0, 9.81, 0.02
h, mass, d = 2 ** 0.5 * dp, rho0 * dp * dp, 2.0
reader = LegacyVTKReader(FileNames=files)
dsph = dict(DensityArrayName="Rhop", TypeArrayName="Type", FluidType=3, SmoothingLength=h, ParticleMass=mass, Kernel="Wendland C2")

gauge = SPHWaveGauge(Input=reader, UseSceneGauges=0, GaugePositions=[0.25, 0.5, 0.75], **dsph)
lev = T.table_columns(T.output(gauge, 0.0))
for x in ("0.25", "0.5", "0.75"):
    T.check(T.close(lev["x=" + x][0], d, rel=0.02), "level at x = %s m is %.4f m, the column's 2 m within 2 %%" % (x, lev["x=" + x][0]))
far = SPHWaveGauge(Input=reader, UseSceneGauges=0, GaugePositions=[3.0], **dsph)
bed = T.table_columns(T.output(far, 0.0))["x=3"][0]
T.check(abs(bed - 0.0) < dp, "the dry bed at x = 3 m reads as the bed's top (%.4f m)" % bed)

wall = SPHPlatePressure(Input=reader, SelectByBox=1, Box=[-0.005, 0.005, 0.01, 3.0], PressureArrayName="Press",
                        PartArrayName="Mk", ParticleSpacing=dp, **dsph)
prof = T.table_columns(T.output(wall, 0.0, 1))
worst = max(abs(p - rho0 * g * (d - z)) / (rho0 * g * (d - z))
            for z, p, f in zip(prof["z"], prof["pressure"], prof["face"]) if f == 1 and h <= z <= d - 2 * h)
T.check(worst <= 0.02, "the left wall's wetted face: DualSPHysics' Press within 2 %% of rho0 g (d - z) (worst %.2f %%)" % (100 * worst))
forces = T.table_columns(T.output(wall, 0.0, 2))
T.check(T.close(forces["force_downstream"][0], 0.5 * rho0 * g * d * d, rel=0.02),
        "force on the left wall %.0f N/m within 2 %% of rho0 g d^2/2" % forces["force_downstream"][0])

surface = SPHFreeSurface(Input=reader, **dsph)
line = T.output(surface, 0.0)
top = [line.GetPoint(i) for i in range(line.GetNumberOfPoints()) if 2 * h < line.GetPoint(i)[0] < 1 - 2 * h]
T.check(len(top) > 10 and all(abs(p[2] - d) <= 0.02 * d for p in top), "the free surface's top is flat at 2 m (%d points)" % len(top))

reader.UpdatePipelineInformation()
steps = list(reader.TimestepValues)
hydro = SPHWaveGauge(Input=reader, UseSceneGauges=0, GaugePositions=[0.5, 1.5, 2.0], ComputeOverAllTimeSteps=1, **dsph)
hydro.UpdatePipeline()
hg = T.table_columns(hydro.GetClientSideObject().GetOutputDataObject(0))
T.check(len(hg["time"]) == len(files), "over all time steps: one row per file (%d)" % len(files))
T.check(hg["x=0.5"][-1] < hg["x=0.5"][0] - 0.3, "the column collapses at x = 0.5 m (%.3f -> %.3f m)" % (hg["x=0.5"][0], hg["x=0.5"][-1]))
T.check(hg["x=1.5"][0] < dp and hg["x=1.5"][-1] > hg["x=1.5"][0] + dp, "the front passes x = 1.5 m (dry %.3f m, then %.3f m)" % (hg["x=1.5"][0], hg["x=1.5"][-1]))

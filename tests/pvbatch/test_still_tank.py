# Still water (VALIDATION.md 1): gauge levels at the still-water depth d, plate-face and
# probe pressures rho0 g (d - z), a flat free surface at d. Numbers from hydrostatics only.
import sphtest as T
from paraview.simple import *

a = T.args()
T.load(a, globals())
path = T.scene(a, "still_tank")
sc = T.read_json(path)
d = sc["fluid"][0]["box"]["max"][1]         # still-water depth: the water box's top (bed at z = 0)
width = sc["fluid"][0]["box"]["max"][0]     # the tank's inner width
rho0, g, dp = 1000.0, 9.81, 0.05
t = 1.0
src = SPHFlume(SceneFile=path, Backend="cpu", Dp=dp, EndTime=t, OutputInterval=0.5)

# Wave gauges at the scene's gauges and at extra positions.
gauge = SPHWaveGauge(Input=src, GaugePositions=[0.35, 0.65])
levels = T.table_columns(T.output(gauge, t))
T.check(levels["time"] == [t], "the gauge table holds the current time")
for name in ("level_left", "level_middle", "level_right", "x=0.35", "x=0.65"):
    T.check(T.close(levels[name][0], d, rel=0.02), "gauge %s level %.5f m within 2 %% of d = %g m" % (name, levels[name][0], d))

# The run's own probes (output 1, last row).
samples = T.table_columns(T.output(src, t, 1))
for name in ("p_z0.10", "p_z0.20", "p_z0.30", "p_z0.40"):
    z = float(name.split("z")[1])
    p, exact = samples[name][-1], rho0 * g * (d - z)
    T.check(T.close(p, exact, rel=0.02), "probe %s: %.1f Pa within 2 %% of rho0 g (d - z) = %.1f Pa" % (name, p, exact))

# Plate pressures on the tank's walls, selected by box: the right wall's upstream face and
# the left wall's downstream face are wetted faces at x = width and x = 0.
for label, box, face in (("right wall", [width, width + 0.5, 0.0, 1.0], 0), ("left wall", [-0.5, 0.0, 0.0, 1.0], 1)):
    plate = SPHPlatePressure(Input=src, SelectByBox=1, Box=box)
    prof = T.table_columns(T.output(plate, t, 1))
    xs = [x for x, f in zip(prof["x"], prof["face"]) if f == face]
    T.check(all(abs(x - xs[0]) < 1e-12 for x in xs) and abs(xs[0] - (width if face == 0 else 0.0)) < 1e-6,
            "the %s's wetted face lies on the tank's inner side (x = %g)" % (label, xs[0]))
    # Shepard interpolation is one-sided within a kernel support (2h) of the surface and
    # within h of the bed, so the pointwise check starts at z = h and stops 2h below d.
    h = T.field(T.output(src, t), "SmoothingLength")
    worst = 0.0
    for z, p, f in zip(prof["z"], prof["pressure"], prof["face"]):
        if f == face and h <= z <= d - 2 * h:
            worst = max(worst, abs(p - rho0 * g * (d - z)) / (rho0 * g * (d - z)))
    T.check(worst <= 0.02, "%s face pressure within 2 %% of rho0 g (d - z) for h <= z <= d - 2h (worst %.2f %%)" % (label, 100 * worst))
    forces = T.table_columns(T.output(plate, t, 2))
    F = forces["force_upstream" if face == 0 else "force_downstream"][0]
    exact = 0.5 * rho0 * g * d * d
    T.check(T.close(F, exact, rel=0.02), "%s force %.1f N/m within 2 %% of rho0 g d^2 / 2 = %.1f N/m" % (label, F, exact))
    dry = forces["force_downstream" if face == 0 else "force_upstream"][0]
    T.check(dry == 0.0, "the %s's outer face is dry (force 0)" % label)
    lev = forces["level_upstream" if face == 0 else "level_downstream"][0]
    T.check(T.close(lev, d, rel=0.02), "the water level beside the %s is %.4f m, within 2 %% of d" % (label, lev))

# The free surface: one flat line at d across the tank.
surface = SPHFreeSurface(Input=src)
line = T.output(surface, t)
zs = [line.GetPoint(i)[2] for i in range(line.GetNumberOfPoints())]
xs = [line.GetPoint(i)[0] for i in range(line.GetNumberOfPoints())]
T.check(line.GetNumberOfLines() >= 1 and len(zs) > 10, "a free-surface line (%d points, %d lines)" % (len(zs), line.GetNumberOfLines()))
h = T.field(T.output(src, t), "SmoothingLength")
inner = [z for x, z in zip(xs, zs) if 2 * h <= x <= width - 2 * h]
T.check(max(abs(z - d) for z in inner) <= 0.02 * d,
        "the free surface is flat at d more than 2h from the walls: |z - d| <= %.4f m (2 %% of d), worst %.5f m"
        % (0.02 * d, max(abs(z - d) for z in inner)))
T.check(max(abs(z - d) for z in zs) <= 0.05 * d,
        "and within 5 %% of d next to the walls, where the walls' particles bend the contour (worst %.4f m)"
        % max(abs(z - d) for z in zs))
T.check(min(xs) < 0.1 * width and max(xs) > 0.9 * width, "it spans the tank (x from %.3f to %.3f m)" % (min(xs), max(xs)))
grid = T.output(surface, t, 1)
T.check(grid.IsA("vtkImageData") and grid.GetPointData().GetArray("VolumeFraction") is not None, "output 1 is the interpolated grid")

# The seed's breakwater (variant A, coarse): two rows of 20 stacked plates in still water at
# t = 0. The plate filter finds the rows and plates by part name, the faces see hydrostatic
# pressure, the net horizontal force on each row vanishes (same depth on both sides), and the
# wave-gauge filter reproduces all the run's gauges and face probes exactly.
import sphtest as T
from paraview.simple import *

a = T.args()
T.load(a, globals())
src = SPHFlume(SceneFile=T.scene(a, "breakwater_A_quick"), Backend="cpu", Threads=1)
sc = T.read_json(T.scene(a, "breakwater_A_quick"))
bw = sc["breakwaters"][0]
d, rho0, g = sc["fluid"][0]["box"]["max"][1], 1000.0, 9.81
frame = T.output(src, 0.0)
h = T.field(frame, "SmoothingLength")
plates = SPHPlatePressure(Input=src, PartNames=bw["name"] + "_row*")
faces = T.output(plates, 0.0, 0)
n_plates = int(round((bw["z_top"] - bw["z_bottom"] + bw["gap"]) / (bw["plate_height"] + bw["gap"])))
T.check(faces.GetNumberOfLines() == 2 * len(bw["rows"]) * n_plates,
        "%d rows x %d plates x 2 faces = %d face lines" % (len(bw["rows"]), n_plates, faces.GetNumberOfLines()))
forces = T.table_columns(T.output(plates, 0.0, 2))
T.check(len(forces["row"]) == len(bw["rows"]), "one force row per plate row")
for r, x in enumerate(bw["rows"]):
    T.check(abs(0.5 * (forces["x_upstream"][r] + forces["x_downstream"][r]) - x) < 0.5 * sc["dp"], "row %d is centred at x = %g m" % (r, x))
    F = forces["force_upstream"][r]
    T.check(abs(forces["net_force"][r]) < 1e-3 * F, "row %d: still water pushes both faces alike (net %.3g of %.0f N/m)" % (r, forces["net_force"][r], F))
prof = T.table_columns(T.output(plates, 0.0, 1))
worst, n = 0.0, 0
for z, p in zip(prof["z"], prof["pressure"]):
    rel = (z - bw["z_bottom"]) % (bw["plate_height"] + bw["gap"])   # position within the plate's face
    if z < d - 4 * h and 0.25 * bw["plate_height"] <= rel <= 0.75 * bw["plate_height"]:
        worst = max(worst, abs(p - rho0 * g * (d - z)) / (rho0 * g * (d - z)))
        n += 1
T.check(n > 0 and worst <= 0.02, "plate faces: pressure within 2 %% of rho0 g (d - z) on the middle half of each face, 4h (2 coarse-lattice kernel supports) below the surface (%d samples, worst %.2f %%)" % (n, 100 * worst))
T.check(all(p != p for z, p in zip(prof["z"], prof["pressure"]) if z > d + 2 * h), "faces above the water are dry")

gauge = SPHWaveGauge(Input=src)
mine = T.table_columns(T.output(gauge, 0.0))
run = T.table_columns(T.output(src, 0.0, 1))
same = list(mine) == list(run) and all(mine[k][0] == run[k][0] or (mine[k][0] != mine[k][0] and run[k][0] != run[k][0]) for k in run)
T.check(same, "SPH Wave Gauge reproduces all %d columns of the run's samples (gauges, run-up gauges, face probes) exactly" % len(run))

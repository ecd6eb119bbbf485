# Output 0: particles in the x-z plane with the documented arrays and types; output 1: the samples.
import subprocess
import sphtest as T
from paraview.simple import *

a = T.args()
T.load(a, globals())
path = T.scene(a, "still_tank")
src = SPHFlume(SceneFile=path, Backend="cpu", EndTime=0.2, Dp=0.05)
d = T.output(src, 0.2)
n = d.GetNumberOfPoints()
T.check(d.IsA("vtkPolyData"), "output 0 is vtkPolyData")
T.check(d.GetNumberOfVerts() == n and d.GetNumberOfCells() == n, "one vertex cell per particle (%d)" % n)
T.check(all(abs(d.GetPoint(i)[1]) == 0.0 for i in range(n)), "every point has y = 0 (x-z plane)")
for name, comps in (("Velocity", 3), ("Pressure", 1), ("Density", 1), ("Type", 1), ("Part", 1)):
    arr = d.GetPointData().GetArray(name)
    T.check(arr is not None and arr.GetNumberOfComponents() == comps and arr.GetNumberOfTuples() == n,
            "point array %s with %d component(s)" % (name, comps))
types = T.point_array(d, "Type")
parts = T.point_array(d, "Part")
names = d.GetFieldData().GetAbstractArray("PartNames")
part_names = [names.GetValue(i) for i in range(names.GetNumberOfValues())]
T.check(set(types) == {0, 1}, "a still tank has fluid (0) and fixed boundary (1) particles only")
T.check(part_names == ["water", "tank"], "PartNames are the scene's objects: %s" % part_names)
T.check(all((t == 0) == (p == 0) for t, p in zip(types, parts)), "fluid particles belong to 'water', the rest to 'tank'")
vel = T.point_array(d, "Velocity")
T.check(all(v[1] == 0.0 for v in vel), "velocities lie in the x-z plane")
rho = T.point_array(d, "Density")
T.check(all(900 < r < 1100 for r in rho), "densities near rho0")
T.check(abs(T.field(d, "SimulationTime") - 0.2) < 1e-12, "the frame is at t = 0.2 s")
T.check(T.field(d, "RunStatus") == "ok", "RunStatus is ok")
T.check(T.field(d, "Scheme").startswith("artificial viscosity alpha"), "the Scheme field states the viscosity, delta-SPH and shifting")

if a.cli:
    out = subprocess.run([a.cli, "check", path, "--set", "dp=0.05"], capture_output=True, text=True).stdout
    fluid = int(out.split("fluid ")[1].split(",")[0])
    T.check(types.count(0) == fluid, "as many fluid particles as 'sphflume check' reports (%d)" % fluid)

tab = T.output(src, 0.2, 1)
T.check(tab.IsA("vtkTable"), "output 1 is vtkTable")
cols = T.table_columns(tab)
T.check(tab.GetColumnName(0) == "time", "the first column is time")
T.check(set(cols) == {"time", "level_left", "level_middle", "level_right", "p_z0.10", "p_z0.20", "p_z0.30", "p_z0.40"},
        "a column per gauge and probe")
T.check(len(cols["time"]) == 11 and abs(cols["time"][-1] - 0.2) < 1e-12,
        "samples every gauge_interval up to the frame time (%d rows)" % len(cols["time"]))

# Asking output 1 alone (a spreadsheet showing only the samples) honours its own time.
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
algo = src.GetClientSideObject()
algo.GetOutputInformation(1).Set(SDDP.UPDATE_TIME_STEP(), 0.1)
algo.Update(1)
only = T.table_columns(algo.GetOutputDataObject(1))
T.check(abs(only["time"][-1] - 0.1) < 1e-12, "output 1 asked alone at t = 0.1 s holds the samples up to 0.1 s")

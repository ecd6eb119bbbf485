# sph-flume: run a scene headless and post-process it with the SPHFlume filters.
#
#   pvbatch states/run_scene.py --scene states/scenes/still_tank.json --out out/still_tank
#       [--set key=value]... [--dp DP] [--end-time T] [--output-interval DT]
#       [--backend auto|cpu|cuda] [--threads N] [--plates PATTERN | --plate-box XMIN XMAX ZMIN ZMAX]
#       [--window T0 T1] [--snapshots T ...] [--render] [--plugin SPHFlume.so]
#
# Writes into --out:
#   particles.pvd (+ particles/*.vtp)   the particles at every output time (Velocity, Pressure, ...)
#   free_surface.pvd (+ free_surface/*.vtp)  the free-surface line at every output time
#   gauges.csv            the run's gauge levels and probe pressures (the CLI's gauges.csv)
#   wave_statistics.csv   per gauge: mean level, mean and maximum crest-to-trough height in the window,
#                         by SPH Wave Gauge over the output frames (as sampled every output
#                         interval: for wave heights use an interval of T/20 or less, or analyse
#                         gauges.csv, sampled every gauge interval, with `sphflume analyze`)
#   plate_pressure.csv    time, row, plate, face, x, z, pressure along the plate faces (with --plates)
#   plate_forces.csv      time, row, horizontal forces on the faces and net (N/m) (with --plates)
#   hydrographs.png, pressure_profiles.png, snapshot_velocity_T.png   plots (matplotlib)
#   summary.json          what ran, how long, and where the files are
#
# Loaded in the ParaView GUI (File > Load State), it builds the same pipeline for the scene
# named by SPHFLUME_SCENE (default states/scenes/still_tank.json) and writes nothing.
import argparse
import csv
import json
import os
import sys
import time

from paraview.simple import *  # noqa: F401,F403

HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else os.getcwd()
REPO = os.path.dirname(HERE)


def load_plugin(path):
    if "SPHFlume" in globals():
        return
    candidates = [path] if path else []
    candidates += [os.environ.get("SPHFLUME_PLUGIN", "")]
    for build in ("build", "build-pv"):
        candidates.append(os.path.join(REPO, build, "lib", "paraview-5.11", "plugins", "SPHFlume", "SPHFlume.so"))
    for c in candidates:
        if c and os.path.exists(c):
            LoadPlugin(c, remote=False, ns=globals())
            return
    raise SystemExit("run_scene.py: cannot find the SPHFlume plugin; pass --plugin PATH or set SPHFLUME_PLUGIN")


def parse(argv):
    p = argparse.ArgumentParser(description="Run an sph-flume scene with pvbatch and post-process it.")
    p.add_argument("--scene", default=os.environ.get("SPHFLUME_SCENE", os.path.join(REPO, "states", "scenes", "still_tank.json")))
    p.add_argument("--out", default="")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="scene override, as the CLI's --set")
    p.add_argument("--dp", type=float, default=0.0)
    p.add_argument("--end-time", type=float, default=0.0)
    p.add_argument("--output-interval", type=float, default=0.0)
    p.add_argument("--backend", default="auto", choices=["auto", "cpu", "cuda"])
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--plates", default="", help="part names of plates, e.g. 'bw_row*' (default: all breakwater plates)")
    p.add_argument("--plate-box", type=float, nargs=4, default=None, metavar=("XMIN", "XMAX", "ZMIN", "ZMAX"))
    p.add_argument("--window", type=float, nargs=2, default=[0.0, 0.0], metavar=("T0", "T1"),
                   help="time window of the wave statistics (default: all)")
    p.add_argument("--snapshots", type=float, nargs="*", default=None, help="times of the velocity snapshots")
    p.add_argument("--snapshot-x", type=float, nargs=2, default=None, metavar=("XMIN", "XMAX"),
                   help="x range of the velocity snapshots (default: all, or 6 m around the plate rows)")
    p.add_argument("--render", action="store_true", help="also save a ParaView screenshot (needs X: xvfb-run)")
    p.add_argument("--plugin", default="")
    p.add_argument("--memory-mb", type=float, default=2048.0,
                   help="frame memory budget of the source (raised, up to half the RAM, to keep every frame)")
    p.add_argument("--surface-grid", type=float, default=0.5, metavar="FACTOR",
                   help="free-surface grid spacing as a fraction of h (the filter's GridSpacingFactor)")
    p.add_argument("--particles-every", type=int, default=1, metavar="N",
                   help="write the particles of every N-th frame only (0: none)")
    a, _ = p.parse_known_args(argv)
    return a


def columns(table):
    return {table.GetColumnName(c): [table.GetColumn(c).GetValue(r) for r in range(table.GetNumberOfRows())]
            for c in range(table.GetNumberOfColumns())}


def write_csv(path, cols, order=None):
    names = order or list(cols)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(names)
        for r in range(len(cols[names[0]]) if names else 0):
            w.writerow(["%.9g" % cols[n][r] if isinstance(cols[n][r], float) else cols[n][r] for n in names])


def write_pvd(path, entries):
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
        for t, name in entries:
            f.write('    <DataSet timestep="%.9g" group="" part="0" file="%s"/>\n' % (t, name))
        f.write("  </Collection>\n</VTKFile>\n")


def write_vtp(path, data):
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    copy = vtkPolyData()
    copy.ShallowCopy(data)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(copy)
    # Inline binary, not appended: Debian 12's expat (2.5.0-1+deb12u5, reparse deferral) makes
    # VTK 9.2's reader fail on appended data of more than a few kB ("not well-formed").
    w.SetDataModeToBinary()
    w.Write()


def report_progress(src):
    """Prints the source's progress (ParaView's progress bar) on the console, every 10 %."""
    algo = src.GetClientSideObject()
    state = {"last": -1}

    def on_progress(obj, event):
        step = int(obj.GetProgress() * 10)
        if step != state["last"] and 0 < step < 10:
            state["last"] = step
            print("run_scene.py:   %d %% of the way to t = %g s" % (10 * step, state.get("t", 0.0)), flush=True)
        if step >= 10 or step == 0:
            state["last"] = -1

    algo.AddObserver("ProgressEvent", on_progress)
    return state


def build(a):
    """The pipeline: source, free surface, wave gauges, plate pressures (when there are plates)."""
    src = SPHFlume(registrationName="SPH Flume", SceneFile=os.path.abspath(a.scene), Backend=a.backend,
                   Threads=a.threads, Dp=a.dp, EndTime=a.end_time, OutputInterval=a.output_interval,
                   Overrides=list(a.set), FrameMemoryBudget=a.memory_mb)
    surface = SPHFreeSurface(registrationName="Free Surface", Input=src, GridSpacingFactor=a.surface_grid)
    gauges = SPHWaveGauge(registrationName="Wave Gauges", Input=src)
    plates = None
    src.UpdatePipelineInformation()
    if a.plate_box:
        plates = SPHPlatePressure(registrationName="Plate Pressure", Input=src, SelectByBox=1, Box=a.plate_box)
    else:
        pattern = a.plates
        if not pattern:
            # The scene's breakwater plates, if any ("<name>_row<r>_plate<p>").
            src.UpdatePipeline(0.0)
            names = src.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetAbstractArray("PartNames")
            parts = [names.GetValue(i) for i in range(names.GetNumberOfValues())] if names else []
            pattern = " ".join(sorted({p.split("_row")[0] + "_row*" for p in parts if "_row" in p and "_plate" in p}))
        if pattern:
            plates = SPHPlatePressure(registrationName="Plate Pressure", Input=src, PartNames=pattern)
    return src, surface, gauges, plates


def show(src, surface, plates, t=None):
    view = GetActiveViewOrCreate("RenderView")
    if t is not None:
        view.ViewTime = t
        src.UpdatePipeline(t)
    d = Show(src, view)
    ColorBy(d, ("POINTS", "Velocity", "Magnitude"))
    d.SetScalarBarVisibility(view, True)
    d.PointSize = 3.0
    sd = Show(surface, view)
    sd.LineWidth = 2.0
    # In front of the particles (the camera looks along +y), so that the line is not hidden.
    b = src.GetDataInformation().GetBounds()
    sd.Position = [0, -0.01 * max(b[1] - b[0], b[5] - b[4], 1e-3), 0]
    if plates:
        pd = Show(plates, view)
        pd.Position = sd.Position
        ColorBy(pd, ("POINTS", "Pressure"))
        pd.LineWidth = 3.0
    d.RescaleTransferFunctionToDataRange(False, True)
    frame(view, src)
    return view


def frame(view, src, aspect=None):
    """Looks at the x-z plane from -y, the whole scene filling the view."""
    b = src.GetDataInformation().GetBounds()
    cx, cz = 0.5 * (b[0] + b[1]), 0.5 * (b[4] + b[5])
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [cx, 0, cz]
    view.CameraPosition = [cx, -10 * max(b[1] - b[0], b[5] - b[4], 1e-3), cz]
    view.CameraViewUp = [0, 0, 1]
    w, hgt = view.ViewSize if aspect is None else aspect
    view.CameraParallelScale = 0.55 * max(b[5] - b[4], (b[1] - b[0]) * hgt / max(w, 1))


def plots(out, gauges_cols, profiles, snapshots, times, gauge_names):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    names = [n for n in gauges_cols if n in gauge_names]
    probe_like = [n for n in gauges_cols if n != "time" and n not in gauge_names]

    def series(columns, ylabel, title, name):
        fig, ax = plt.subplots(figsize=(10, 4.5))
        for n in columns[:8]:
            ax.plot(gauges_cols["time"], gauges_cols[n], label=n, lw=1)
        ax.set_xlabel("t (s)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, ncol=4)
        fig.tight_layout()
        fig.savefig(os.path.join(out, name), dpi=120)
        plt.close(fig)
        written.append(name)

    if names:
        series(names, "water level (m)", "Hydrographs (SPH Flume gauges)", "hydrographs.png")
    if probe_like:
        series(probe_like, "pressure (Pa)", "Probe pressures (SPH Flume probes%s)" % (", the first 8" if len(probe_like) > 8 else ""),
               "probes.png")
    if profiles:
        t, prof = profiles
        rows = sorted(set(prof["row"]))
        fig, axes = plt.subplots(1, len(rows), figsize=(4 * len(rows), 5), squeeze=False, sharey=True)
        for ax, r in zip(axes[0], rows):
            for face, label, style in ((0, "upstream face", "-"), (1, "downstream face", "--")):
                pts = [(z, p) for z, p, rr, f in zip(prof["z"], prof["pressure"], prof["row"], prof["face"])
                       if rr == r and f == face and p == p]
                if pts:
                    ax.plot([p / 1000.0 for z, p in pts], [z for z, p in pts], style, marker=".", ms=2, lw=0.8, label=label)
            ax.set_title("row %d" % r)
            ax.set_xlabel("pressure (kPa)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        axes[0][0].set_ylabel("z (m)")
        fig.suptitle("Pressure over depth on the plate faces, t = %g s" % t)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "pressure_profiles.png"), dpi=120)
        plt.close(fig)
        written.append("pressure_profiles.png")
    for t, xs, zs, speed, dp in snapshots:
        fig, ax = plt.subplots(figsize=(12, 4))
        xr = max(max(xs) - min(xs), 1e-9) if xs else 1.0
        zr = max(max(zs) - min(zs), 1e-9) if zs else 1.0
        # Markers about one particle spacing wide at the plot's scale (equal aspect).
        scale = min(12 * 72 * 0.75 / xr, 4 * 72 * 0.75 / zr)
        sc = ax.scatter(xs, zs, c=speed, s=max(0.05, (0.9 * dp * scale) ** 2), cmap="viridis", linewidths=0)
        fig.colorbar(sc, ax=ax, label="|velocity| (m/s)")
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        ax.set_title("Particles coloured by velocity, t = %g s" % t)
        fig.tight_layout()
        name = "snapshot_velocity_%g.png" % t
        fig.savefig(os.path.join(out, name), dpi=120)
        plt.close(fig)
        written.append(name)
    return written


def run(a):
    load_plugin(a.plugin)
    src, surface, gauges, plates = build(a)
    times = list(src.TimestepValues)
    progress = report_progress(src) if a.out else {}
    if not a.out:
        show(src, surface, plates)
        return
    out = os.path.abspath(a.out)
    for sub in ("particles", "free_surface"):
        os.makedirs(os.path.join(out, sub), exist_ok=True)
    snap_times = a.snapshots if a.snapshots is not None else [times[len(times) // 2], times[-1]]
    snap_index = {min(range(len(times)), key=lambda k: abs(times[k] - s)) for s in snap_times}
    profile_index = max(snap_index)
    started = time.time()
    particles_pvd, surface_pvd, pressure_rows, force_rows, snapshots, profiles = [], [], [], [], [], None
    frames, last, gauge_names = 0, 0.0, set()
    status = "ok"
    stats_ok = True
    for k, t in enumerate(times):
        progress["t"] = t
        src.UpdatePipeline(t)
        d = src.GetClientSideObject().GetOutputDataObject(0)
        if k == 0:
            names = d.GetFieldData().GetAbstractArray("GaugeNames")
            gauge_names = {names.GetValue(i) for i in range(names.GetNumberOfValues())} if names else set()
            # Keep every frame when memory allows, so that the statistics pass below walks
            # kept frames instead of running the scene again.
            need_mb = 1.2 * len(times) * d.GetActualMemorySize() / 1024.0
            ram_mb = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2.0 ** 20
            if need_mb > a.memory_mb:
                if need_mb <= 0.5 * ram_mb:
                    src.FrameMemoryBudget = need_mb
                else:
                    stats_ok = False
                    print("run_scene.py: %d frames need %.0f MB, more than half the RAM: no wave-statistics pass"
                          % (len(times), need_mb), file=sys.stderr)
        run_status = d.GetFieldData().GetAbstractArray("RunStatus")
        run_status = run_status.GetValue(0) if run_status else "no output"
        if run_status != "ok":
            status = run_status
            print("run_scene.py: the run stopped: %s" % status, file=sys.stderr)
            break
        if a.particles_every > 0 and (k % a.particles_every == 0 or k == len(times) - 1):
            name = "particles/particles_%04d.vtp" % k
            write_vtp(os.path.join(out, name), d)
            particles_pvd.append((t, name))
        frames = k + 1
        last = t
        particles, spacing = d.GetNumberOfPoints(), d.GetFieldData().GetArray("ParticleSpacing").GetValue(0)
        surface.UpdatePipeline(t)
        name = "free_surface/free_surface_%04d.vtp" % k
        write_vtp(os.path.join(out, name), surface.GetClientSideObject().GetOutputDataObject(0))
        surface_pvd.append((t, name))
        if plates:
            plates.UpdatePipeline(t)
            prof = columns(plates.GetClientSideObject().GetOutputDataObject(1))
            forces = columns(plates.GetClientSideObject().GetOutputDataObject(2))
            for r in range(len(prof["z"])):
                pressure_rows.append([t] + [prof[c][r] for c in ("row", "plate", "face", "x", "z", "pressure")])
            for r in range(len(forces["row"])):
                force_rows.append([t] + [forces[c][r] for c in ("row", "force_upstream", "force_downstream", "net_force",
                                                                  "level_upstream", "level_downstream")])
            if k == profile_index:
                profiles = (t, prof)
        if k in snap_index:
            vel = d.GetPointData().GetArray("Velocity")
            typ = d.GetPointData().GetArray("Type")
            lo, hi = a.snapshot_x if a.snapshot_x else (-1e300, 1e300)
            if not a.snapshot_x and plates and prof["x"]:
                # Near the structure, as the seed paper's figures: 6 m either side of its rows.
                lo, hi = min(prof["x"]) - 6.0, max(prof["x"]) + 6.0
            fluid = [i for i in range(d.GetNumberOfPoints()) if typ.GetValue(i) == 0 and lo <= d.GetPoint(i)[0] <= hi]
            snapshots.append((t, [d.GetPoint(i)[0] for i in fluid], [d.GetPoint(i)[2] for i in fluid],
                              [sum(c * c for c in vel.GetTuple3(i)) ** 0.5 for i in fluid], spacing))
        print("run_scene.py: t = %g s (%d/%d), %.1f s elapsed" % (t, k + 1, len(times), time.time() - started), flush=True)
    wall = time.time() - started
    write_pvd(os.path.join(out, "particles.pvd"), particles_pvd)
    write_pvd(os.path.join(out, "free_surface.pvd"), surface_pvd)

    samples = columns(src.GetClientSideObject().GetOutputDataObject(1))
    write_csv(os.path.join(out, "gauges.csv"), samples)
    files = ["particles.pvd", "free_surface.pvd", "gauges.csv"]
    if plates and pressure_rows:
        with open(os.path.join(out, "plate_pressure.csv"), "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["time", "row", "plate", "face", "x", "z", "pressure"])
            w.writerows([["%.9g" % v if isinstance(v, float) else v for v in r] for r in pressure_rows])
        with open(os.path.join(out, "plate_forces.csv"), "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["time", "row", "force_upstream", "force_downstream", "net_force", "level_upstream", "level_downstream"])
            w.writerows([["%.9g" % v if isinstance(v, float) else v for v in r] for r in force_rows])
        files += ["plate_pressure.csv", "plate_forces.csv"]

    # Wave statistics over the output frames, walked by the filter (kept frames: no rerun).
    stats = None
    if status == "ok" and stats_ok and len(samples) > 1:
        gauges.ComputeOverAllTimeSteps = 1
        gauges.WindowStart, gauges.WindowEnd = a.window
        gauges.UpdatePipeline()
        stats = columns(gauges.GetClientSideObject().GetOutputDataObject(1))
        if stats.get("gauge"):
            write_csv(os.path.join(out, "wave_statistics.csv"), stats)
            files.append("wave_statistics.csv")
    files += plots(out, samples, profiles, snapshots, times, gauge_names)

    if a.render:
        view = show(src, surface, plates, last)
        view.ViewSize = [1600, 600]
        frame(view, src, [1600, 600])
        SaveScreenshot(os.path.join(out, "render_%g.png" % last), view, ImageResolution=[1600, 600])
        files.append("render_%g.png" % last)

    # dp, particles and sim_time as the CLI's summary names them, so that
    # states/convergence_report.py reads these runs as it reads the CLI's.
    summary = {"scene": os.path.abspath(a.scene), "overrides": a.set, "backend": a.backend, "status": status,
               "frames": frames, "last_time": last, "sim_time": last, "wall_s": wall, "files": files}
    if frames:
        summary.update(dp=spacing, particles=particles)
    if stats:
        summary["wave_statistics"] = stats
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print("run_scene.py: %d frames to t = %g s in %.1f s; results in %s" % (frames, last, wall, out))
    if status != "ok":
        raise SystemExit(4)


run(parse(sys.argv[1:] if __name__ == "__main__" else []))

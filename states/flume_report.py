# sph-flume: the seed paper's study, end to end. Runs the empty flume and the breakwater
# variants through the ParaView pipeline (pvbatch states/run_scene.py: the SPH Flume source
# and the free-surface, wave-gauge and plate-pressure filters), then compares them:
# transmission coefficient Kt = H_t / H_empty at the gauge 10 m behind the structure,
# run-up on the upstream row, reflection in front of it (Mansard & Funke), hydrographs,
# velocity snapshots near the plates and pressure profiles on the plate faces, collected in
# OUT/report.md.
#
#   /usr/bin/python3 states/flume_report.py [--dp 0.025 [0.01875 ...]] [--end-time 30] [--variants A B]
#       [--backend auto|cpu|cuda] [--out out/flume] [--set key=value]... [--rerun]
#   /usr/bin/python3 states/flume_report.py --quick --variants B   # the README's main job
#
# With several --dp the study runs at each (OUT/dp<DP>/, each with its own report.md) and
# OUT/report.md is the convergence study: Kt, Kt1, run-up and plate forces per dp with the
# Richardson-extrapolated values, their uncertainties and whether the A/B difference survives
# resolution (states/convergence_report.py's table and plot). A run already finished in OUT
# with the same scene, dp, overrides and end time is reused, so a finer dp can be added to a
# study without running the coarser ones again; --rerun runs everything again.
#
# --quick runs each variant in its compact 56 m flume (breakwater_<V>_quick.json, 22 s, at the
# scene's dp: 0.0833 m for A, 0.125 m for B, three and four particles per gap) and takes
# Kt = 2 a1_t / H_I with the incident height H_I separated from the reflected wave in front of the
# structure (Mansard & Funke, gauges mf1-mf3), so no empty-flume run is needed. Mansard & Funke
# separate the first harmonic, so the transmitted height is its first harmonic too (2 a1): a
# zero up-crossing H_t, which the plates' shed harmonics raise, over H_I reads about 0.05 high.
#
# Each run's own files stay in OUT/<scene>/ (see run_scene.py). Numbers come from the core
# (`sphflume analyze`), so they match the command line and the filters.
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import convergence_report  # noqa: E402
from convergence_report import first_harmonic_height, kn, paddle_period, read_scene, still_water_level, wavemaker  # noqa: E402

REPO = os.path.dirname(HERE)
SCENES = os.path.join(HERE, "scenes")
SPHFLUME = os.path.join(REPO, "build", "core", "sphflume")
PAPER_MAX_TRANSMITTED = {"A": 0.65, "B": 0.95}  # m, Rosic et al. (2021), for H = 1.5 m


def parse():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--dp", type=float, nargs="+", default=None, help="one dp (default 0.025), or several for the convergence study")
    p.add_argument("--end-time", type=float, default=30.0)
    p.add_argument("--window", type=float, nargs=2, default=None, metavar=("T0", "T1"),
                   help="time window of the wave statistics (default: the last 8 s, two periods)")
    p.add_argument("--variants", nargs="*", default=["A", "B"], choices=["A", "B"])
    p.add_argument("--backend", default="auto", choices=["auto", "cpu", "cuda"])
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--out", default=os.path.join(REPO, "out", "flume"))
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override for every scene")
    p.add_argument("--sphflume", default=SPHFLUME)
    p.add_argument("--quick", action="store_true", help="each variant in its compact flume at the scene dp, one run each (the main job: --variants B)")
    p.add_argument("--rerun", action="store_true", help="run again the runs already finished in OUT")
    a = p.parse_args()
    if a.quick and a.dp:
        p.error("--quick runs each scene at its own dp: it takes no --dp")
    a.dp = a.dp or [0.025]
    if any(dp <= 0 for dp in a.dp) or len(set(a.dp)) != len(a.dp):
        p.error("--dp needs positive values, each once (got %s)" % " ".join("%g" % dp for dp in a.dp))
    return a


def piston_index(spec):
    """The index in solids of the piston, the scene's one wavemaker."""
    try:
        return wavemaker(spec)[0]
    except ValueError as e:
        sys.exit("flume_report: scene %s: %s" % (spec["name"], e))


def gauge_x(spec, name):
    return next(g["x"] for g in spec["gauges"] if g["name"] == name)


def places(spec):
    """Where the report's gauges stand, in words, from the scene."""
    k = piston_index(spec)
    face = spec["solids"][k]["box"]["max"][0]  # the piston's rest face, towards the water
    rows = [x for bw in spec.get("breakwaters", []) for x in bw["rows"]]
    x_in, x_out = gauge_x(spec, "input"), gauge_x(spec, "transmitted")
    mf = ", ".join("%g" % gauge_x(spec, n) for n in ("mf1", "mf2", "mf3"))
    behind = ", %g m behind the downstream row" % (x_out - max(rows)) if rows else ""
    return {"input": "x = %g m (%g m in front of the piston)" % (x_in, x_in - face),
            "transmitted": "x = %g m%s" % (x_out, behind), "mf": "x = %s m" % mf}


def scene_overrides(a, scene, variant):
    sets = list(a.set)
    # The piston must be at least 2h thick; the scenes make it 0.25 m, enough down to
    # dp = 0.0625 m at h = 2 dp. It keeps its rest face (box max x).
    spec = read_scene(scene)
    k = piston_index(spec)
    piston = spec["solids"][k]["box"]
    thickness = max(piston["max"][0] - piston["min"][0], 2 * spec["physics"]["h_over_dp"] * a.dp)
    sets.append("solids.%d.box.min=[%g,%g]" % (k, piston["max"][0] - thickness, piston["min"][1]))
    if variant:
        # Plates must be at least 2 dp thick to be watertight on the lattice, face probes at
        # least dp apart: the scene's values, raised where the dp asks for it. A value the user
        # sets is the user's (the scene check refuses one too small for the dp).
        given = {kv.split("=", 1)[0] for kv in a.set}
        plates = spec["breakwaters"][0]
        for key, least in (("thickness", 2 * a.dp), ("face_probe_spacing", a.dp)):
            if "breakwaters.0." + key not in given:
                sets.append("breakwaters.0.%s=%g" % (key, max(plates[key], least)))
    return sets


def run_scene(a, scene, variant):
    out = os.path.join(a.out, scene)
    cmd = ["pvbatch", os.path.join(HERE, "run_scene.py"), "--scene", os.path.join(SCENES, scene + ".json"), "--out", out,
           "--dp", str(a.dp), "--end-time", str(a.end_time), "--backend", a.backend, "--threads", str(a.threads),
           "--window", str(a.window[0]), str(a.window[1])]
    if variant:
        cmd += ["--plates", variant + "_row*", "--snapshots", "14", "16", "18", "22"]
    for s in scene_overrides(a, scene, variant):
        cmd += ["--set", s]
    print("flume_report: running", scene, "(dp %g m, %g s)" % (a.dp, a.end_time), flush=True)
    start = time.time()
    code = subprocess.run(cmd).returncode
    if code != 0:
        sys.exit("flume_report: the run of %s stopped (run_scene.py exit %d, its reason above); what it wrote is in %s" % (scene, code, out))
    return out, time.time() - start


def finished_run(a, scene, variant):
    """The summary of a run of this scene already finished in OUT with the same dp, overrides
    and end time, or None."""
    try:
        with open(os.path.join(a.out, scene, "summary.json")) as f:
            s = json.load(f)
    except (OSError, ValueError):
        return None
    same = (s.get("status") == "ok" and s.get("overrides") == scene_overrides(a, scene, variant)
            and abs(s.get("dp", 0.0) - a.dp) <= 1e-9 * a.dp and s.get("sim_time", 0.0) >= a.end_time - 1e-9)
    return s if same else None


def run_or_reuse(a, scene, variant):
    done = None if a.rerun else finished_run(a, scene, variant)
    if done:
        print("flume_report: reusing the finished run of %s in %s (--rerun runs it again)" % (scene, os.path.join(a.out, scene)), flush=True)
        return os.path.join(a.out, scene), done["wall_s"]
    return run_scene(a, scene, variant)


def analyze(a, out, scene, variant):
    """The run's wave statistics, reflection and (for a breakwater) plate forces, with the scene
    as the run resolved it (the report's overrides move the face probes with dp)."""
    cmd = [a.sphflume, "analyze", os.path.join(out, "gauges.csv"), "--from", str(a.window[0]), "--to", str(a.window[1]),
           "--reflection", "mf1,mf2,mf3", "--scene", os.path.join(SCENES, scene + ".json")]
    for s in ["dp=%g" % a.dp] + scene_overrides(a, scene, variant):
        cmd += ["--set", s]
    if variant:
        cmd.append("--plate-forces")
    return convergence_report.sphflume_analyze(cmd)


def peak_forces(stats):
    """Each plate row's net horizontal force over the window in words (kN/m): its single largest
    sample / its significant peak F1/3 ('-' under three whole waves)."""
    rows = stats.get("plate_forces", {})
    return ", ".join("%s %s / %s" % (row.split("_")[-1], kn(f["net"]["max"]), kn(f["net"].get("significant_peak")))
                     for row, f in sorted(rows.items())) or "-"


# What peak_forces' figures are, for the tables' captions.
PEAK_FORCES_CAPTION = ("Net force: the horizontal force on each row of plates (upstream face less downstream face, from the face "
                       "probes; `sphflume analyze --plate-forces`), its largest sample over the window / its significant peak "
                       "F1/3, the mean crest of the highest third of its waves, one a paddle period (the statistic "
                       "of design loads, which one sample's spike does not move; '-' where the window holds fewer than three "
                       "whole waves).")


def columns(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [[float(v) for v in line.split(",")] for line in f if line.strip()]
    return {name: [r[i] for r in rows] for i, name in enumerate(header)}


def plots(a, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # The gauges stand at the same places in every scene of the study; a breakwater scene
    # also knows the rows.
    spec = read_scene(next((s for s, r in results.items() if r["variant"]), next(iter(results))))
    where, still = places(spec), still_water_level(spec)
    fig, axes = plt.subplots(2, 1, figsize=(11, 7), sharex=True)
    for name, r in results.items():
        g = r["gauges"]
        axes[0].plot(g["time"], g["input"], label=name)
        line, = axes[1].plot(g["time"], g["transmitted"], label=name)
        # The seed's Figures 4 and 5 give only the largest transmitted height: drawn as still
        # water +- half of it, in the variant's colour.
        paper = PAPER_MAX_TRANSMITTED.get(r["variant"])
        if paper:
            for level in (still - paper / 2, still + paper / 2):
                axes[1].axhline(level, color=line.get_color(), ls="--", lw=0.9,
                                label="the paper's largest transmitted H for %s, %.2f m (still water +- H/2)" % (r["variant"], paper)
                                if level > still else None)
    axes[0].set_title("input hydrograph, " + where["input"])
    axes[1].set_title("output hydrograph, " + where["transmitted"])
    for ax in axes:
        ax.set_ylabel("water level (m above the bed)")
        ax.grid(True)
        ax.legend(fontsize=8, loc="lower left")  # the waves arrive late: the left is free
    axes[1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "hydrographs.png"), dpi=110)
    plt.close(fig)

    for name, r in results.items():
        if not r["variant"]:
            continue
        g = r["gauges"]
        t = g["time"]
        k = min(range(len(t)), key=lambda i: abs(t[i] - 22.0))
        fig, axes = plt.subplots(1, 2, figsize=(10, 6), sharey=True)
        csv_rows = ["row,face,z,pressure_Pa"]
        for row, ax in ((1, axes[0]), (2, axes[1])):
            for face, colour in (("up", "tab:blue"), ("down", "tab:orange")):
                prefix = "%s_row%d_%s_z" % (r["variant"], row, face)
                pts = sorted((float(c[len(prefix):]), g[c][k]) for c in g if c.startswith(prefix))
                ax.plot([p / 1000.0 for _, p in pts], [z for z, _ in pts], colour, marker=".",
                        label="upstream face" if face == "up" else "downstream face")
                csv_rows += ["%d,%s,%g,%g" % (row, face, z, p) for z, p in pts]
            ax.set_title("row %d at t = %.2f s" % (row, t[k]))
            ax.set_xlabel("pressure (kPa)")
            ax.grid(True)
            ax.legend()
        axes[0].set_ylabel("z (m above the bed)")
        fig.suptitle("variant %s: pressure over depth on the plate faces" % r["variant"])
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "pressure_%s_t22.png" % r["variant"]), dpi=110)
        plt.close(fig)
        with open(os.path.join(a.out, "pressure_%s_t22.csv" % r["variant"]), "w") as f:
            f.write("\n".join(csv_rows) + "\n")


def quick(a):
    """Each variant in its compact flume at the scene's own dp, Kt from the incident wave in the same run."""
    a.end_time, a.window = 22.0, [14.0, 22.0]
    os.makedirs(a.out, exist_ok=True)
    lines = []
    for v in a.variants:
        scene = "breakwater_%s_quick" % v
        spec = read_scene(scene)
        a.dp, still, where = float(spec["dp"]), still_water_level(spec), places(spec)
        out, wall = run_scene(a, scene, v)
        stats = analyze(a, out, scene, v)
        c, refl = stats["columns"], stats["reflection"]
        transmitted1 = first_harmonic_height({"dir": out}, "transmitted", a.window, paddle_period(spec))
        kt = transmitted1 / refl["incident_height"]
        runup = c["runup_%s_row1" % v]["max"] - still
        lines += ["# Variant %s, quick look (compact flume, dp = %g m, 22 s)" % (v, a.dp), "",
                  "| incident H_I (m) | reflected H_R (m) | Kr | transmitted 2 a1 (m) | Kt = 2 a1/H_I | transmitted H_t (m) "
                  "| max transmitted H (m) | paper (m) | run-up H_P (m) | net force: peak / F1/3 (kN/m) | wall s |",
                  "|---|---|---|---|---|---|---|---|---|---|---|",
                  "| %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %s | %.0f |" % (
                      refl["incident_height"], refl["reflected_height"], refl["coefficient"], transmitted1, kt,
                      c["transmitted"]["mean_height"], c["transmitted"]["max_height"], PAPER_MAX_TRANSMITTED[v], runup,
                      peak_forces(stats), wall), "",
                  "Statistics over t = 14-22 s (two periods). H_I and H_R: the first harmonic's incident and reflected "
                  "heights at gauges mf1-mf3 (%s) by Mansard & Funke; 2 a1: the first harmonic's height at %s, so that "
                  "Kt compares like with like (H_t there is the zero up-crossing mean height, which the harmonics shed "
                  "by the plates raise). Run-up: highest level 2h upstream of the upstream row, "
                  "above %g m. %s The full study (empty flume, A and B at the seed's dp) is `states/flume_report.py` without "
                  "--quick; with several --dp it is the study converged in dp." % (where["mf"], where["transmitted"], still,
                                                                                  PEAK_FORCES_CAPTION), "",
                  "Particles, free surface and plate pressures: `%s/` (particles.pvd opens in ParaView)." % os.path.relpath(out, a.out),
                  ""]
        for t in (14, 16, 18):
            lines.append("![t = %d s](%s/snapshot_velocity_%g.png)" % (t, os.path.relpath(out, a.out), t))
        lines.append("")
        print("flume_report: variant %s: Kt = %.2f (first harmonic: 2 a1 %.2f m transmitted / H_I %.2f m incident; "
              "zero up-crossing H_t %.2f m), run-up %.2f m, %.0f s of wall time" % (
                  v, kt, transmitted1, refl["incident_height"], c["transmitted"]["mean_height"], runup, wall))
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("flume_report: report in", os.path.join(a.out, "report.md"))


def convergence(a, folders):
    """OUT/report.md: the study's quantities against dp (convergence_report's table, verdict and
    plots) over the runs of each dp's folder."""
    table = convergence_report.measure(a, convergence_report.find_runs(folders))
    text = convergence_report.report(a, table)
    convergence_report.plots(table, a.window, os.path.join(a.out, "convergence"))
    links = ["- dp = %s m: [report](%s/report.md)" % (os.path.basename(d)[2:], os.path.basename(d)) for d in folders]
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write(text + "\n![Kt, run-up and plate forces against dp](convergence.png)\n\n"
                "![The level at 'transmitted' behind each variant at every dp, the empty flume dashed](convergence_transmitted.png)\n\nEach dp's own report "
                "(hydrographs, pressure profiles, velocity snapshots):\n\n" + "\n".join(links) + "\n")
    print(text, end="")
    print("flume_report: convergence study in", os.path.join(a.out, "report.md"))


def main():
    try:
        return run_report(parse())
    except convergence_report.AnalysisError as e:
        sys.exit("flume_report: the analysis failed (the runs' files are kept): %s" % e)


def run_report(a):
    if a.quick:
        return quick(a)
    if a.window is None:
        a.window = [max(0.0, a.end_time - 8.0), a.end_time]
    if len(a.dp) == 1:
        a.dp = a.dp[0]
        return study(a)
    folders = []
    for dp in sorted(a.dp, reverse=True):
        at = argparse.Namespace(**vars(a))
        at.dp, at.out = dp, os.path.join(a.out, "dp%g" % dp)
        study(at)
        folders.append(at.out)
    convergence(a, folders)


def study(a):
    """The empty flume and the variants at one dp, in OUT/<scene>/, compared in OUT/report.md."""
    os.makedirs(a.out, exist_ok=True)
    results = {}
    for scene, variant in [("flume_empty", "")] + [("breakwater_" + v, v) for v in a.variants]:
        out, wall = run_or_reuse(a, scene, variant)
        stats = analyze(a, out, scene, variant)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        results[scene] = {"variant": variant, "out": out, "wall": wall, "stats": stats, "summary": summary,
                          "gauges": columns(os.path.join(out, "gauges.csv"))}
    empty = results["flume_empty"]["stats"]["columns"]["transmitted"]["mean_height"]
    spec = read_scene("flume_empty")
    still, where = still_water_level(spec), places(spec)
    lines = ["# Breakwater study: transmission through two rows of plates", "",
             "dp = %g m, %g s simulated, statistics over t = %g-%g s (zero up-crossing, mean crest-to-trough)."
             % (a.dp, a.end_time, a.window[0], a.window[1]), "",
             "| run | particles | backend | wall s | H at L1 (m) | H transmitted (m) | Kt | max transmitted H (m) | paper max (m) "
             "| run-up H_P row 1 (m) | Kr in front | net force: peak / F1/3 (kN/m) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for scene, r in results.items():
        c = r["stats"]["columns"]
        ht = c["transmitted"]["mean_height"]
        kt = ht / empty if (ht and empty) else float("nan")
        runup = c.get("runup_%s_row1" % r["variant"], {}).get("max")
        runup_text = "%.2f" % (runup - still) if runup is not None else "-"
        r["kt"] = kt
        lines.append("| %s | %d | %s | %.0f | %.2f | %.2f | %.2f | %.2f | %s | %s | %.2f | %s |" % (
            scene, r["summary"].get("particles", 0), r["summary"].get("backend", "?"), r["wall"], c["L1"]["mean_height"] or 0,
            ht or 0, kt, c["transmitted"]["max_height"] or 0, PAPER_MAX_TRANSMITTED.get(r["variant"], "-"), runup_text,
            r["stats"]["reflection"]["coefficient"], peak_forces(r["stats"])))
    lines += ["", "Kt = H_t / H_empty: the transmitted height divided by the height at the same gauge in the empty flume "
              "(same dp, same run), so numerical damping along the flume cancels. Run-up H_P: the highest water level 2h "
              "upstream of the upstream row, above still water (%g m). Kr: reflection coefficient from gauges mf1-mf3 "
              "(%s; Mansard & Funke 1980). %s" % (still, where["mf"], PEAK_FORCES_CAPTION), "",
              "![hydrographs](hydrographs.png)", ""]
    plots(a, results)
    for v in a.variants:
        lines += ["## Variant %s" % v, "", "![pressure](pressure_%s_t22.png)" % v, "",
                  "Pressure profiles (CSV): `pressure_%s_t22.csv`. Velocity snapshots near the plates:" % v, ""]
        for t in (14, 16, 18):
            lines.append("![t = %d s](breakwater_%s/snapshot_velocity_%g.png)" % (t, v, t))
        lines.append("")
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    for scene, r in results.items():
        if r["variant"]:
            print("flume_report: variant %s: Kt = %.2f" % (r["variant"], r["kt"]))
    print("flume_report: report in", os.path.join(a.out, "report.md"))


if __name__ == "__main__":
    sys.exit(main())

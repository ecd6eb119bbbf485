#!/usr/bin/python3
"""A copy of a flume scene with a wave gauge every DX metres, for tests/bench/second_harmonic_split.py
(issue 10: the loss per wavelength and the free second harmonic need many gauges along the flume).

  dense_gauges.py SCENE.json OUT.json --from X0 --to X1 [--every 1] [--end-time T]

Keeps the scene's own gauges and adds xNNN.N at X0, X0 + DX, ... X1 (the names the split script
reads). The two scratch scenes of tests/bench/NOTES_WAVES.md:
  dense_gauges.py states/scenes/flume_short.json out/scenes/flume_short_dense.json --from 8 --to 38 --every 0.5 --end-time 30
  dense_gauges.py states/scenes/flume_long.json out/scenes/flume_long_dense.json --from 20 --to 120
"""
import argparse
import json
import os


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scene")
    p.add_argument("out")
    p.add_argument("--from", dest="x0", type=float, required=True)
    p.add_argument("--to", dest="x1", type=float, required=True)
    p.add_argument("--every", type=float, default=1.0)
    p.add_argument("--end-time", type=float)
    a = p.parse_args()
    if a.every <= 0 or a.x1 < a.x0:
        raise SystemExit("dense_gauges: need --every > 0 and --to >= --from")
    with open(a.scene) as f:
        scene = json.load(f)
    lo, hi = scene["domain"]["min"][0], scene["domain"]["max"][0]
    if a.x0 < lo or a.x1 > hi:
        raise SystemExit(f"dense_gauges: gauges {a.x0:g}-{a.x1:g} m lie outside the domain's x {lo:g}-{hi:g} m")
    base = os.path.splitext(os.path.basename(a.out))[0]
    scene["name"] = base
    count = int(round((a.x1 - a.x0) / a.every)) + 1
    for i in range(count):
        x = round(a.x0 + i * a.every, 6)
        scene.setdefault("gauges", []).append({"name": f"x{x:05.1f}", "x": x})
    if a.end_time is not None:
        scene["run"]["end_time"] = a.end_time
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        json.dump(scene, f, indent=2)
    print(f"{a.out}: {count} gauges added, x {a.x0:g}-{a.x1:g} m every {a.every:g} m")


if __name__ == "__main__":
    main()

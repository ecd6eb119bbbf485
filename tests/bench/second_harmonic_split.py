#!/usr/bin/python3
"""The second harmonic along a densely gauged flume, split into its bound and free waves (issue 10).

  second_harmonic_split.py [--sphflume build/core/sphflume] [--from 26] [--to 34] [--xmin 8] [--xmax 30]
                           [--period 4] GAUGES.csv ...

For runs of a flume with a gauge every 0.5 m (gauges named xNN.N, e.g. out/scenes/flume_short_dense.json
in NOTES_WAVES): each gauge's level over the window is fitted with three harmonics of the paddle
frequency; the first harmonic's phase along x gives the numerical wavenumber k1, and the second
harmonic's complex amplitudes are split by least squares into a bound wave at 2 k1 and a free wave
whose wavenumber is scanned (SPH's free 2w wave travels at a wavenumber a few % off linear theory's,
and fitting it at theory's value leaves part of it in the residual). Prints, per run, the bound and
free amplitudes with the free wave's phase, the spread of |a2| and of the zero up-crossing height H
over the gauges (`sphflume analyze`'s mean zero up-crossing height), and H's and 2 a1's loss per
wavelength (least-squares slopes).
"""
import argparse
import csv
import json
import math
import os
import subprocess

import numpy as np

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def read_gauges(path, t0, t1, xmin, xmax):
    with open(path) as f:
        rows = list(csv.reader(f))
    names, data = rows[0], np.array([[float(v) for v in r] for r in rows[1:]])
    t = data[:, 0]
    keep = (t >= t0) & (t < t1)
    cols = [(n, float(n[1:]), j) for j, n in enumerate(names) if n.startswith("x") and xmin <= float(n[1:]) <= xmax]
    if len(cols) < 4:
        raise SystemExit(f"{path}: fewer than four gauges named xNN.N within x {xmin}-{xmax} m")
    return t[keep], [(n, x, data[keep, j]) for n, x, j in cols]


def zero_upcrossing_heights(sphflume, path, t0, t1):
    """Each gauge's mean zero up-crossing height over the window, as the CLI measures it."""
    out = subprocess.run([sphflume, "analyze", path, "--from", "%g" % t0, "--to", "%g" % t1], check=True, capture_output=True,
                         text=True).stdout
    return {name: c["mean_height"] if c["waves"] else math.nan for name, c in json.loads(out)["columns"].items()}


def split(path, a):
    omega = 2 * math.pi / a.period
    t, gauges = read_gauges(path, a.t0, a.t1, a.xmin, a.xmax)
    measured = zero_upcrossing_heights(a.sphflume, path, a.t0, a.t1)
    design = np.column_stack([np.ones_like(t)] + [f(n * omega * t) for n in (1, 2, 3) for f in (np.cos, np.sin)])
    x, c1, c2, heights = [], [], [], []
    for name, xg, level in gauges:
        c, *_ = np.linalg.lstsq(design, level, rcond=None)
        x.append(xg)
        c1.append(c[1] - 1j * c[2])  # eta = Re(C e^{i w t}); a progressive wave has C = a e^{-i k x}
        c2.append(c[3] - 1j * c[4])
        heights.append(measured[name])
    x, c1, c2, heights = map(np.array, (x, c1, c2, heights))
    k1 = -np.polyfit(x, np.unwrap(np.angle(c1)), 1)[0]
    k2_deep = (2 * omega) ** 2 / 9.81  # the free wave's deep-water wavenumber, the middle of the scan
    best = None
    for kf in np.linspace(0.75 * k2_deep, 1.25 * k2_deep, 501):
        m = np.column_stack([np.exp(-2j * k1 * x), np.exp(-1j * kf * x)])
        s, *_ = np.linalg.lstsq(m, c2, rcond=None)
        r = np.linalg.norm(m @ s - c2)
        if best is None or r < best[0]:
            best = (r, kf, s)
    r, kf, s = best
    ok = np.isfinite(heights)
    wavelength = 2 * math.pi / k1

    def loss_per_wavelength(values, xs):
        """'+L +- E %': the least-squares slope of ln values against x per wavelength, with its
        standard error (gauges a metre apart see the same beat, so read E as a lower bound)."""
        p, cov = np.polyfit(xs, np.log(values), 1, cov=True)
        return f"{-100 * p[0] * wavelength:+.2f} +- {100 * math.sqrt(cov[0, 0]) * wavelength:.2f}"

    print(f"{path}: {len(x)} gauges x {x.min():g}-{x.max():g} m, {a.t0:g}-{a.t1:g} s; k1 {k1:.4f} 1/m")
    print(f"  second harmonic: bound {abs(s[0]):.4f} m, free {abs(s[1]):.4f} m (phase {math.degrees(np.angle(s[1])):.0f} deg, "
          f"wavenumber {kf:.3f} 1/m), rms residual {r / math.sqrt(len(x)):.4f} m; |a2| {abs(c2).min():.3f}-{abs(c2).max():.3f} m")
    print(f"  H {heights[ok].mean():.4f} m (min {heights[ok].min():.4f}, max {heights[ok].max():.4f}, std {heights[ok].std():.4f}), "
          f"lost {loss_per_wavelength(heights[ok], x[ok])} % per wavelength; 2 a1 {2 * abs(c1).mean():.4f} m, "
          f"lost {loss_per_wavelength(2 * abs(c1), x)} % per wavelength")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sphflume", default=os.path.join(REPO, "build", "core", "sphflume"))
    p.add_argument("--from", dest="t0", type=float, default=26.0)
    p.add_argument("--to", dest="t1", type=float, default=34.0)
    p.add_argument("--xmin", type=float, default=8.0)
    p.add_argument("--xmax", type=float, default=30.0)
    p.add_argument("--period", type=float, default=4.0)
    p.add_argument("gauges", nargs="+")
    a = p.parse_args()
    for path in a.gauges:
        split(path, a)


if __name__ == "__main__":
    main()

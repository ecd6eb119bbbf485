#pragma once
// The water-level scan of a gauge, shared by the host's GaugeIndex (the CLI and the ParaView
// filters) and the CUDA backend: the kernel-interpolated volume fraction c(z) is evaluated at
// heights zMin, zMin + h/8, ..., zMax. The level is the top of the wet column: where c, having
// first risen to 1/2 (the bed, or water), drops below 1/2 and stays below it for the kernel's
// support 2h. A thinner dry gap does not end the column: fast flow over a dynamic boundary
// rides 1-1.5 dp above the bed, and the scan must read that tongue, not the dry bed under it.
#include <cmath>
#include <limits>

#include "hostdevice.hpp"

namespace sph {

// Heights of the scan: a step of h/8 resolves the level to well under dp (h >= dp).
SPH_HD double levelScanStep(double h) { return h / 8.0; }
// Enough heights to reach zMax (one spare, in case rounding leaves the last just below it).
SPH_HD int levelScanCount(double zMin, double zMax, double h) {
  return zMax > zMin ? int(std::ceil((zMax - zMin) / levelScanStep(h))) + 2 : 1;
}
SPH_HD double levelScanHeight(int k, double zMin, double zMax, double h) {
  const double z = zMin + k * levelScanStep(h);
  return z < zMax ? z : zMax;
}

// Fed c(z) at the scan's heights in order; says when the level is known.
struct LevelScan {
  SPH_HD explicit LevelScan(double h) : bridge(2.0 * h) {}

  double bridge;        // dry gaps thinner than this (the kernel support) stay in the column
  bool inside = false;  // reached the bed or the water yet?
  bool dry = false;     // c below 1/2 since `top`
  double top = 0.0;     // where c last dropped below 1/2: the level, unless wet again within `bridge`
  double prevZ = 0.0, prevC = 0.0;

  // True once the level is decided (then in `level`: NaN when the line met neither bed nor
  // water, zMax when water reaches the top).
  SPH_HD bool feed(double z, double c, double zMax, double& level) {
    if (!inside) {
      inside = c >= 0.5;
    } else if (c < 0.5 && !dry) {
      dry = true;
      top = prevZ + (prevC - 0.5) / (prevC - c) * (z - prevZ);
    } else if (c >= 0.5) {
      dry = false;
    }
    if (dry && z - top >= bridge) {
      level = top;
      return true;
    }
    if (z >= zMax) {
      level = !inside ? std::numeric_limits<double>::quiet_NaN() : dry ? top : zMax;
      return true;
    }
    prevZ = z;
    prevC = c;
    return false;
  }
};

}  // namespace sph

#pragma once
// The water-level scan of a gauge, shared by the host's GaugeIndex and the CUDA backend:
// the kernel-interpolated volume fraction c(z) is evaluated at heights zMin, zMin + h/8, ...,
// zMax, and the level is where c, having first risen to 1/2 (the bed, or water), first drops
// below 1/2 again (see gauges.hpp).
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
  bool inside = false;  // reached the bed or the water yet?
  double prevZ = 0.0, prevC = 0.0;

  // True once the level is decided (then in `level`: NaN when the line met neither bed nor
  // water, zMax when water reaches the top).
  SPH_HD bool feed(double z, double c, double zMax, double& level) {
    if (!inside) {
      inside = c >= 0.5;
    } else if (c < 0.5) {
      level = prevZ + (prevC - 0.5) / (prevC - c) * (z - prevZ);
      return true;
    }
    if (z >= zMax) {
      level = inside ? zMax : std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    prevZ = z;
    prevC = c;
    return false;
  }
};

}  // namespace sph

#pragma once
// The sums a gauge and a probe take over the particles near them, written once for GaugeIndex
// (CPU runs, the filters, other codes' particles) and the CUDA backend's sampling kernels
// (device_sampling.hpp), so the two cannot drift apart.
#include "hostdevice.hpp"

namespace sph {

// Particle j's part of the volume fraction c = sum_j V_j W(|r - r_j|), fluid and solid alike.
SPH_HD double volumeFractionTerm(float volume, float w) { return double(volume) * double(w); }

// A probe's Shepard-normalised pressure, sum P_j V_j W / sum V_j W over fluid particles.
struct ShepardPressure {
  double num = 0.0, den = 0.0;
  SPH_HD void add(float pressure, float volume, float w) {
    const double v = volume;
    num += double(pressure) * v * double(w);
    den += v * double(w);
  }
  // No fluid within 2h: the probe is dry and has no pressure.
  SPH_HD bool dry() const { return !(den > 0.0); }
  SPH_HD double value() const { return num / den; }
};

}  // namespace sph

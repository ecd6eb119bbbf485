#pragma once
// Why a run cannot continue, and the checks that find it, written once for both backends:
// the CPU checks at the start of each step, the GPU in its bin, gather and corrector kernels.
#include <cmath>

#include "hostdevice.hpp"
#include "vec.hpp"

namespace sph {

enum class Fault { None, NotFinite, LeftDomain, DensityOutOfRange };

// A particle's position and velocity: not finite, or a fluid particle outside the domain box
// [lo, hi] (solids may reach beyond it).
template <int D>
SPH_HD Fault stateFault(const Vec<D>& r, const Vec<D>& v, bool fluid, const Vec<D>& lo, const Vec<D>& hi) {
  bool finite = true, inside = true;
  for (int d = 0; d < D; ++d) {
    finite = finite && std::isfinite(r[d]) && std::isfinite(v[d]);
    inside = inside && r[d] >= lo[d] && r[d] <= hi[d];
  }
  if (!finite) return Fault::NotFinite;
  return inside || !fluid ? Fault::None : Fault::LeftDomain;
}

// A density outside [lo, hi], or not a number.
SPH_HD bool densityOutOfRange(float rho, float lo, float hi) { return !(rho >= lo && rho <= hi); }

}  // namespace sph

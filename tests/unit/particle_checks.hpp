#pragma once
// Checks on a particle set that several physics tests share.
#include <algorithm>
#include <cmath>

#include "sphflume/particles.hpp"
#include "sphflume/physics.hpp"

namespace sph {

inline double maxFluidSpeed(const ParticleSet<2>& ps) {
  double m = 0.0;
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] == kParticleFluid) m = std::max(m, std::sqrt(double(dot(ps.vel[i], ps.vel[i]))));
  return m;
}

// Fluid particles outside the tank's inner box [0, L] x [0, inf).
inline long fluidOutsideTank(const ParticleSet<2>& ps, double length) {
  long n = 0;
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] == kParticleFluid && (ps.pos[i][0] <= 0.f || ps.pos[i][0] >= length || ps.pos[i][1] <= 0.f)) ++n;
  return n;
}

}  // namespace sph

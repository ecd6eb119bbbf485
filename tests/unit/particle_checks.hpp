#pragma once
// Checks on a particle set that several physics tests share.
#include <algorithm>
#include <cmath>

#include <stdexcept>

#include "sphflume/particles.hpp"
#include "sphflume/physics.hpp"
#include "sphflume/scene.hpp"

namespace sph {

inline double maxFluidSpeed(const ParticleSet<2>& ps) {
  double m = 0.0;
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] == kParticleFluid) m = std::max(m, std::sqrt(double(dot(ps.vel[i], ps.vel[i]))));
  return m;
}

// The scene's tank (its inner, wetted box is shape.min..max).
inline const Shape& tankOf(const Scene& sc) {
  const auto tank = std::find_if(sc.solids.begin(), sc.solids.end(), [](const Solid& s) { return s.shape.kind == Shape::Kind::Tank; });
  if (tank == sc.solids.end()) throw std::invalid_argument("scene " + sc.name + " has no tank");
  return tank->shape;
}

// Fluid particles outside the inner box of the scene's tank: through its bed or a side wall
// (the tank is open at the top).
inline long fluidOutsideTank(const ParticleSet<2>& ps, const Scene& sc) {
  const Point2 lo = tankOf(sc).min, hi = tankOf(sc).max;
  long n = 0;
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] == kParticleFluid && (ps.pos[i][0] <= lo[0] || ps.pos[i][0] >= hi[0] || ps.pos[i][1] <= lo[1])) ++n;
  return n;
}

}  // namespace sph

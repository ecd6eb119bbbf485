#pragma once
// Checks on a particle set that several physics tests share.
#include <algorithm>
#include <cmath>

#include <stdexcept>

#include <gtest/gtest.h>

#include "sphflume/fluid_audit.hpp"
#include "sphflume/particles.hpp"
#include "sphflume/physics.hpp"
#include "sphflume/scene.hpp"
#include "sphflume/simulation.hpp"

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

// The run's bound on its fluid volume's relative change (fluid_audit.hpp says why).
inline double volumeTolerance(const Simulation& sim) {
  return fluidVolumeBound(sim.scene().physics.gravity, sim.constants().depth, sim.constants().c0);
}

// A run's audit now, with the volume's relative change since the start and its bound.
struct FluidReport {
  FluidAudit audit;
  double volumeChange, volumeBound, time;
};
inline FluidReport fluidReport(Simulation& sim) {
  const FluidAudit a = auditFluid(sim.scene(), sim.freshParticles(), sim.solidDisplacements(), sim.constants().mass);
  return {a, a.volume / sim.initialFluidVolume() - 1.0, volumeTolerance(sim), sim.time()};
}

inline void expectFluidIntact(const FluidReport& r) {
  const FluidAudit& a = r.audit;
  std::printf("fluid audit at t = %.3f s: %ld missing, %ld outside the domain, %ld inside a solid, volume %+.5f (bound %.5f)\n",
              r.time, a.missing, a.outsideDomain, a.insideSolid, r.volumeChange, r.volumeBound);
  EXPECT_EQ(a.missing, 0) << "fluid particles lost by the backend";
  EXPECT_EQ(a.outsideDomain, 0) << "fluid particles beyond the domain";
  EXPECT_EQ(a.insideSolid, 0) << "fluid particles inside a solid, the first at x = " << (a.insideAt.empty() ? NAN : a.insideAt[0][0])
                              << ", z = " << (a.insideAt.empty() ? NAN : a.insideAt[0][1]);
  EXPECT_LE(std::fabs(r.volumeChange), r.volumeBound) << "the fluid volume changed by " << r.volumeChange;
}

}  // namespace sph

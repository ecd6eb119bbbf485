#pragma once
// Checks on a particle set that several physics tests share.
#include <algorithm>
#include <cmath>

#include <stdexcept>

#include <gtest/gtest.h>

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

// What a run must still hold, each count able to go wrong on its own: every fluid particle
// handed back exactly once, none beyond the domain, none inside a solid, and the volume.
struct FluidAudit {
  long missing = 0;        // fluid particles the backend no longer hands back (a lost or duplicated id)
  long outsideDomain = 0;  // fluid particle centres beyond the scene's domain
  long insideSolid = 0;    // fluid particles at least dp/2 deep inside a solid, at the solid's pose now
  double volume = 0.0;     // sum of m / rho over the fluid
};

// Deeper than dp/2 inside the shape in all four lattice directions: past the centres of its
// outer particle layer, not merely pressed into the half spacing in front of it.
inline bool deepInside(const Shape& s, const Point2& p, double dp) {
  const double d = 0.5 * dp;
  return s.contains(p) && s.contains({p[0] + d, p[1]}) && s.contains({p[0] - d, p[1]}) && s.contains({p[0], p[1] + d}) &&
         s.contains({p[0], p[1] - d});
}

// ps: as Simulation::freshParticles() hands them back at time t; mass: of one particle.
inline FluidAudit auditFluid(const Scene& sc, const ParticleSet<2>& ps, double t, double mass) {
  FluidAudit a;
  for (size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] != kParticleFluid) continue;
    const Point2 p{ps.pos[i][0], ps.pos[i][1]};
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
      ++a.missing;
      continue;
    }
    a.volume += mass / double(ps.rho[i]);
    if (p[0] < sc.domainMin[0] || p[0] > sc.domainMax[0] || p[1] < sc.domainMin[1] || p[1] > sc.domainMax[1]) ++a.outsideDomain;
    for (const Solid& s : sc.solids) {
      const Motion* m = s.motion.get();
      const Point2 atRest = m ? Point2{p[0] - (m->x(t) - m->x(0.0)), p[1] - (m->z(t) - m->z(0.0))} : p;
      if (deepInside(s.shape, atRest, sc.dp)) ++a.insideSolid;
    }
  }
  return a;
}

// The bound on the fluid volume's relative change. Mass is constant, so the volume moves only
// with the mean density, and the linearised Tait equation gives drho / rho0 = p / (rho0 c0^2).
// The water starts at its hydrostatic mean pressure rho0 g d / 2; no flow released from rest
// in depth d (or waves in it) holds a mean pressure outside 0 .. 2 rho0 g d (hydrostatic plus
// the stagnation pressure of the free-fall speed sqrt(2 g d)), so the volume stays within
// 2 g d / c0^2 of its start. A leak, a lost particle or a density drift goes past it.
inline double volumeTolerance(const Simulation& sim) {
  const RunConstants& k = sim.constants();
  return 2.0 * sim.scene().physics.gravity * k.depth / (k.c0 * k.c0);
}

// A run's audit now, with the volume's relative change since the start and its bound.
struct FluidReport {
  FluidAudit audit;
  double volumeChange, volumeBound, time;
};
inline FluidReport fluidReport(Simulation& sim) {
  const FluidAudit a = auditFluid(sim.scene(), sim.freshParticles(), sim.time(), sim.constants().mass);
  return {a, a.volume / sim.initialFluidVolume() - 1.0, volumeTolerance(sim), sim.time()};
}

inline void expectFluidIntact(const FluidReport& r) {
  const FluidAudit& a = r.audit;
  std::printf("fluid audit at t = %.3f s: %ld missing, %ld outside the domain, %ld inside a solid, volume %+.5f (bound %.5f)\n",
              r.time, a.missing, a.outsideDomain, a.insideSolid, r.volumeChange, r.volumeBound);
  EXPECT_EQ(a.missing, 0) << "fluid particles lost by the backend";
  EXPECT_EQ(a.outsideDomain, 0) << "fluid particles beyond the domain";
  EXPECT_EQ(a.insideSolid, 0) << "fluid particles inside a solid";
  EXPECT_LE(std::fabs(r.volumeChange), r.volumeBound) << "the fluid volume changed by " << r.volumeChange;
}

}  // namespace sph

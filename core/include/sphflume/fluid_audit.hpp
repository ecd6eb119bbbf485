#pragma once
// What a run must still hold, each count able to go wrong on its own: every fluid particle
// handed back exactly once, none beyond the domain, none inside a solid (a leak through a wall
// or a plate), and the fluid volume. The CLI takes it at the end of every run; the physics
// tests end with it (tests/unit/particle_checks.hpp).
#include <map>
#include <string>
#include <vector>

#include "particles.hpp"
#include "scene.hpp"

namespace sph {

struct FluidAudit {
  long missing = 0;        // fluid particles the backend no longer hands back (a lost or duplicated id)
  long outsideDomain = 0;  // fluid particle centres beyond the scene's domain
  long insideSolid = 0;    // fluid particles at least dp/2 deep inside a solid, at the solid's pose now
  double volume = 0.0;     // sum of m / rho over the fluid
  // Where a leak is: the count per solid's name and the first few positions, so a user (or a
  // developer reading a GPU run's summary) can find the plate or wall it went through.
  std::map<std::string, long> insideBySolid;
  std::vector<Point2> insideAt;
  static constexpr size_t kInsidePositionsKept = 8;
};

// Deeper than dp/2 inside the shape in all four lattice directions: past the centres of its
// outer particle layer, not merely pressed into the half spacing in front of it.
bool deepInside(const Shape& s, const Point2& p, double dp);

// ps: as Simulation::freshParticles() hands them back (a particle it lost has NaN coordinates);
// displacement: each solid's from its pose at rest then (Simulation::solidDisplacements());
// mass: of one particle.
FluidAudit auditFluid(const Scene& sc, const ParticleSet<2>& ps, const std::vector<Point2>& displacement, double mass);

// The bound on the fluid volume's relative change. Mass is constant, so the volume moves only
// with the mean density, and the linearised Tait equation gives drho / rho0 = p / (rho0 c0^2).
// The water starts at its hydrostatic mean pressure rho0 g d / 2; no flow released from rest
// in depth d (or waves in it) holds a mean pressure outside 0 .. 2 rho0 g d (hydrostatic plus
// the stagnation pressure of the free-fall speed sqrt(2 g d)), so the volume stays within
// 2 g d / c0^2 of its start. A leak, a lost particle or a density drift goes past it.
inline double fluidVolumeBound(double gravity, double depth, double c0) { return 2.0 * gravity * depth / (c0 * c0); }

}  // namespace sph

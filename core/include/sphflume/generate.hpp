#pragma once
// Scene -> particles on one dp lattice: fluid where a fluid region is and no solid is,
// boundary particles filling every solid, densities from the hydrostatic profile.
#include "particles.hpp"
#include "scene.hpp"

namespace sph {

// Constants of a run that follow from the scene and its particles.
struct RunConstants {
  double h, c0, B, mass;
  double depth;  // deepest still-water column, the d of c0 = coefficient * sqrt(g d)
};

struct GeneratedScene {
  ParticleSet<2> particles;
  RunConstants constants;
};

// Throws SceneError when the scene yields no fluid particle.
GeneratedScene generateParticles(const Scene& scene);

}  // namespace sph

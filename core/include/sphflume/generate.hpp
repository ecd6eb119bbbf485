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

// What a scene will need, counted from its shapes' areas before any particle is made (an upper
// bound: overlapping shapes count twice), and the memory that takes.
struct SizeEstimate {
  double particles;   // fluid regions and solids, area / dp^2
  double latticeNodes;  // nodes of the lattice the generator scans (the bounding box of everything)
  double hostBytes, deviceBytes;
};
SizeEstimate estimateSize(const Scene& scene);
constexpr double kHostBytesPerParticle = 200.0;    // generation + the CPU backend's arrays and neighbour lists
constexpr double kDeviceBytesPerParticle = 118.0;  // the CUDA backend (94-105 B measured, tests/bench/NOTES_GPU.md, + 8 B posLow)

// Throws SceneError when the scene yields no fluid particle, or when it would need more
// memory than this machine has (checked before any allocation; the message gives a dp that fits).
GeneratedScene generateParticles(const Scene& scene);

}  // namespace sph

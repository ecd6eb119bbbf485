// A short GPU run of a small scene for compute-sanitizer (memcheck, racecheck, initcheck):
//   sphflume_gpu_sanitize [SCENES_DIR] [steps]
// Exits 0 after the steps, 3 when no usable GPU is present.
#include <cstdio>
#include <string>

#include "sphflume/cuda_backend.hpp"
#include "sphflume/simulation.hpp"

int main(int argc, char** argv) {
  std::string why;
  if (!sph::cudaUsable(why)) {
    std::fprintf(stderr, "no usable GPU: %s\n", why.c_str());
    return 3;
  }
  const std::string dir = argc > 1 ? argv[1] : SPHFLUME_SCENES;
  const int steps = argc > 2 ? std::stoi(argv[2]) : 20;
  // The dam break at dp = 0.02: ~600 particles, fluid and moving-free walls; cubic spline
  // and delta-SPH off in a second run cover the other kernel instantiations. Gauges and
  // probes are sampled after every step, so their kernels are checked too.
  for (const char* kernel : {"wendland", "cubic"}) {
    const sph::Scene sc = sph::readScene(dir + "/dam_break.json", {sph::parseOverride("dp=0.02"), sph::parseOverride(std::string("physics.kernel=") + kernel), sph::parseOverride("run.gauge_interval=0.0001"),
                                                                   sph::parseOverride(std::string("physics.delta_sph.enabled=") + (kernel[0] == 'c' ? "false" : "true"))});
    sph::Simulation sim(sc, sph::BackendChoice{"cuda", 0});
    for (int s = 0; s < steps; ++s) sim.advanceTo(sim.time() + 1e-4);
    const auto& ps = sim.particles();
    std::printf("%s: %zu particles, %ld steps, t = %.4f s, particle 0 at (%.4f, %.4f), %.0f pairs\n", kernel, ps.size(), sim.steps(),
                sim.time(), ps.pos[0][0], ps.pos[0][1], sim.interactionsPerStep());
  }
  return 0;
}

// A short GPU run of a small scene for compute-sanitizer (memcheck, racecheck, initcheck):
//   sphflume_gpu_sanitize [SCENES_DIR] [steps]
// Exits 0 after the steps, 3 when no usable GPU is present.
#include <cstdio>
#include <string>
#include <vector>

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
  // and delta-SPH off in a second run, mDBC walls with the laminar viscosity in a third cover
  // the other kernel instantiations. Gauges and probes are sampled after every step, so their
  // kernels are checked too.
  const std::vector<std::vector<std::string>> variants = {
      {"physics.kernel=wendland", "physics.delta_sph.enabled=true"},
      {"physics.kernel=cubic", "physics.delta_sph.enabled=false"},
      {"physics.kernel=wendland", "physics.boundary=mdbc", "physics.viscosity=laminar", "physics.nu=1e-6"}};
  for (const auto& variant : variants) {
    std::vector<sph::Override> sets = {sph::parseOverride("dp=0.02"), sph::parseOverride("run.gauge_interval=0.0001")};
    for (const auto& v : variant) sets.push_back(sph::parseOverride(v));
    const sph::Scene sc = sph::readScene(dir + "/dam_break.json", sets);
    sph::Simulation sim(sc, sph::BackendChoice{"cuda", 0});
    for (int s = 0; s < steps; ++s) sim.advanceTo(sim.time() + 1e-4);
    const auto& ps = sim.particles();
    std::printf("%s: %zu particles, %ld steps, t = %.4f s, particle 0 at (%.4f, %.4f), %.0f pairs\n", variant.back().c_str(), ps.size(),
                sim.steps(), sim.time(), ps.pos[0][0], ps.pos[0][1], sim.interactionsPerStep());
  }
  return 0;
}

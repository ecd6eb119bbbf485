// CPU speed benchmark (not a test): particle-steps per second, VALIDATION §6.
// Particles counted: fluid and boundary. 2-D, float32, Wendland, h = sqrt(2) dp,
// delta-SPH (Fourtakas), artificial viscosity, predictor-corrector (two force evaluations
// per step): the settings of the DualSPHysics reference figure in the notes.
//   bench_cpu SCENES_DIR [steps]   prints one table row per case
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "sphflume/simulation.hpp"

namespace {

struct Case {
  const char* scene;
  double dp;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_cpu SCENES_DIR [steps]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const long steps = argc > 2 ? std::stol(argv[2]) : 40;
  // dp chosen for about 50 k, 200 k and 800 k particles in each scene.
  const Case cases[] = {{"still_tank", 0.0045},  {"still_tank", 0.00225}, {"still_tank", 0.001125},
                        {"dam_break", 0.004},    {"dam_break", 0.002},    {"dam_break", 0.001}};
  std::printf("| scene | particles | threads | steps | wall s | particle-steps/s | interactions/s |\n|---|---|---|---|---|---|---|\n");
  for (const Case& c : cases) {
    for (int threads : {1, 2}) {
      const sph::Scene sc = sph::readScene(dir + "/" + c.scene + ".json",
                                           {sph::parseOverride("dp=" + std::to_string(c.dp)),
                                            sph::parseOverride("physics.h_over_dp=1.4142135623730951"),
                                            sph::parseOverride("run.end_time=100"), sph::parseOverride("run.gauge_interval=100"),
                                            sph::parseOverride("run.output_interval=100")});
      sph::Simulation sim(sc, sph::BackendChoice{"cpu", threads});
      sim.advanceSteps(2);  // warm-up: first touches of memory, first sort
      const double wall0 = sim.wallSeconds();
      const long steps0 = sim.steps();
      sim.advanceSteps(steps);
      const double wall = sim.wallSeconds() - wall0;
      const double n = double(sim.particleCount()) * double(sim.steps() - steps0);
      std::printf("| %s | %zu | %d | %ld | %.2f | %.3g | %.3g |\n", c.scene, sim.particleCount(), threads, sim.steps() - steps0, wall,
                  n / wall, 2.0 * sim.interactionsPerStep() * double(sim.steps() - steps0) / wall);
      std::fflush(stdout);
    }
  }
  return 0;
}

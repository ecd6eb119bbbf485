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
  double fluidArea;  // m^2 of water in the scene, to pick dp for a particle count
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_cpu SCENES_DIR [steps]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const long steps = argc > 2 ? std::stol(argv[2]) : 40;
  const Case cases[] = {{"still_tank", 0.5}, {"dam_break", 0.125}};
  const double targets[] = {50e3, 200e3, 800e3};  // fluid particles
  std::printf("| scene | particles | threads | steps | wall s | particle-steps/s | interactions/s |\n|---|---|---|---|---|---|---|\n");
  for (const Case& c : cases) {
    for (double target : targets) {
      const double dp = std::sqrt(c.fluidArea / target);
      for (int threads : {1, 2}) {
        const sph::Scene sc = sph::readScene(
            dir + "/" + c.scene + ".json",
            {sph::parseOverride("dp=" + std::to_string(dp)), sph::parseOverride("physics.h_over_dp=1.4142135623730951"),
             sph::parseOverride("run.end_time=100"), sph::parseOverride("run.gauge_interval=100"),
             sph::parseOverride("run.output_interval=100")});
        sph::Simulation sim(sc, sph::BackendChoice{"cpu", threads});
        sim.advanceSteps(2);  // warm-up: first touches of memory, first sort
        const double wall0 = sim.wallSeconds();
        const long steps0 = sim.steps();
        sim.advanceSteps(steps);
        const double wall = sim.wallSeconds() - wall0;
        const double done = double(sim.steps() - steps0);
        std::printf("| %s | %zu | %d | %.0f | %.2f | %.3g | %.3g |\n", c.scene, sim.particleCount(), threads, done, wall,
                    double(sim.particleCount()) * done / wall, 2.0 * sim.interactionsPerStep() * done / wall);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

// CPU speed benchmark (not a test): particle-steps per second, VALIDATION §6.
// Particles counted: fluid and boundary. 2-D, float32, Wendland, h = sqrt(2) dp,
// delta-SPH (Fourtakas), artificial viscosity, predictor-corrector (two force evaluations
// per step): the settings of the DualSPHysics reference figure in the notes.
//   bench_cpu SCENES_DIR [steps] [--from RUN_DIR ...]   prints one table row per case
// --from RUN_DIR times only each run's checkpoint (`sphflume run --checkpoint-every`) instead:
// a developed flow in its own scene and settings, which the lattices at rest are not.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "sphflume/checkpoint.hpp"
#include "sphflume/resume.hpp"
#include "sphflume/simulation.hpp"

namespace {

struct Case {
  const char* scene;
  double fluidArea;  // m^2 of water in the scene, to pick dp for a particle count
};

// Times `steps` steps after two of warm-up (first touches of memory, first sort); prints the row.
void benchRow(sph::Simulation& sim, const std::string& label, int threads, long steps) {
  sim.advanceSteps(2);
  const double wall0 = sim.wallSeconds();
  const long steps0 = sim.steps();
  sim.advanceSteps(steps);
  const double wall = sim.wallSeconds() - wall0;
  const double done = double(sim.steps() - steps0);
  std::printf("| %s | %zu | %d | %.0f | %.2f | %.3g | %.3g |\n", label.c_str(), sim.particleCount(), threads, done, wall,
              double(sim.particleCount()) * done / wall, 2.0 * sim.interactionsPerStep() * done / wall);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_cpu SCENES_DIR [steps] [--from RUN_DIR ...]\n");
    return 2;
  }
  const std::string dir = argv[1];
  long steps = 40;
  std::vector<std::string> runDirs;
  for (int a = 2; a < argc; ++a) {
    if (std::string(argv[a]) == "--from" && a + 1 < argc) runDirs.push_back(argv[++a]);
    else {
      char* end = nullptr;
      steps = std::strtol(argv[a], &end, 10);
      if (*end != '\0' || steps < 1) {
        std::fprintf(stderr, "bench_cpu: '%s' is not a step count (a whole number >= 1) nor --from RUN_DIR\n", argv[a]);
        return 2;
      }
    }
  }
  std::printf("| scene | particles | threads | steps | wall s | particle-steps/s | interactions/s |\n|---|---|---|---|---|---|---|\n");
  for (const std::string& runDir : runDirs) {
    try {
      const sph::Checkpoint c = sph::readCheckpoint(runDir + "/checkpoint");
      const sph::Scene sc = sph::checkpointScene(c, {sph::parseOverride("run.end_time=1e6")});
      for (int threads : {1, 2}) {
        const auto sim = sph::resumeSimulation(c, sc, sph::BackendChoice{"cpu", threads});
        char label[256];
        std::snprintf(label, sizeof label, "%s (%s) from its checkpoint at t=%.2f s", sc.name.c_str(), runDir.c_str(), sim->time());
        benchRow(*sim, label, threads, steps);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_cpu: %s: %s\n", runDir.c_str(), e.what());
      return 2;
    }
  }
  if (!runDirs.empty()) return 0;
  const Case cases[] = {{"still_tank", 0.5}, {"dam_break", 0.125}};
  const double targets[] = {50e3, 200e3, 800e3};  // fluid particles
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
        benchRow(sim, c.scene, threads, steps);
      }
    }
  }
  return 0;
}

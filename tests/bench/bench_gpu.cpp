// GPU speed benchmark (not a test), VALIDATION §6: particle-steps per second counting fluid
// and boundary particles, full predictor-corrector steps (neighbour search, two force
// evaluations, dt reduction, integration, the host's dt logic), 2-D, float32, Wendland,
// h = sqrt(2) dp, delta-SPH (Fourtakas), artificial viscosity: the settings of the
// DualSPHysics figures in NOTES_GPU.md.
//   bench_gpu SCENES_DIR [million particles ...] [--from RUN_DIR ...]   (default 0.25 1 4 16)
// Prints one markdown row per case: the timed run (no phase timing), then the phase split
// from a second, event-timed run of the same particles. --from RUN_DIR adds a row for each
// run's checkpoint (`sphflume run --checkpoint-every`): a developed flow in its own scene and
// settings, which the lattices at rest of the other rows are not.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cuda_profile.hpp"
#include "sphflume/checkpoint.hpp"
#include "sphflume/cuda_backend.hpp"
#include "sphflume/resume.hpp"
#include "sphflume/simulation.hpp"

namespace {

struct SceneInfo {
  const char* name;
  double fluidArea;  // m^2, to pick dp for a particle count
  double startTime;  // simulated first (untimed), so that the flow is under way
};

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Advances by about n steps; returns the steps taken.
long advanceSteps(sph::Simulation& sim, long n, double dtGuess) {
  const long s0 = sim.steps();
  while (sim.steps() - s0 < n) sim.advanceTo(sim.time() + dtGuess * double(n - (sim.steps() - s0)));
  return sim.steps() - s0;
}

// The CUDA tuning to time, from the environment, so that bench_gpu_device.sh compares
// variants on one machine: SPHFLUME_CUDA_SORT_EVERY_STEP=1, SPHFLUME_CUDA_SORT_MARGIN=0.1,
// SPHFLUME_CUDA_NEIGHBOUR_BUFFER=32 or 64 (the force kernels' buffer; default from h/dp).
sph::CudaOptions cudaOptionsFromEnvironment() {
  sph::CudaOptions o;
  if (const char* every = std::getenv("SPHFLUME_CUDA_SORT_EVERY_STEP")) o.sortEveryStep = std::string(every) == "1";
  if (const char* margin = std::getenv("SPHFLUME_CUDA_SORT_MARGIN")) o.sortMargin = float(std::atof(margin));
  if (const char* buffer = std::getenv("SPHFLUME_CUDA_NEIGHBOUR_BUFFER")) o.neighbourBuffer = std::atoi(buffer);
  return o;
}

// Times about 3e8 particle-steps (60-1000 steps) from startTime on, then the phase split;
// prints the row.
void benchRow(sph::Simulation& sim, const char* label, double setup, double startTime) {
  const double n = double(sim.particleCount());
  const long want = std::max(60L, std::min(1000L, long(3e8 / n)));
  // Warm-up: module load, first sort, allocation of CUB's scratch; and a dt estimate.
  if (startTime > 0) sim.advanceTo(startTime);
  const double tw = sim.time();
  const long warm = advanceSteps(sim, 10, 0.2 * sim.constants().h / sim.constants().c0);
  const double dtGuess = (sim.time() - tw) / double(warm);
  const double w0 = now();
  const long steps = advanceSteps(sim, want, dtGuess);
  const double wall = now() - w0;
  const double pairs = sim.interactionsPerStep();
  // Phase split: the same run continued with event timing on (adds a sync per step).
  auto& backend = const_cast<sph::Backend<2>&>(sim.backend());
  backend.setPhaseTiming(true);
  advanceSteps(sim, std::max(20L, want / 3), dtGuess);
  sph::PhaseTimes ph;
  backend.phaseTimes(ph);
  backend.setPhaseTiming(false);
  const double per = 1000.0 / double(ph.steps);  // ms -> us per step
  const double gpuSum = ph.sortMs + ph.eval1Ms + ph.predictMs + ph.eval2Ms;
  std::printf("| %s | %.0f | %zu | %ld | %.3f | %.3g | %.3g | %.1f | %.1f | %.0f us | %.2f | %.0f us | %.0f us | %.0f us | %.0f us | %.1f |\n",
              label, n, sim.fluidCount(), steps, wall, n * double(steps) / wall, 2.0 * pairs * double(steps) / wall, pairs / n,
              double(sph::cudaDeviceBytes(sim.backend())) / n, ph.sortMs * per, double(ph.sorts) / double(ph.steps), ph.eval1Ms * per, ph.predictMs * per,
              ph.eval2Ms * per, (ph.stepWallMs - gpuSum) * per, setup);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_gpu SCENES_DIR [million particles ...] [--from RUN_DIR ...]\n");
    return 2;
  }
  std::string why;
  if (!sph::cudaUsable(why)) {
    std::fprintf(stderr, "bench_gpu: no usable GPU: %s\n", why.c_str());
    return 3;
  }
  const std::string dir = argv[1];
  std::vector<double> millions;
  std::vector<std::string> runDirs;
  for (int a = 2; a < argc; ++a) {
    if (std::string(argv[a]) == "--from" && a + 1 < argc) runDirs.push_back(argv[++a]);
    else {
      char* end = nullptr;
      const double m = std::strtod(argv[a], &end);
      if (*end != '\0' || !(m > 0)) {
        std::fprintf(stderr, "bench_gpu: '%s' is not a particle count in millions (> 0) nor --from RUN_DIR\n", argv[a]);
        return 2;
      }
      millions.push_back(m);
    }
  }
  if (millions.empty() && runDirs.empty()) millions = {0.25, 1, 4, 16};
  const SceneInfo scenes[] = {{"still_tank", 0.5, 0.0}, {"dam_break", 0.125, 0.0}, {"dam_break", 0.125, 0.15}};

  std::printf("GPU: %s\n\n", why.c_str());
  std::printf(
      "| scene | particles | fluid | steps | wall s | particle-steps/s | interactions/s | pairs/particle | device B/particle | "
      "sort | sorts/step | eval1+dt | predict | eval2+corr | host gap | setup s |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const SceneInfo& si : scenes) {
    for (double m : millions) {
      // The surge of the dam break at t = 0.15 s (front near x = 0.6 m): where particles move
      // fastest and the sort is needed most often; at 0.25 M particles only (it costs ~30k steps).
      if (si.startTime > 0 && m > 0.3) continue;
      const double dp = std::sqrt(si.fluidArea / (m * 1e6));
      char dpText[64];
      std::snprintf(dpText, sizeof dpText, "dp=%.9g", dp);
      const double t0 = now();
      const sph::Scene sc = sph::readScene(dir + "/" + si.name + ".json",
                                           {sph::parseOverride(dpText), sph::parseOverride("physics.kernel=wendland"),
                                            sph::parseOverride("physics.h_over_dp=1.4142135623730951"),
                                            sph::parseOverride("physics.delta_sph.enabled=true"), sph::parseOverride("run.end_time=100"),
                                            sph::parseOverride("run.gauge_interval=100"), sph::parseOverride("run.output_interval=100")});
      sph::Simulation sim(sc, sph::BackendChoice{"cuda", 0, cudaOptionsFromEnvironment()});
      const double setup = now() - t0;
      char label[64];
      std::snprintf(label, sizeof label, si.startTime > 0 ? "%s from t=%.2f s" : "%s", si.name, si.startTime);
      benchRow(sim, label, setup, si.startTime);
      std::fflush(stdout);
    }
  }
  for (const std::string& runDir : runDirs) {
    try {
      const double t0 = now();
      const sph::Checkpoint c = sph::readCheckpoint(runDir + "/checkpoint");
      const sph::Scene sc = sph::checkpointScene(c, {sph::parseOverride("run.end_time=1e6")});
      const auto sim = sph::resumeSimulation(c, sc, sph::BackendChoice{"cuda", 0, cudaOptionsFromEnvironment()});
      char label[256];
      std::snprintf(label, sizeof label, "%s (%s) from its checkpoint at t=%.2f s", sc.name.c_str(), runDir.c_str(), sim->time());
      benchRow(*sim, label, now() - t0, 0.0);
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_gpu: %s: %s\n", runDir.c_str(), e.what());
      return 2;
    }
  }
  return 0;
}

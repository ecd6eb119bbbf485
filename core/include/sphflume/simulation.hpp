#pragma once
// A run of one scene: generation, the time loop with its variable time step, prescribed
// motion, gauge sampling and the instability checks. The backend does the particle work.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "absorbing_piston.hpp"
#include "backend.hpp"
#include "generate.hpp"
#include "run_state.hpp"
#include "sample_table.hpp"
#include "scene.hpp"

namespace sph {

// The run cannot go on; what() names the cause, the particle, the time and what to change.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Progress {
  double simTime, endTime, wallSeconds;
  long steps;
};

struct BackendChoice {
  std::string request = "auto";  // cpu | cuda | auto
  int threads = 0;               // CPU threads; 0 = all
  CudaOptions cuda;              // the CUDA backend's tuning
};

// Where a run's time went (sphflume run --profile): the backend's phases and the simulation's
// own damping and sampling (wall seconds).
struct RunProfile {
  PhaseTimes phases;
  double dampingSeconds = 0.0;  // timed only while profiling
  double samplingSeconds = 0.0;
};

class Simulation {
 public:
  Simulation(const Scene& scene, const BackendChoice& choice);

  const Scene& scene() const { return scene_; }
  const RunConstants& constants() const { return constants_; }
  const Backend<2>& backend() const { return *backend_; }
  const std::string& backendReason() const { return backendReason_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  double lastTimeStep() const { return lastDt_; }
  double wallSeconds() const { return wall_; }
  double interactionsPerStep() const { return steps_ > 0 ? backend_->lastInteractions() : 0.0; }
  // Wall seconds spent sampling gauges and probes (included in wallSeconds()).
  double sampleSeconds() const { return sampleWall_; }
  size_t particleCount() const { return particles_.size(); }
  // Phase timing from now on (clears the sums); profile() is false while it is off.
  void setProfiling(bool on);
  bool profile(RunProfile& out) const;
  size_t fluidCount() const { return fluidCount_; }

  // Advances to time t (landing on it exactly), sampling gauges on the way; afterStep runs
  // after every step (e.g. to write a checkpoint, which does not change the run). Throws
  // RunError when the run goes unstable; the samples taken so far stay available.
  void advanceTo(double t, const std::function<void(const Progress&)>& progress = {},
                 const std::function<void()>& afterStep = {});
  // Advances by n time steps (fewer if the scene's end time comes first): for benchmarks.
  void advanceSteps(long n);

  // The state to continue from (run_state.hpp), and continuing from one taken of a run of
  // this scene: throws CheckpointError when its particles or samples are not this scene's.
  // (simulation_state.cpp)
  RunState state();
  void restore(const RunState& state);

  // The particles at the current time, in generation order.
  const ParticleSet<2>& particles();
  const SampleTable& samples() const { return samples_; }
  // Where the samples are taken (the scene's gauges and probes, and the level scan's range).
  const SamplePoints& samplePoints() const { return samplePoints_; }
  // Fluid volume now, sum of m / rho over the fluid particles (m^2 in 2-D: m^3 per metre of
  // flume width). Particle mass is constant, so this, not the mass, shows a leak or a drift.
  double fluidVolume();
  double initialFluidVolume() const { return initialVolume_; }
  // The backend's particles downloaded into a copy whose positions start as NaN: a particle
  // the backend lost (or holds twice, so that another is lost) stays NaN. For checks.
  ParticleSet<2> freshParticles();
  // Pressure from the equation of state for each particle of particles().
  std::vector<float> pressures();
  // Each solid's displacement from its pose at rest now (the prescribed motion, plus an
  // absorbing piston's correction), indexed like scene().solids.
  std::vector<Point2> solidDisplacements() const;
  // The absorbing piston's controller, or null when the scene has none.
  const PistonAbsorber* absorber() const { return absorber_ ? &*absorber_ : nullptr; }

 private:
  void step(double target);  // one time step, landing on target or the next gauge sample
  void sample();
  void setUpAbsorber();
  void guardPistonStroke() const;
  std::vector<PartMotion<2>> motionBetween(double t0, double t1) const;
  [[noreturn]] void fail(const StepMaxima& m);
  std::string raiseSoundSpeed() const;

  Scene scene_;
  RunConstants constants_;
  ParticleSet<2> particles_;
  bool particlesCurrent_ = true;
  size_t fluidCount_ = 0;
  BackendConfig<2> config_;
  std::unique_ptr<Backend<2>> backend_;
  std::string backendReason_;
  SamplePoints samplePoints_;
  double time_ = 0.0, lastDt_ = 0.0, wall_ = 0.0, sampleWall_ = 0.0, nextSample_ = 0.0, initialVolume_ = 0.0;
  // The last progress report, across advanceTo calls: a caller that advances in chunks shorter
  // than the report interval (a frame at a time) still gets a report every second.
  std::chrono::steady_clock::time_point lastReport_{};
  bool profiling_ = false;
  double dampWall_ = 0.0, sampleWallAtProfileStart_ = 0.0;
  long steps_ = 0;
  SampleTable samples_;
  std::optional<PistonAbsorber> absorber_;
  size_t absorberSolid_ = 0;  // index in scene_.solids
};

// The backend configuration of a scene: physics constants, kernel, grid over the domain and
// every particle, the fault limits. Every backend of a run gets exactly this.
BackendConfig<2> backendConfig(const Scene& scene, const RunConstants& constants, const ParticleSet<2>& particles);

// The backend factory: "cpu", "cuda" or "auto" (CUDA when a usable GPU is present).
// reason says which one was picked and why.
std::unique_ptr<Backend<2>> makeBackend(const BackendChoice& choice, const BackendConfig<2>& config, std::string& reason);

// The time step the first evaluation's maxima allow: the CFL, force and viscous limits, and
// no particle moving more than the neighbour skin (a laminar run adds its diffusion limit).
double courantTimeStep(const StepMaxima& m, double h, double c0, double cfl);

}  // namespace sph

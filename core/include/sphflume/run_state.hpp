#pragma once
// A run's state between two time steps: what a checkpoint keeps so that the run goes on
// exactly as if it had never stopped (checkpoint.hpp writes and reads it).
#include <stdexcept>
#include <vector>

#include "absorbing_piston.hpp"
#include "backend.hpp"
#include "sample_table.hpp"

namespace sph {

// A checkpoint that cannot be used (unreadable, damaged, of another format, or not of this
// scene); what() names the file and the problem.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunState {
  double time = 0.0;
  double lastDt = 0.0;      // the step that reached time (the next one is computed from the state)
  long steps = 0;
  double nextSample = 0.0;  // the next gauge sample time, which the steps land on
  double wallSeconds = 0.0, sampleSeconds = 0.0;  // accumulated, for summary.json
  SampleTable samples;
  // The particles in the backend's storage order (its cell order): the CPU backend's cell
  // sort is stable, so the next step's neighbour sums run in the order this one left.
  OrderedParticles<2> particles;
  AbsorberState absorber;  // the absorbing piston's controller (unused without one)
};

}  // namespace sph

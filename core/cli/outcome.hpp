#pragma once
// sphflume's exit codes, and the one place that maps what stopped a run to its code, its
// summary.json status and its message.
#include <exception>
#include <stdexcept>
#include <string>

#include "sphflume/scene.hpp"

namespace sph::cli {

enum Exit {
  kOk = 0,
  kUsage = 2,          // bad command line or scene
  kBackend = 3,        // the backend cannot start (no GPU, no CUDA in this build)
  kUnstable = 4,       // the run went unstable
  kOutput = 5,         // a result file cannot be written
  kInterrupted = 6,    // SIGINT or SIGTERM
  kOutOfMemory = 7,    // host or device memory ran out
  kBackendFailed = 8,  // the backend failed during the run (a CUDA error)
  kInternal = 9,       // a bug in sphflume (a logic error): please report it
};

// SIGINT/SIGTERM seen at a progress report.
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Outcome {
  int code;
  std::string status;   // summary.json's "status"
  std::string message;  // what happened and what to do
};

// What an exception thrown while the simulation was being built (particles, backend start)
// means; SceneError is the caller's (exit 2 before any output).
Outcome setupFailure(const std::exception_ptr& error, const Scene& scene);
// What an exception thrown by the time loop, the frames or the backend during the run means.
Outcome runFailure(const std::exception_ptr& error, const Scene& scene);

}  // namespace sph::cli

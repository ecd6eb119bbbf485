#pragma once
// Failures of a run that are not the scene's fault. Each has its own exit code and summary
// status in the command line (core/cli/outcome.hpp), so a script can tell them apart.
#include <stdexcept>

namespace sph {

// The backend failed during the run (a CUDA call returned an error, the device was lost) or
// cannot do what the scene asks of it.
struct BackendError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Device memory ran out; what() says how much was asked for and how much was free.
struct OutOfDeviceMemory : BackendError {
  using BackendError::BackendError;
};

// A result file (frame, collection, samples, summary) could not be written.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace sph

#pragma once
// A test hook: SPHFLUME_INJECT_FAULT=<kind> makes a run throw that kind of failure at its first
// progress report (one a second) past kInjectAfter of simulated time, so that samples exist
// however slow the machine (at the first report alone, a loaded 2-core machine had none yet), and
// tests/cli/test_cli.sh reaches every exit path without a broken GPU, a full disk or a bug.
// Unset, it costs one getenv a second.
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>

#include "sphflume/run_errors.hpp"

namespace sph::cli {

constexpr double kInjectAfter = 0.02;  // s: four samples of dam_break.json (gauge interval 0.005 s)

inline void injectFaultForTests(double simTime) {
  const char* kind = std::getenv("SPHFLUME_INJECT_FAULT");
  if (!kind || simTime < kInjectAfter) return;
  const std::string k = kind;
  if (k == "backend") throw BackendError("injected: CUDA backend: cudaMemcpyAsync failed (cudaErrorLaunchFailure: unspecified launch failure)");
  if (k == "device_memory") throw OutOfDeviceMemory("injected: CUDA backend: out of device memory for 1000 particles (asked for 1 MiB more)");
  if (k == "host_memory") throw std::bad_alloc();
  if (k == "logic") throw std::logic_error("injected logic error");
  if (k == "output") throw OutputError("injected: cannot write frame 'frames/particles_00001.vtk'");
  throw std::logic_error("SPHFLUME_INJECT_FAULT='" + k + "' is not one of backend, device_memory, host_memory, logic, output");
}

}  // namespace sph::cli

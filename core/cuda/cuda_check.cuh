#pragma once
// Every CUDA runtime call goes through SPH_CUDA_CHECK: a failure becomes a BackendError
// (OutOfDeviceMemory when the allocation failed) that names the call, the file and line, and the
// runtime's own message.
#include <cuda_runtime.h>

#include <stdexcept>
#include <string>

#include "sphflume/run_errors.hpp"

namespace sph::cuda {

[[noreturn]] inline void throwCudaError(cudaError_t e, const char* what, const char* file, int line) {
  std::string msg = "CUDA backend: " + std::string(what) + " failed (" + cudaGetErrorName(e) + ": " + cudaGetErrorString(e) + ") at " +
                    file + ":" + std::to_string(line);
  if (e == cudaErrorMemoryAllocation) msg += ". The GPU has too little free memory for this scene: use a coarser dp or --backend cpu";
  if (e == cudaErrorInsufficientDriver) msg += ". The NVIDIA driver is older than this build's CUDA runtime: update the driver or use --backend cpu";
  if (e == cudaErrorNoDevice) msg += ". No CUDA GPU is visible: use --backend cpu";
  if (e == cudaErrorMemoryAllocation) throw OutOfDeviceMemory(msg);
  throw BackendError(msg);
}

inline void check(cudaError_t e, const char* what, const char* file, int line) {
  if (e != cudaSuccess) throwCudaError(e, what, file, line);
}

}  // namespace sph::cuda

#define SPH_CUDA_CHECK(call) ::sph::cuda::check((call), #call, __FILE__, __LINE__)
// After a kernel launch: launch-configuration errors now, execution errors at the next sync.
#define SPH_CUDA_CHECK_LAUNCH(name) ::sph::cuda::check(cudaGetLastError(), "launch of " name, __FILE__, __LINE__)

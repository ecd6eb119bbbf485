#pragma once
// The CUDA backend's entry points. Without nvcc at build time they report that the build has
// no GPU support, so callers never need #ifdefs.
#include <memory>
#include <string>

#include "backend.hpp"

namespace sph {

// True when a CUDA device can run this build; otherwise why holds the reason.
bool cudaUsable(std::string& why);
// Throws std::runtime_error with a clear message (no device, out of memory...).
std::unique_ptr<Backend<2>> makeCudaBackend(const BackendConfig<2>& config);

}  // namespace sph

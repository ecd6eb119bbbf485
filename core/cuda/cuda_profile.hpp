#pragma once
// Introspection of the CUDA backend for the benchmark (plain C++: no CUDA headers needed).
// Phase times are every backend's (Backend::phaseTimes).
#include <cstddef>

#include "sphflume/backend.hpp"

namespace sph {

// Bytes of device memory the backend holds (all buffers, sort scratch and cell table); 0 when
// it is not the CUDA backend.
size_t cudaDeviceBytes(const Backend<2>& backend);

}  // namespace sph

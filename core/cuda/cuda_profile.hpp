#pragma once
// Introspection of the CUDA backend for the benchmark (plain C++: no CUDA headers needed).
#include <cstddef>

#include "sphflume/backend.hpp"

namespace sph {

// GPU time per phase, summed over the steps since phase timing was switched on (milliseconds,
// from CUDA events). The maxima reduction for dt is fused into the first evaluation and the
// corrector into the second; "hostGap" is what the whole step took on the host clock minus
// the sum of the GPU phases (launch gaps, the one device-to-host sync per step).
struct CudaPhaseTimes {
  double sortMs = 0;      // binning, radix sort, gather into cell order, cell ranges (or, on
                          // steps that keep the order, the fault checks alone)
  double eval1Ms = 0;     // first force evaluation + dt maxima + fault checks
  double predictMs = 0;   // predictor
  double eval2Ms = 0;     // second force evaluation + corrector
  double stepWallMs = 0;  // host wall clock from beginStep to the end of finishStep
  long steps = 0;
  long sorts = 0;         // steps that sorted (the others only re-checked faults)
};

// Phase timing is off by default (it adds a sync per step); the environment variable
// SPHFLUME_CUDA_PHASES=1, set before the backend is made, or cudaSetPhaseTiming switches it
// on (and clears the sums). Both return false when the backend is not the CUDA backend.
bool cudaSetPhaseTiming(Backend<2>& backend, bool on);
bool cudaPhaseTimes(const Backend<2>& backend, CudaPhaseTimes& out);
// Bytes of device memory the backend holds (all buffers, sort scratch and cell table).
size_t cudaDeviceBytes(const Backend<2>& backend);

}  // namespace sph

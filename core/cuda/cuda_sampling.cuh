#pragma once
// Gauges and probes on the GPU: the sums of device_sampling.hpp, a thread per scan height of
// each gauge and a thread per probe, so a sample costs two small kernels and a few kilobytes
// back to the host instead of a copy of every particle. The level itself is found on the host
// by the shared LevelScan.
#include <cuda_runtime.h>
#include <math_constants.h>

#include "device_sampling.hpp"
#include "sphflume/level_scan.hpp"

namespace sph::cuda {

using DeviceState = SortedState<float2, float4>;

// Volume fraction on each gauge's scan heights: thread g * levels + k.
template <class K>
__global__ void levelProfileKernel(const DeviceState s, K kern, int gauges, int levels, const double* __restrict__ gaugeX, double zMin,
                                   double zMax, double h, double* __restrict__ profile) {
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  if (t >= gauges * levels) return;
  profile[t] = volumeFractionAt(s, kern, gaugeX[t / levels], levelScanHeight(t % levels, zMin, zMax, h));
}

// Pressure at each probe (NaN with no fluid within 2h).
template <class K>
__global__ void probePressureKernel(const DeviceState s, K kern, int probes, const double* __restrict__ px, const double* __restrict__ pz,
                                    double* __restrict__ out) {
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  if (t >= probes) return;
  const ShepardPressure sum = probeSumsAt(s, kern, px[t], pz[t]);
  out[t] = sum.dry() ? CUDART_NAN : sum.value();
}

}  // namespace sph::cuda

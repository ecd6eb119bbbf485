#pragma once
// Gauges and probes on the GPU: the sums of GaugeIndex (gauges.hpp) over the cell-sorted state,
// so a sample costs two small kernels and a few kilobytes back to the host instead of a copy
// of every particle. The level itself is found on the host by the shared LevelScan.
#include <cuda_runtime.h>
#include <math_constants.h>

#include "cuda_kernels.cuh"
#include "sphflume/level_scan.hpp"

namespace sph::cuda {

// Every particle binned in the stencil around (x, z); this includes all within 2h of it, by the
// argument of makeDeviceGrid (which holds for any point, not only for particles).
template <class Visit>
__device__ __forceinline__ void forStencil(const DeviceGrid& g, const unsigned* __restrict__ cellStart, float x, float z, Visit visit) {
  int cx, cz, xLo, xHi;
  g.coords(x, z, cx, cz);
  g.stencilX(cx, xLo, xHi);
  for (int zz = cz - 1; zz <= cz + 1; ++zz) {
    if (zz < 0 || zz >= g.nz) continue;
    const unsigned end = cellStart[zz * g.nx + xHi + 1];
    for (unsigned j = cellStart[zz * g.nx + xLo]; j < end; ++j) visit(j);
  }
}

struct SampleArgs {
  DeviceGrid grid;
  const unsigned* cellStart;
  const float2* pos;
  const float4* vrp;
  float support2, mass, rho0, B;
};

// Volume fraction c(z) = sum_j V_j W on each gauge's scan heights: thread g * levels + k.
template <class K>
__global__ void levelProfileKernel(const SampleArgs a, K kern, int gauges, int levels, const double* __restrict__ gaugeX, double zMin,
                                   double zMax, double h, double* __restrict__ profile) {
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  if (t >= gauges * levels) return;
  const double x = gaugeX[t / levels], z = levelScanHeight(t % levels, zMin, zMax, h);
  double c = 0.0;
  forStencil(a.grid, a.cellStart, float(x), float(z), [&](unsigned j) {
    const float2 r = a.pos[j];
    const float dx = float(double(r.x) - x), dz = float(double(r.y) - z);
    const float r2 = dx * dx + dz * dz;
    if (r2 < a.support2) c += double(a.mass / fabsf(a.vrp[j].z)) * kern.W(sqrtf(r2));
  });
  profile[t] = c;
}

// Shepard-normalised pressure of the fluid at each probe (NaN with no fluid within 2h).
template <class K>
__global__ void probePressureKernel(const SampleArgs a, K kern, int probes, const double* __restrict__ px, const double* __restrict__ pz,
                                    double* __restrict__ out) {
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  if (t >= probes) return;
  const double x = px[t], z = pz[t];
  double num = 0.0, den = 0.0;
  forStencil(a.grid, a.cellStart, float(x), float(z), [&](unsigned j) {
    const float rho = a.vrp[j].z;
    if (!isFluid(rho)) return;
    const float2 r = a.pos[j];
    const float dx = float(double(r.x) - x), dz = float(double(r.y) - z);
    const float r2 = dx * dx + dz * dz;
    if (r2 >= a.support2) return;
    const float w = kern.W(sqrtf(r2));
    if (w <= 0.f) return;
    const double v = double(a.mass / rho) * w;
    num += double(pressureFromDensity(rho, a.rho0, a.B)) * v;
    den += v;
  });
  out[t] = den > 0.0 ? num / den : CUDART_NAN;
}

}  // namespace sph::cuda

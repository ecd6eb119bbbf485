#pragma once
// The sums of a gauge and a probe (gauges.hpp: GaugeIndex) over the CUDA backend's
// cell-sorted state. Plain C++ with SPH_HD and no CUDA types, so the CPU tests check them
// against GaugeIndex too (tests/gpu/test_device_grid.cpp); the backend's kernels call them
// (cuda_sampling.cuh).
#include "device_grid.hpp"
#include "sphflume/physics.hpp"
#include "sphflume/sampling_sums.hpp"

namespace sph::cuda {

// The state as the backend holds it: pos[j].x, pos[j].y (x, z); vrp[j].z the density with the
// particle's kind in its sign (fluid positive). Cell c's particles are cellStart[c] ..
// cellStart[c + 1] - 1.
template <class Pos, class Vrp>
struct SortedState {
  DeviceGrid grid;
  const unsigned* cellStart;
  const Pos* pos;
  const Vrp* vrp;
  double support2;  // (2h)^2
  float mass, rho0, B;
};

// Every particle binned in the stencil around (x, z): all within 2h of the point, even after
// they strayed by the keep margin (2h + keepMargin < L, the stencil's reach: device_grid.hpp).
template <class Pos, class Vrp, class Visit>
SPH_HD void forStencil(const SortedState<Pos, Vrp>& s, float x, float z, Visit&& visit) {
  int cx, cz, xLo, xHi;
  s.grid.coords(x, z, cx, cz);
  s.grid.stencilX(cx, xLo, xHi);
  for (int zz = cz - 1; zz <= cz + 1; ++zz) {
    if (zz < 0 || zz >= s.grid.nz) continue;
    const unsigned end = s.cellStart[zz * s.grid.nx + xHi + 1];
    for (unsigned j = s.cellStart[zz * s.grid.nx + xLo]; j < end; ++j) visit(j);
  }
}

// Squared distance from (x, z) to particle j, in double as GaugeIndex takes it (so both give
// the kernel the same float r: the few samples per step make double cheap even on a GPU).
template <class Pos, class Vrp>
SPH_HD double distance2(const SortedState<Pos, Vrp>& s, unsigned j, double x, double z) {
  const double dx = double(s.pos[j].x) - x, dz = double(s.pos[j].y) - z;
  return dx * dx + dz * dz;
}

// Volume fraction c = sum_j V_j W over all particles, fluid and solid.
template <class Pos, class Vrp, class K>
SPH_HD double volumeFractionAt(const SortedState<Pos, Vrp>& s, const K& kern, double x, double z) {
  double c = 0.0;
  forStencil(s, float(x), float(z), [&](unsigned j) {
    const double r2 = distance2(s, j, x, z);
    const float rho = s.vrp[j].z;
    if (r2 < s.support2) c += volumeFractionTerm(s.mass / (rho < 0.f ? -rho : rho), kern.W(float(std::sqrt(r2))));
  });
  return c;
}

// Shepard-normalised fluid pressure at (x, z) (dry when no fluid is within 2h).
template <class Pos, class Vrp, class K>
SPH_HD ShepardPressure probeSumsAt(const SortedState<Pos, Vrp>& s, const K& kern, double x, double z) {
  ShepardPressure sum;
  forStencil(s, float(x), float(z), [&](unsigned j) {
    const float rho = s.vrp[j].z;
    if (!(rho > 0.f)) return;  // boundary particles carry a negative density
    const double r2 = distance2(s, j, x, z);
    if (r2 >= s.support2) return;
    const float w = kern.W(float(std::sqrt(r2)));
    if (w <= 0.f) return;
    sum.add(pressureFromDensity(rho, s.rho0, s.B), s.mass / rho, w);
  });
  return sum;
}

}  // namespace sph::cuda

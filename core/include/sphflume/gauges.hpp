#pragma once
// Water level at a gauge and pressure at a probe, as plain functions on particle arrays so
// the CLI, the ParaView filters and other codes' particles all use the same arithmetic.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernels.hpp"
#include "particles.hpp"

namespace sph {

// A read-only view of 2-D particles (x-z plane), in any memory layout the caller has.
struct ParticleView {
  size_t count;
  const float* x;  // stride apart
  const float* z;
  size_t stride;   // in floats, between consecutive particles' x (and z)
  const float* density;
  const float* pressure;      // may be null when only levels are needed
  const uint8_t* isFluid;     // 1 fluid, 0 solid; null: all fluid
  size_t typeStride;
  float mass;                 // per particle (the volume is mass / density)
};

// A ParticleSet (with its pressures, which the caller keeps alive) seen as a ParticleView; it
// holds the fluid flags the view points to.
class ParticleSetView {
 public:
  ParticleSetView(const ParticleSet<2>& ps, const std::vector<float>& pressure, float mass);
  ParticleSetView(const ParticleSetView&) = delete;
  ParticleSetView& operator=(const ParticleSetView&) = delete;
  const ParticleView& view() const { return view_; }

 private:
  std::vector<uint8_t> fluid_;
  ParticleView view_;
};

// Water level at x: scanning up the vertical line from zMin in steps of h/8, the
// kernel-interpolated volume fraction c(z) = sum_j V_j W(|r - r_j|) of all particles
// (fluid and solid) first rises to 1/2 (the bed, or water); the level is the height,
// linearly interpolated, where it then drops below 1/2 and stays below for 2h (level_scan.hpp):
// a dry gap thinner than the kernel support under a lifted flow does not end the column.
// Splashes and drops more than 2h above the surface are ignored, a dry bed reads as the bed's
// top, water up to zMax reads zMax. NaN when the line meets neither bed nor water.
//
// Pressure at (x, z): Shepard-normalised kernel interpolation over fluid particles,
// sum P_j V_j W / sum V_j W. NaN when no fluid particle is within 2h.
//
// The index sorts the particles by x once, so many gauges and probes on one frame cost
// O(N log N) plus their own neighbourhoods. Given the x of every gauge and probe to be asked,
// it keeps only the particles within 2h of one of them (an O(N) pass), with the same results.
class GaugeIndex {
 public:
  GaugeIndex(const ParticleView& particles, KernelKind kernel, double h, const std::vector<double>& onlyNearX = {});
  double waterLevel(double x, double zMin, double zMax) const;
  double probePressure(double x, double z) const;

 private:
  template <class Visit>
  void forColumn(double x, Visit&& visit) const;
  template <class K>
  double waterLevelWith(const K& kern, double x, double zMin, double zMax) const;
  template <class K>
  double probePressureWith(const K& kern, double x, double z) const;

  ParticleView p_;
  KernelKind kernel_;
  double h_;
  std::vector<unsigned> byX_;
  std::vector<float> sortedX_;
};

// Front of a surge (dam break): the largest x of a fluid particle with at least
// minNeighbours fluid particles within 2h, so lone droplets thrown ahead do not count.
double surgeFront(const ParticleSet<2>& particles, double h, int minNeighbours = 3);

}  // namespace sph

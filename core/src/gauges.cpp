#include "sphflume/gauges.hpp"

#include "sphflume/feature_dispatch.hpp"
#include "sphflume/level_scan.hpp"
#include "sphflume/physics.hpp"
#include "sphflume/sampling_sums.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace sph {

ParticleSetView::ParticleSetView(const ParticleSet<2>& ps, const std::vector<float>& pressure, float mass) : fluid_(ps.size()) {
  for (size_t i = 0; i < ps.size(); ++i) fluid_[i] = ps.type[i] == kParticleFluid;
  view_ = ParticleView{ps.size(), &ps.pos[0].c[0], &ps.pos[0].c[1], 2, ps.rho.data(), pressure.data(), fluid_.data(), 1, mass};
}

GaugeIndex::GaugeIndex(const ParticleView& particles, KernelKind kernel, double h, const std::vector<double>& onlyNearX)
    : p_(particles), kernel_(kernel), h_(h) {
  // The same float bounds as forColumn, so a kept set answers exactly as the full one.
  std::vector<std::pair<float, float>> ranges;
  for (double x : onlyNearX) ranges.emplace_back(float(x - 2.0 * h_), float(x + 2.0 * h_));
  std::sort(ranges.begin(), ranges.end());
  std::vector<std::pair<float, float>> merged;  // disjoint, sorted
  for (const auto& r : ranges) {
    if (!merged.empty() && r.first <= merged.back().second) {
      merged.back().second = std::max(merged.back().second, r.second);
    } else {
      merged.push_back(r);
    }
  }
  auto wanted = [&](float x) {
    if (merged.empty()) return true;
    auto it = std::upper_bound(merged.begin(), merged.end(), std::make_pair(x, INFINITY));
    return it != merged.begin() && x <= std::prev(it)->second;
  };
  for (size_t i = 0; i < p_.count; ++i)
    if (wanted(p_.x[i * p_.stride])) byX_.push_back(unsigned(i));
  // Ties broken by index: the order, and so every sum, is the same whichever set was kept.
  std::sort(byX_.begin(), byX_.end(), [&](unsigned a, unsigned b) {
    const float xa = p_.x[a * p_.stride], xb = p_.x[b * p_.stride];
    return xa < xb || (xa == xb && a < b);
  });
  sortedX_.resize(byX_.size());
  for (size_t k = 0; k < byX_.size(); ++k) sortedX_[k] = p_.x[byX_[k] * p_.stride];
}

template <class Visit>
void GaugeIndex::forColumn(double x, Visit&& visit) const {
  const float lo = float(x - 2.0 * h_), hi = float(x + 2.0 * h_);
  auto first = std::lower_bound(sortedX_.begin(), sortedX_.end(), lo);
  auto last = std::upper_bound(first, sortedX_.end(), hi);
  for (auto it = first; it != last; ++it) visit(byX_[size_t(it - sortedX_.begin())]);
}

double GaugeIndex::waterLevel(double x, double zMin, double zMax) const {
  double level = 0.0;
  dispatchKernel<2>(kernel_, [&](auto k) { level = waterLevelWith(decltype(k)::type::make(h_), x, zMin, zMax); });
  return level;
}

double GaugeIndex::probePressure(double x, double z) const {
  double p = 0.0;
  dispatchKernel<2>(kernel_, [&](auto k) { p = probePressureWith(decltype(k)::type::make(h_), x, z); });
  return p;
}

template <class K>
double GaugeIndex::waterLevelWith(const K& kern, double x, double zMin, double zMax) const {
  struct Near {
    float z, dx, volume;
  };
  std::vector<Near> near;
  forColumn(x, [&](unsigned j) {
    near.push_back({p_.z[j * p_.stride], float(p_.x[j * p_.stride] - x), p_.mass / p_.density[j]});
  });
  if (near.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::stable_sort(near.begin(), near.end(), [](const Near& a, const Near& b) { return a.z < b.z; });

  const double reach = 2.0 * h_;
  const int count = levelScanCount(zMin, zMax, h_);
  size_t lo = 0;
  LevelScan scan(h_);
  double level = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < count; ++k) {
    const double z = levelScanHeight(k, zMin, zMax, h_);
    while (lo < near.size() && near[lo].z < z - reach) ++lo;
    double c = 0.0;
    for (size_t j = lo; j < near.size() && near[j].z <= z + reach; ++j)
      c += volumeFractionTerm(near[j].volume, kern.W(float(std::hypot(double(near[j].dx), double(near[j].z) - z))));
    if (scan.feed(z, c, zMax, level)) break;
  }
  return level;
}

template <class K>
double GaugeIndex::probePressureWith(const K& kern, double x, double z) const {
  ShepardPressure sum;
  forColumn(x, [&](unsigned j) {
    if (p_.isFluid && !p_.isFluid[j * p_.typeStride]) return;
    const float w = kern.W(float(std::hypot(double(p_.x[j * p_.stride]) - x, double(p_.z[j * p_.stride]) - z)));
    if (w <= 0.f) return;
    sum.add(p_.pressure[j], p_.mass / p_.density[j], w);
  });
  return sum.dry() ? std::numeric_limits<double>::quiet_NaN() : sum.value();
}

double surgeFront(const ParticleSet<2>& ps, double h, int minNeighbours) {
  std::vector<size_t> fluid;
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] == kParticleFluid) fluid.push_back(i);
  std::sort(fluid.begin(), fluid.end(), [&](size_t a, size_t b) { return ps.pos[a][0] > ps.pos[b][0]; });
  const float r2 = float(4 * h * h);
  for (size_t a : fluid) {
    int near = 0;
    for (size_t b : fluid) {
      const Vec<2> d = ps.pos[a] - ps.pos[b];
      near += (a != b && dot(d, d) < r2);
      if (near >= minNeighbours) return ps.pos[a][0];
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace sph

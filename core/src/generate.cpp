#include "sphflume/generate.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <iomanip>
#include <sstream>

#include "sphflume/physics.hpp"

namespace sph {

namespace {

// Lattice nodes (i + 1/2) dp covering [lo, hi].
struct LatticeRange {
  long first, last;
};
LatticeRange latticeRange(double lo, double hi, double dp) {
  return {long(std::floor(lo / dp - 0.5)) - 1, long(std::ceil(hi / dp - 0.5)) + 1};
}
double node(long i, double dp) { return (double(i) + 0.5) * dp; }

// Highest fluid surface above each lattice column (top particle + dp/2).
using ColumnTops = std::map<long, double>;

double hydrostaticDensity(const ColumnTops& tops, long column, long reach, double z, const Scene& sc, double B) {
  for (long d = 0; d <= reach; ++d) {
    for (long c : {column - d, column + d}) {
      auto it = tops.find(c);
      if (it == tops.end()) continue;
      const double p = sc.physics.rho0 * sc.physics.gravity * std::max(0.0, it->second - z);
      return densityFromPressure(p, sc.physics.rho0, B);
    }
  }
  return sc.physics.rho0;  // no water within kernel reach: this solid starts unloaded
}

// A piston wave is computed for the depth the scene names; it must be the water's depth.
void checkWaveDepths(const Scene& sc, const ColumnTops& tops, const ColumnTops& bottoms) {
  for (size_t s = 0; s < sc.solids.size(); ++s) {
    const Motion* m = sc.solids[s].motion.get();
    if (!m || !m->wave) continue;
    auto front = tops.upper_bound(long(std::floor(sc.solids[s].shape.boundsMax()[0] / sc.dp)));
    if (front == tops.end())
      throw SceneError("scene field 'solids." + std::to_string(s) + "' is a wavemaker with no water in front of it (at larger x)");
    const double depth = front->second - bottoms.at(front->first);
    if (std::fabs(depth - m->wave->wave.depth) > sc.dp)
      throw SceneError("scene field 'solids." + std::to_string(s) + ".motion.wave.depth' = " + std::to_string(m->wave->wave.depth) +
                       " m, but the water in front of the piston is " + std::to_string(depth) + " m deep; make them agree");
  }
}

// The lattice the generator scans: the domain and every solid.
void latticeBounds(const Scene& sc, Point2& lo, Point2& hi) {
  lo = sc.domainMin, hi = sc.domainMax;
  for (const Solid& s : sc.solids) {
    const Point2 a = s.shape.boundsMin(), b = s.shape.boundsMax();
    lo = {std::min(lo[0], a[0]), std::min(lo[1], a[1])};
    hi = {std::max(hi[0], b[0]), std::max(hi[1], b[1])};
  }
}

double physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0.0;
}

// Refuses a scene whose particles, or whose lattice scan, would not fit this machine.
void checkFits(const Scene& sc) {
  const SizeEstimate e = estimateSize(sc);
  const double memory = physicalMemoryBytes();
  // Particles scale as 1/dp^2: the dp at which the scene would take half the memory.
  const bool tooMany = memory > 0.0 && e.hostBytes > 0.5 * memory;
  const bool tooLong = e.latticeNodes > 2e9;  // the generator's scan alone would take many minutes
  if (!tooMany && !tooLong) return;
  const double scale = std::sqrt(std::max(tooMany ? e.hostBytes / (0.5 * memory) : 0.0, tooLong ? e.latticeNodes / 2e9 : 0.0));
  std::ostringstream s;
  s << "scene field 'dp' = " << sc.dp << " m gives about " << std::setprecision(3) << e.particles << " particles ("
    << e.hostBytes / double(1 << 30) << " GiB on the CPU, " << e.deviceBytes / double(1 << 30) << " GiB on a GPU) over "
    << e.latticeNodes << " lattice nodes; this machine has " << memory / double(1 << 30)
    << " GiB of memory. Use dp >= " << std::setprecision(3) << sc.dp * scale * 1.01 << " m";
  throw SceneError(s.str());
}

// mDBC: each boundary particle's ghost node, its mirror image across the nearest point of the
// solids' surfaces that faces water: of its own solid or of one it touches, so that where a
// piston stands on the bed, the bed particles under its foot mirror across the corner into the
// water instead of into the piston. A point faces water when its mirror image lies in the
// domain and in no solid; a particle with no such point within reach (deep inside a solid, or
// under a dry wall) keeps its own solid's nearest point. The surfaces lie dp/2 beyond the outer
// particle layers. The bed under a piston's travel mirrors as placed with the piston at rest:
// where the piston covers a ghost node it is dry (rho0), and the contact term (mdbc.hpp) holds
// the gap under the piston's foot. Kept as dynamic boundaries instead, those walls let water
// through the bed in front of the piston at h = 2.5 dp (flume_long, dp 0.2, t = 4.36 s).
void placeGhostNodes(const Scene& sc, ParticleSet<2>& ps) {
  auto facesWater = [&](const Point2& g) {
    if (g[0] < sc.domainMin[0] || g[0] > sc.domainMax[0] || g[1] < sc.domainMin[1] || g[1] > sc.domainMax[1]) return false;
    for (const Solid& s : sc.solids)
      if (s.shape.contains(g)) return false;
    return true;
  };
  const double reach = 2.0 * sc.h();  // a surface farther than this is not the particle's wall
  ps.ghost.assign(ps.size(), zeroVec<2>());
  std::vector<Point2> candidates;
  for (size_t n = 0; n < ps.size(); ++n) {
    // Moving solids (pistons) stay dynamic boundaries too: with ghost nodes a water particle
    // squeezed under a piston's foot found its interior walls unloaded and stayed inside
    // (flume_short, from t = 4-8 s); the wave a piston makes is kinematic anyway.
    if (ps.type[n] != kParticleFixed) continue;
    const Point2 p{ps.pos[n][0], ps.pos[n][1]};
    auto distance2 = [&](const Point2& q) { return (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]); };
    const Solid& mine = sc.solids[ps.part[n] - sc.fluids.size()];
    const std::vector<Point2> own = mine.shape.nearestSurfacePoints(p);
    candidates = own;
    for (const Solid& s : sc.solids) {
      const Point2 lo = s.shape.boundsMin(), hi = s.shape.boundsMax();
      if (&s == &mine || p[0] < lo[0] - reach || p[0] > hi[0] + reach || p[1] < lo[1] - reach || p[1] > hi[1] + reach) continue;
      for (const Point2& q : s.shape.nearestSurfacePoints(p))
        if (distance2(q) <= reach * reach) candidates.push_back(q);
    }
    std::stable_sort(candidates.begin(), candidates.end(), [&](const Point2& a, const Point2& b) { return distance2(a) < distance2(b); });
    Point2 q = *std::min_element(own.begin(), own.end(), [&](const Point2& a, const Point2& b) { return distance2(a) < distance2(b); });
    for (const Point2& c : candidates) {
      if (facesWater({2.0 * c[0] - p[0], 2.0 * c[1] - p[1]})) {
        q = c;
        break;
      }
    }
    const Point2 g{2.0 * q[0] - p[0], 2.0 * q[1] - p[1]};
    ps.ghost[n] = Vec<2>{{float(g[0] - p[0]), float(g[1] - p[1])}};
  }
}

}  // namespace

SizeEstimate estimateSize(const Scene& sc) {
  SizeEstimate e{};
  const double cell = sc.dp * sc.dp;
  for (const FluidRegion& f : sc.fluids) e.particles += f.shape.area() / cell;
  for (const Solid& s : sc.solids) e.particles += s.shape.area() / cell;
  Point2 lo, hi;
  latticeBounds(sc, lo, hi);
  e.latticeNodes = ((hi[0] - lo[0]) / sc.dp + 3.0) * ((hi[1] - lo[1]) / sc.dp + 3.0);
  e.hostBytes = e.particles * kHostBytesPerParticle;
  e.deviceBytes = e.particles * kDeviceBytesPerParticle;
  return e;
}

GeneratedScene generateParticles(const Scene& sc) {
  checkFits(sc);
  const double dp = sc.dp;
  GeneratedScene out;
  ParticleSet<2>& ps = out.particles;
  for (const FluidRegion& f : sc.fluids) ps.partNames.push_back(f.name);
  for (const Solid& s : sc.solids) ps.partNames.push_back(s.name);

  Point2 lo, hi;
  latticeBounds(sc, lo, hi);
  const LatticeRange rx = latticeRange(lo[0], hi[0], dp), rz = latticeRange(lo[1], hi[1], dp);

  std::vector<long> columnOf;
  ColumnTops tops, bottoms;
  for (long i = rx.first; i <= rx.last; ++i) {
    for (long k = rz.first; k <= rz.last; ++k) {
      const Point2 p{node(i, dp), node(k, dp)};
      int solid = -1;
      for (size_t s = 0; s < sc.solids.size() && solid < 0; ++s)
        if (sc.solids[s].shape.contains(p)) solid = int(s);
      if (solid >= 0) {
        const int type = sc.solids[size_t(solid)].motion ? kParticleMoving : kParticleFixed;
        ps.push({float(p[0]), float(p[1])}, 0.f, type, uint16_t(sc.fluids.size() + size_t(solid)));
        columnOf.push_back(i);
        continue;
      }
      const bool inDomain = p[0] >= sc.domainMin[0] && p[0] <= sc.domainMax[0] && p[1] >= sc.domainMin[1] && p[1] <= sc.domainMax[1];
      for (size_t f = 0; f < sc.fluids.size() && inDomain; ++f) {
        if (!sc.fluids[f].shape.contains(p)) continue;
        ps.push({float(p[0]), float(p[1])}, 0.f, kParticleFluid, uint16_t(f));
        columnOf.push_back(i);
        auto top = tops.emplace(i, p[1] + 0.5 * dp).first;
        top->second = std::max(top->second, p[1] + 0.5 * dp);
        auto bottom = bottoms.emplace(i, p[1] - 0.5 * dp).first;
        bottom->second = std::min(bottom->second, p[1] - 0.5 * dp);
        break;
      }
    }
  }
  if (tops.empty())
    throw SceneError("scene '" + sc.name + "' yields no fluid particle at dp = " + std::to_string(dp) +
                     ": the fluid regions lie inside solids or are smaller than dp");

  checkWaveDepths(sc, tops, bottoms);

  RunConstants& k = out.constants;
  k.h = sc.h();
  k.depth = 0.0;
  for (const auto& [col, top] : tops) k.depth = std::max(k.depth, top - bottoms.at(col));
  k.c0 = sc.physics.c0 > 0.0 ? sc.physics.c0 : sc.physics.c0Coefficient * std::sqrt(sc.physics.gravity * k.depth);
  if (!(k.c0 > 0.0))
    throw SceneError("scene field 'physics.c0' is needed: with gravity 0 the coefficient on sqrt(g d) gives no speed of sound");
  k.B = k.c0 * k.c0 * sc.physics.rho0 / double(kGamma);
  k.mass = sc.physics.rho0 * dp * dp;

  // Boundary particles take the pressure of the nearest water column within kernel reach,
  // so a still tank starts in equilibrium and a dry wall starts unloaded.
  const long reach = long(std::ceil(2.0 * k.h / dp)) + 1;
  for (size_t n = 0; n < ps.size(); ++n) {
    const long ownReach = ps.type[n] == kParticleFluid ? 0 : reach;
    ps.rho[n] = float(hydrostaticDensity(tops, columnOf[n], ownReach, ps.pos[n][1], sc, k.B));
  }
  if (sc.physics.boundary == BoundaryModel::Modified) placeGhostNodes(sc, ps);
  return out;
}

}  // namespace sph

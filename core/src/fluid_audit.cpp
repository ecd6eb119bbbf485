#include "sphflume/fluid_audit.hpp"

#include <cmath>

namespace sph {

bool deepInside(const Shape& s, const Point2& p, double dp) {
  const double d = 0.5 * dp;
  return s.contains(p) && s.contains({p[0] + d, p[1]}) && s.contains({p[0] - d, p[1]}) && s.contains({p[0], p[1] + d}) &&
         s.contains({p[0], p[1] - d});
}

FluidAudit auditFluid(const Scene& sc, const ParticleSet<2>& ps, const std::vector<Point2>& displacement, double mass) {
  FluidAudit a;
  for (size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] != kParticleFluid) continue;
    const Point2 p{ps.pos[i][0], ps.pos[i][1]};
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
      ++a.missing;
      continue;
    }
    a.volume += mass / double(ps.rho[i]);
    if (p[0] < sc.domainMin[0] || p[0] > sc.domainMax[0] || p[1] < sc.domainMin[1] || p[1] > sc.domainMax[1]) ++a.outsideDomain;
    for (size_t k = 0; k < sc.solids.size(); ++k) {
      const Solid& s = sc.solids[k];
      const Point2 atRest{p[0] - displacement[k][0], p[1] - displacement[k][1]};
      if (!deepInside(s.shape, atRest, sc.dp)) continue;
      ++a.insideSolid;
      ++a.insideBySolid[s.name];
      if (a.insideAt.size() < FluidAudit::kInsidePositionsKept) a.insideAt.push_back(p);
    }
  }
  return a;
}

}  // namespace sph

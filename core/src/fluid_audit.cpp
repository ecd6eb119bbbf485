#include "sphflume/fluid_audit.hpp"

#include <cmath>

namespace sph {

bool deepInside(const Shape& s, const Point2& p, double dp) {
  const double d = 0.5 * dp;
  return s.contains(p) && s.contains({p[0] + d, p[1]}) && s.contains({p[0] - d, p[1]}) && s.contains({p[0], p[1] + d}) &&
         s.contains({p[0], p[1] - d});
}

FluidAudit auditFluid(const Scene& sc, const ParticleSet<2>& ps, double t, double mass) {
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
    for (const Solid& s : sc.solids) {
      const Motion* m = s.motion.get();
      const Point2 atRest = m ? Point2{p[0] - (m->x(t) - m->x(0.0)), p[1] - (m->z(t) - m->z(0.0))} : p;
      if (!deepInside(s.shape, atRest, sc.dp)) continue;
      ++a.insideSolid;
      ++a.insideBySolid[s.name];
      if (a.insideAt.size() < FluidAudit::kInsidePositionsKept) a.insideAt.push_back(p);
    }
  }
  return a;
}

}  // namespace sph

// The fluid audit the physics tests end with (particle_checks.hpp) finds each fault it exists
// for: one particle lost, one beyond the domain, one inside a wall, a drift of density.
#include <gtest/gtest.h>

#include "particle_checks.hpp"

namespace {

using namespace sph;

struct Start {
  Scene scene = readScene(SPHFLUME_SCENES "/dam_break.json");
  GeneratedScene g = generateParticles(scene);
  size_t fluid = 0;  // the first fluid particle
  FluidAudit audit() const { return auditFluid(scene, g.particles, std::vector<Point2>(scene.solids.size()), g.constants.mass); }
  Start() {
    while (g.particles.type[fluid] != kParticleFluid) ++fluid;
  }
};

TEST(FluidAudit, TheStartIsIntact) {
  const Start s;
  const FluidAudit a = s.audit();
  EXPECT_EQ(a.missing + a.outsideDomain + a.insideSolid, 0);
  EXPECT_GT(a.volume, 0.0);
}

TEST(FluidAudit, FindsALostParticle) {
  Start s;
  s.g.particles.pos[s.fluid] = Vec<2>{{NAN, NAN}};
  EXPECT_EQ(s.audit().missing, 1);
}

TEST(FluidAudit, FindsAParticleBeyondTheDomain) {
  Start s;
  s.g.particles.pos[s.fluid][1] = float(s.scene.domainMax[1] + 0.01);
  EXPECT_EQ(s.audit().outsideDomain, 1);
}

TEST(FluidAudit, FindsAParticleInsideAWallButNotOnePressedAgainstIt) {
  Start s;
  const Shape& tank = tankOf(s.scene);
  s.g.particles.pos[s.fluid] = Vec<2>{{float(tank.min[0] - s.scene.dp), float(tank.min[1] + 0.1)}};
  const FluidAudit leak = s.audit();
  EXPECT_EQ(leak.insideSolid, 1);
  // It says which solid and where, so a leak can be found.
  ASSERT_EQ(leak.insideBySolid.size(), 1u);
  EXPECT_EQ(leak.insideBySolid.begin()->second, 1);
  const std::string& wall = leak.insideBySolid.begin()->first;
  const auto solid = std::find_if(s.scene.solids.begin(), s.scene.solids.end(), [&](const Solid& x) { return x.name == wall; });
  ASSERT_NE(solid, s.scene.solids.end());
  EXPECT_EQ(solid->shape.kind, Shape::Kind::Tank);
  ASSERT_EQ(leak.insideAt.size(), 1u);
  EXPECT_NEAR(leak.insideAt[0][0], tank.min[0] - s.scene.dp, 1e-6);
  s.g.particles.pos[s.fluid][0] = float(tank.min[0] - 0.4 * s.scene.dp);  // in the half spacing in front of the wall
  EXPECT_EQ(s.audit().insideSolid, 0);
  EXPECT_TRUE(s.audit().insideBySolid.empty());
}

TEST(FluidAudit, FindsADensityDriftPastTheVolumeBound) {
  Start s;
  const double v0 = s.audit().volume;
  for (float& rho : s.g.particles.rho) rho *= 0.99f;  // 1 % less dense: 1 % more volume
  EXPECT_NEAR(s.audit().volume / v0 - 1.0, 1.0 / 0.99 - 1.0, 1e-5);
}

}  // namespace

// mDBC (mdbc.hpp): the ghost-node interpolation and the mirror geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "sphflume/generate.hpp"
#include "sphflume/kernels.hpp"
#include "sphflume/mdbc.hpp"
#include "sphflume/scene.hpp"

using namespace sph;

namespace {

constexpr float kDp = 0.02f;

PhysicsParams<2> params(float hOverDp) {
  PhysicsParams<2> p{};
  p.rho0 = 1000.f;
  p.h = hOverDp * kDp;
  p.mass = p.rho0 * kDp * kDp;
  p.hydroDensityGradient = {0.f, 0.05f};  // rho0 g / c0^2 with c0 = 14 m/s
  return p;
}

// Sums at ghost node g over a fluid lattice (nodes (i + 1/2) dp) holding rho(x, z) = a + bx x + bz z,
// filling z > 0 and, when surface is given, z < surface.
GhostSums latticeSums(const PhysicsParams<2>& p, const Vec<2>& g, float a, float bx, float bz, float surface = INFINITY) {
  const WendlandC2<2> kernel = WendlandC2<2>::make(p.h);
  GhostSums s;
  for (int i = -20; i < 20; ++i) {
    for (int k = 0; k < 40; ++k) {
      const Vec<2> r{{(float(i) + 0.5f) * kDp, (float(k) + 0.5f) * kDp}};
      if (r[1] > surface) continue;
      const Vec<2> rgj = g - r;
      const float d = std::sqrt(dot(rgj, rgj));
      if (d >= 2.f * p.h) continue;
      addGhostPair(p, rgj, kernel.W(d), kernel.F(d), a + bx * r[0] + bz * r[1], s);
    }
  }
  return s;
}

}  // namespace

// A linear density field is extrapolated exactly to the wall particle (first-order consistency):
// the bed particle at z = -dp/2 mirrors to the ghost at +dp/2 in a full support.
TEST(ModifiedBoundary, LinearFieldExtrapolatedToTheWall) {
  for (float hOverDp : {1.5f, 2.f}) {
    const PhysicsParams<2> p = params(hOverDp);
    const Vec<2> wall{{0.5f * kDp, -0.5f * kDp}}, toGhost{{0.f, kDp}};
    const float a = 1010.f, bx = 3.f, bz = -40.f;  // 40 kg/m^4: a steep hydrostatic gradient
    const GhostSums s = latticeSums(p, wall + toGhost, a, bx, bz);
    const float expected = a + bx * wall[0] + bz * wall[1];
    EXPECT_NEAR(ghostBoundaryDensity(p, s, toGhost), expected, 2e-3f) << "h/dp " << hOverDp;
    // The Shepard mean alone would miss the gradient across dp by bz dp = 0.8 kg/m^3.
    EXPECT_GT(std::fabs(s.b[0] / s.a[0][0] - expected), 0.5f);
  }
}

// Near the free surface the support is cut, yet the corrected interpolation stays exact.
TEST(ModifiedBoundary, CutSupportStaysFirstOrder) {
  const PhysicsParams<2> p = params(1.5f);
  const Vec<2> wall{{0.5f * kDp, -0.5f * kDp}}, toGhost{{0.f, kDp}};
  const GhostSums s = latticeSums(p, wall + toGhost, 1002.f, 0.f, -45.f, 2.f * kDp);
  EXPECT_LT(s.a[0][0], 0.9f);  // the support really is cut
  EXPECT_NEAR(ghostBoundaryDensity(p, s, toGhost), 1002.f + 45.f * 0.5f * kDp, 2e-3f);
}

// A ghost node in air is dry and leaves the wall unloaded, one in water is wet; a wall never
// goes below rho0.
TEST(ModifiedBoundary, DryGhostAndTension) {
  const PhysicsParams<2> p = params(1.5f);
  const Vec<2> toGhost{{0.f, kDp}};
  EXPECT_FALSE(ghostIsWet(GhostSums{}));
  EXPECT_EQ(ghostBoundaryDensity(p, GhostSums{}, toGhost), p.rho0);
  EXPECT_FALSE(ghostIsWet(latticeSums(p, Vec<2>{{0.5f * kDp, 3.5f * kDp}}, 1000.f, 0.f, 0.f, 0.5f * kDp)));  // 3 dp above the water
  EXPECT_TRUE(ghostIsWet(latticeSums(p, Vec<2>{{0.5f * kDp, 0.5f * kDp}}, 1000.f, 0.f, 0.f)));
  const Vec<2> wall{{0.5f * kDp, -0.5f * kDp}};
  const GhostSums s = latticeSums(p, wall + toGhost, 990.f, 0.f, 0.f);
  EXPECT_EQ(ghostBoundaryDensity(p, s, toGhost), p.rho0);
}

// The mirror surfaces: a tank's bed and inner walls, the corner between them.
TEST(ModifiedBoundary, TankSurfaces) {
  Shape tank;
  tank.kind = Shape::Kind::Tank;
  tank.min = {0.0, 0.0};
  tank.max = {1.0, 0.8};
  tank.thickness = 0.06;
  const std::vector<Point2> c = tank.nearestSurfacePoints({-0.01, -0.03});  // left wall, bed, right wall
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], (Point2{0.0, 0.0}));
  EXPECT_EQ(c[1], (Point2{0.0, 0.0}));
  EXPECT_NEAR(c[2][0], 1.0, 1e-12);
  EXPECT_NEAR(c[2][1], 0.0, 1e-12);
}

// Every boundary particle next to the water at t = 0 (a fluid particle among its 8 lattice
// neighbours) mirrors into the water: its ghost node lies in no solid and within 0.75 dp of a
// fluid particle (on a fluid particle where the wall lies on the lattice; the piston's face lies
// off it at dp 0.15). Flat walls, corners and the plates of a breakwater; the particles above
// the still water are left out, their ghost nodes are in air. Every fixed particle has a ghost
// node, the bed under the piston's travel too; the piston has none (a dynamic boundary).
TEST(ModifiedBoundary, FirstLayerMirrorsIntoTheWater) {
  for (const char* name : {"flume_short", "breakwater_B_quick"}) {
    const Scene sc = readScene(std::string(SPHFLUME_SCENES) + "/" + name + ".json", {parseOverride("physics.boundary=mdbc")});
    const GeneratedScene g = generateParticles(sc);
    const ParticleSet<2>& ps = g.particles;
    ASSERT_EQ(ps.ghost.size(), ps.size());
    const float dp = float(sc.dp);
    std::map<std::pair<long, long>, size_t> node;  // lattice indices -> particle
    auto nodeOf = [&](const Vec<2>& r) { return std::make_pair(std::lround(r[0] / dp - 0.5f), std::lround(r[1] / dp - 0.5f)); };
    float waterTop = -INFINITY;
    for (size_t i = 0; i < ps.size(); ++i) {
      node[nodeOf(ps.pos[i])] = i;
      if (ps.type[i] == kParticleFluid) waterTop = std::max(waterTop, ps.pos[i][1]);
    }
    long checked = 0;
    for (size_t i = 0; i < ps.size(); ++i) {
      if (ps.type[i] != kParticleFixed) continue;
      EXPECT_TRUE(hasGhost(ps.ghost[i])) << name << ": fixed particle " << i << " at (" << ps.pos[i][0] << ", " << ps.pos[i][1]
                                         << ") has no ghost node";
      const auto [ix, iz] = nodeOf(ps.pos[i]);
      bool nextToWater = false;
      for (long dx = -1; dx <= 1; ++dx) {
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = node.find({ix + dx, iz + dz});
          if (it == node.end()) continue;
          nextToWater = nextToWater || ps.type[it->second] == kParticleFluid;
        }
      }
      if (!nextToWater || ps.pos[i][1] > waterTop) continue;  // above the water the ghost is in air
      ++checked;
      const Vec<2> ghost = ps.pos[i] + ps.ghost[i];
      bool inSolid = false;
      for (const Solid& s : sc.solids) inSolid = inSolid || s.shape.contains({ghost[0], ghost[1]});
      float nearestWater = INFINITY;
      const auto [gx, gz] = nodeOf(ghost);
      for (long dx = -1; dx <= 1; ++dx) {
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = node.find({gx + dx, gz + dz});
          if (it == node.end() || ps.type[it->second] != kParticleFluid) continue;
          const Vec<2> d = ghost - ps.pos[it->second];
          nearestWater = std::min(nearestWater, std::sqrt(dot(d, d)));
        }
      }
      EXPECT_TRUE(!inSolid && nearestWater < 0.75f * dp)
          << name << ": boundary particle " << i << " at (" << ps.pos[i][0] << ", " << ps.pos[i][1] << ") of '" << ps.partNames[ps.part[i]]
          << "' mirrors to (" << ghost[0] << ", " << ghost[1] << ")" << (inSolid ? ", inside a solid" : "") << ", " << nearestWater / dp
          << " dp from the water";
    }
    EXPECT_GT(checked, 100) << name;
    // The piston is a dynamic boundary: none of its particles has a ghost node.
    long pistonParticles = 0;
    for (size_t i = 0; i < ps.size(); ++i) {
      if (ps.type[i] != kParticleMoving) continue;
      ++pistonParticles;
      EXPECT_FALSE(hasGhost(ps.ghost[i])) << name << ": piston particle " << i;
    }
    EXPECT_GT(pistonParticles, 0) << name;
  }
}

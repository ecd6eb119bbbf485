// VALIDATION §2: dam-break front against Martin & Moyce (1952).
#include <gtest/gtest.h>

#include <cmath>

#include "particle_checks.hpp"
#include "sphflume/martin_moyce.hpp"

namespace {

using namespace sph;


TEST(DamBreak, FrontFollowsMartinAndMoyce) {
  const Scene sc = readScene(SPHFLUME_SCENES "/dam_break.json");
  const double a = 0.25;  // column width a, height 2a, as in the scene
  ASSERT_DOUBLE_EQ(sc.fluids[0].shape.max[0], a);
  ASSERT_DOUBLE_EQ(sc.fluids[0].shape.max[1], 2 * a);
  Simulation sim(sc, BackendChoice{"cpu", 0});
  const std::vector<FrontPoint> points = martinMoyceComparison(sim, a);
  for (const FrontPoint& p : points) std::printf("T %.2f  Z_exp %.2f  Z_sph %.3f\n", p.T, p.zExperiment, p.zSimulated);
  EXPECT_LE(meanRelativeFrontError(points), 0.05);
  expectFluidIntact(fluidReport(sim));
}

}  // namespace

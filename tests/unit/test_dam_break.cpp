// VALIDATION §2: dam-break front against Martin & Moyce (1952); level gauges along the bed
// find the same front.
#include <gtest/gtest.h>

#include <cmath>

#include "particle_checks.hpp"
#include "sphflume/gauges.hpp"
#include "sphflume/martin_moyce.hpp"

namespace {

using namespace sph;

// The largest x of a row of level gauges every dp along the bed that reads water at least
// dp deep: the front as a gauge sees it.
double gaugedFront(Simulation& sim) {
  const ParticleSet<2>& ps = sim.particles();
  const std::vector<float> p = sim.pressures();
  const ParticleSetView view(ps, p, float(sim.constants().mass));
  const GaugeIndex index(view.view(), sim.scene().physics.kernel, sim.constants().h);
  const double dp = sim.scene().dp;
  double front = NAN;
  for (double x = 0.5 * dp; x < sim.scene().domainMax[0]; x += dp)
    if (index.waterLevel(x, sim.samplePoints().zMin, sim.samplePoints().zMax) >= dp) front = x;
  return front;
}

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
  // The tongue rides 1-1.5 dp above the dynamic-boundary bed; a gauge must still read it
  // (issue 14: the scan used to stop in the thin dry gap under it and read the bed).
  const double particles = surgeFront(sim.particles(), sim.constants().h), gauges = gaugedFront(sim);
  std::printf("front at t = %.3f s: particles %.3f m, level gauges %.3f m\n", sim.time(), particles, gauges);
  EXPECT_NEAR(gauges, particles, 2 * sc.dp);
}

}  // namespace

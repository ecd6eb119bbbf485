// VALIDATION §2: dam-break front against Martin & Moyce (1952).
#include <gtest/gtest.h>

#include <cmath>

#include "sphflume/gauges.hpp"
#include "sphflume/simulation.hpp"

namespace {

using namespace sph;


TEST(DamBreak, FrontFollowsMartinAndMoyce) {
  const Scene sc = readScene(SPHFLUME_SCENES "/dam_break.json");
  const double a = 0.25, g = 9.81;  // column width a, height 2a, as in the scene
  ASSERT_DOUBLE_EQ(sc.fluids[0].shape.max[0], a);
  ASSERT_DOUBLE_EQ(sc.fluids[0].shape.max[1], 2 * a);
  Simulation sim(sc, BackendChoice{"cpu", 0});
  const double T[] = {0.41, 0.84, 1.19, 1.43, 1.63, 1.82, 1.97, 2.20, 2.32, 2.50, 2.64, 2.82, 2.96};
  const double Z[] = {1.11, 1.23, 1.44, 1.67, 1.89, 2.11, 2.33, 2.56, 2.78, 3.00, 3.22, 3.44, 3.67};
  // The experiment's gate took a finite time to lift: compare experiment time T with
  // simulated time T - shift (VALIDATION §2's usual shift).
  const double shift = 0.175;
  double sumRel = 0.0;
  for (size_t k = 0; k < std::size(T); ++k) {
    sim.advanceTo((T[k] - shift) * std::sqrt(a / (2 * g)));
    const double z = surgeFront(sim.particles(), sim.constants().h) / a;
    sumRel += std::fabs(z - Z[k]) / Z[k];
    std::printf("T %.2f  Z_exp %.2f  Z_sph %.3f\n", T[k], Z[k], z);
  }
  EXPECT_LE(sumRel / std::size(T), 0.05);
  EXPECT_EQ(sim.fluidMass(), sim.initialFluidMass());
}

}  // namespace

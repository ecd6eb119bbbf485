// VALIDATION §1: still water in a closed tank stays still and hydrostatic.
#include <gtest/gtest.h>

#include <cmath>

#include "particle_checks.hpp"
#include "sphflume/simulation.hpp"

namespace {

using namespace sph;

// One 60 s run (VALIDATION §1's long quiet run, about 350 000 steps at dp = 0.025 m)
// serves all checks; every second it records the fastest fluid particle and any fluid
// particle through a wall.
class Hydrostatic : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(readScene(SPHFLUME_SCENES "/still_tank.json",
                                 {parseOverride("dp=0.025"), parseOverride("run.end_time=60")}));
    sim_ = new Simulation(*scene_, BackendChoice{"cpu", 0});
    for (int t = 1; t <= int(scene_->run.endTime); ++t) {
      sim_->advanceTo(t);
      maxSpeed_ = std::max(maxSpeed_, maxFluidSpeed(sim_->particles()));
      throughWalls_ += fluidOutsideTank(sim_->particles(), *scene_);
    }
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete scene_;
  }
  static Scene* scene_;
  static Simulation* sim_;
  static double maxSpeed_;
  static long throughWalls_;
  const double d = 0.5, rho0g = 1000.0 * 9.81;
};
Scene* Hydrostatic::scene_ = nullptr;
Simulation* Hydrostatic::sim_ = nullptr;
double Hydrostatic::maxSpeed_ = 0.0;
long Hydrostatic::throughWalls_ = 0;

// Probe pressures averaged over the last second of the run.
std::vector<double> settledProbeMeans(const Scene& sc, const SampleTable& t) {
  std::vector<double> mean(sc.probes.size(), 0.0);
  int n = 0;
  for (const auto& row : t.rows) {
    if (row[0] < sc.run.endTime - 1.0) continue;
    for (size_t p = 0; p < mean.size(); ++p) mean[p] += row[1 + sc.gauges.size() + p];
    ++n;
  }
  for (double& m : mean) m /= n;
  return mean;
}

TEST_F(Hydrostatic, PressureProfileAndBedPressureWithinOnePercent) {
  const std::vector<double> p = settledProbeMeans(*scene_, sim_->samples());
  // Each probe against rho0 g (d - z), to 1 % of the bed pressure.
  double sz = 0, sp = 0, szz = 0, szp = 0;
  for (size_t k = 0; k < p.size(); ++k) {
    const double z = scene_->probes[k].point[1];
    EXPECT_NEAR(p[k], rho0g * (d - z), 0.01 * rho0g * d) << scene_->probes[k].name;
    sz += z, sp += p[k], szz += z * z, szp += z * p[k];
  }
  // Bed pressure: the least-squares line through the probes, taken to z = 0 (the Shepard
  // probe itself is biased next to a wall, where its kernel sees fluid on one side only).
  const double n = double(p.size());
  const double slope = (n * szp - sz * sp) / (n * szz - sz * sz);
  const double bed = (sp - slope * sz) / n;
  EXPECT_NEAR(bed, rho0g * d, 0.01 * rho0g * d);
}

TEST_F(Hydrostatic, FreeSurfaceStaysFlatAtTheStillWaterDepth) {
  const auto& last = sim_->samples().rows.back();
  for (size_t g = 0; g < scene_->gauges.size(); ++g) {
    // Hydrostatic compression lowers the surface by d g d / (2 c0^2) = 0.6 mm; allow dp/10.
    EXPECT_NEAR(last[1 + g], d, 0.1 * scene_->dp) << scene_->gauges[g].name;
  }
}

TEST_F(Hydrostatic, NoParticleThroughAWallAndEveryParticleKept) {
  EXPECT_EQ(throughWalls_, 0);
  expectFluidIntact(fluidReport(*sim_));
}

TEST_F(Hydrostatic, StillWaterStaysStillForSixtySeconds) {
  // Residual currents, checked every second, under 1 % of the long-wave speed sqrt(g d).
  std::printf("fastest fluid particle over 60 s: %.5f m/s (1 %% of sqrt(g d) = %.5f m/s)\n", maxSpeed_,
              0.01 * std::sqrt(9.81 * d));
  EXPECT_LT(maxSpeed_, 0.01 * std::sqrt(9.81 * d));
}

}  // namespace

// VALIDATION §1: still water in a closed tank stays still and hydrostatic.
#include <gtest/gtest.h>

#include <cmath>

#include "sphflume/simulation.hpp"

namespace {

using namespace sph;

// One settled run serves all three checks.
class Hydrostatic : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(readScene(SPHFLUME_SCENES "/still_tank.json"));
    sim_ = new Simulation(*scene_, BackendChoice{"cpu", 0});
    sim_->advanceTo(scene_->run.endTime);
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete scene_;
  }
  static Scene* scene_;
  static Simulation* sim_;
  const double d = 0.5, rho0g = 1000.0 * 9.81;
};
Scene* Hydrostatic::scene_ = nullptr;
Simulation* Hydrostatic::sim_ = nullptr;

// Probe pressures averaged over the last second (after one second of settling).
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

TEST_F(Hydrostatic, NoParticleThroughAWallAndMassUnchanged) {
  const ParticleSet<2>& ps = sim_->particles();
  double maxSpeed = 0.0;
  for (size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] != kParticleFluid) continue;
    EXPECT_GT(ps.pos[i][0], 0.f);
    EXPECT_LT(ps.pos[i][0], 1.f);
    EXPECT_GT(ps.pos[i][1], 0.f);
    maxSpeed = std::max(maxSpeed, std::sqrt(double(dot(ps.vel[i], ps.vel[i]))));
  }
  EXPECT_EQ(sim_->fluidMass(), sim_->initialFluidMass());
  // Still water stays still: residual currents under 2 % of the long-wave speed sqrt(g d).
  EXPECT_LT(maxSpeed, 0.02 * std::sqrt(9.81 * d));
}

}  // namespace

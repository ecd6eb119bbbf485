// Gauge index: restricting it to the gauges' columns changes no digit; a still lattice reads
// its own depth.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sphflume/gauges.hpp"

namespace {

using namespace sph;

struct Lattice {
  std::vector<float> xz, rho, p;
  std::vector<uint8_t> fluid;
  ParticleView view(float mass) const {
    return {rho.size(), xz.data(), xz.data() + 1, 2, rho.data(), p.data(), fluid.data(), 1, mass};
  }
};

// Water of depth d over a bed of 3 layers, dp apart, with jittered densities; the water's
// layers from `lift` on (a dry gap of `gap` layers between them and those below).
Lattice stillWater(double dp, double d, double length, int lift = 0, int gap = 0) {
  Lattice l;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> jitter(-0.5f, 0.5f);
  for (int i = 0; i < int(length / dp); ++i)
    for (int k = -3; k < int(d / dp); ++k) {
      if (k >= lift && k < lift + gap) continue;
      l.xz.push_back(float((i + 0.5) * dp));
      l.xz.push_back(float((k + 0.5) * dp));
      l.rho.push_back(1000.f + jitter(rng));
      l.p.push_back(float(9810.0 * (d - (k + 0.5) * dp)));
      l.fluid.push_back(k >= 0);
    }
  return l;
}

TEST(Gauges, IndexKeptToTheGaugeColumnsGivesTheSameDigits) {
  const double dp = 0.02, h = 1.5 * dp;
  const Lattice l = stillWater(dp, 0.5, 2.0);
  const std::vector<double> xs{0.31, 0.9, 0.905, 1.77};
  const GaugeIndex all(l.view(0.4f), KernelKind::WendlandC2, h);
  const GaugeIndex kept(l.view(0.4f), KernelKind::WendlandC2, h, xs);
  for (double x : xs) {
    EXPECT_EQ(all.waterLevel(x, -0.1, 1.0), kept.waterLevel(x, -0.1, 1.0));
    EXPECT_EQ(all.probePressure(x, 0.2), kept.probePressure(x, 0.2));
  }
}

TEST(Gauges, StillLatticeReadsItsDepthAndHydrostaticPressure) {
  const double dp = 0.02, h = 1.5 * dp, d = 0.5;
  const Lattice l = stillWater(dp, d, 2.0);
  const GaugeIndex index(l.view(float(1000.0 * dp * dp)), KernelKind::WendlandC2, h);
  // The half-level of the volume fraction lies at the lattice's top edge, d, to a few
  // hundredths of dp (densities jitter by 0.05 %).
  EXPECT_NEAR(index.waterLevel(1.0, -0.1, 1.0), d, 0.05 * dp);
  // Away from the surface and the bed, Shepard interpolation of a linear field is exact
  // on a symmetric lattice neighbourhood up to float rounding.
  EXPECT_NEAR(index.probePressure(1.0, 0.25), 9810.0 * (d - 0.25), 1e-3 * 9810.0 * d);
}

// The dam break's tongue (issue 14): fast flow over the dynamic boundary rides with its
// lowest particles 1.5 dp above the bed instead of 0.5 dp, so c(z) dips below 1/2 in the
// thin gap between them. The level is the tongue's top, not the dry bed's.
TEST(Gauges, LiftedTongueReadsItsTop) {
  const double dp = 0.01, h = std::sqrt(2.0) * dp, top = 0.08;  // the dam-break scene's dp and h
  const Lattice l = stillWater(dp, top, 1.0, 0, 1);  // the first fluid layer missing: lowest at 1.5 dp
  const GaugeIndex index(l.view(float(1000.0 * dp * dp)), KernelKind::WendlandC2, h);
  EXPECT_NEAR(index.waterLevel(0.5, -0.05, 0.5), top, 0.05 * dp);
}

// A gap of the kernel support or more is air, not part of the column: a sheet of water
// thrown 2h above a surface is a splash, and the level stays the surface's.
TEST(Gauges, SheetMoreThanTheKernelSupportAboveTheSurfaceIsIgnored) {
  const double dp = 0.01, h = std::sqrt(2.0) * dp, d = 0.2;
  const int gapLayers = int(std::ceil(2.0 * h / dp)) + 1;  // 4 layers: the c gap exceeds 2h
  const Lattice l = stillWater(dp, d, 1.0, 10, gapLayers);
  const GaugeIndex index(l.view(float(1000.0 * dp * dp)), KernelKind::WendlandC2, h);
  EXPECT_NEAR(index.waterLevel(0.5, -0.05, 0.5), 10 * dp, 0.05 * dp);
}

}  // namespace

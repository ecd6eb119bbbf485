// The GPU's gauge and probe sums (core/cuda/device_sampling.hpp), checked on the CPU (runs in
// CI, no GPU): on a cell-sorted copy of a flume's particles, binned and then moved by up to
// the keep margin in x and z (the most a particle may stray before the backend sorts again),
// the level scan and the probe sums must give what GaugeIndex gives for the moved particles.
// The same terms over the same particles (distances in double on both sides), summed in
// another order: differences of ~1e-15 relative, except that GaugeIndex rounds a level's dx to
// float first (~1e-7 of the volume fraction, ~1e-7 h in the level). Allowed: 1e-4 dp and
// 1e-3 Pa plus 1e-6 of the pressure; one particle missed from the stencil changes a probe by
// a few percent and a level by a fraction of dp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "device_sampling.hpp"
#include "sphflume/gauges.hpp"
#include "sphflume/level_scan.hpp"
#include "sphflume/simulation.hpp"

namespace {

using namespace sph;
using namespace sph::cuda;

struct F2 {
  float x, y;
};
struct F4 {
  float x, y, z, w;
};

TEST(DeviceSampling, GaugesAndProbesMatchGaugeIndexAfterParticlesStray) {
  const Scene sc = readScene(std::string(SPHFLUME_SCENES) + "/breakwater_B_quick.json");
  const GeneratedScene g = generateParticles(sc);
  const BackendConfig<2> cfg = backendConfig(sc, g.constants, g.particles);
  const GridChoice gc = makeDeviceGrid(cfg.grid, cfg.physics.h, cfg.cuda.sortMargin);
  const ParticleSet<2>& ps0 = g.particles;
  const size_t n = ps0.size();

  // Bin at the generated positions (stable, by cell), as the backend's sort does.
  std::vector<unsigned> cell(n), order(n);
  for (size_t i = 0; i < n; ++i) cell[i] = gc.grid.cellOf(ps0.pos[i][0], ps0.pos[i][1]);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](unsigned a, unsigned b) { return cell[a] < cell[b]; });
  std::vector<unsigned> cellStart(size_t(gc.grid.numCells()) + 1, 0);
  for (size_t i = 0; i < n; ++i) ++cellStart[cell[i] + 1];
  std::partial_sum(cellStart.begin(), cellStart.end(), cellStart.begin());

  // Then every particle strays, fluid ones also change density, keeping to the widened cell.
  ParticleSet<2> ps = ps0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> stray(-gc.keepMargin, gc.keepMargin), drho(0.99f, 1.01f);
  for (size_t i = 0; i < n; ++i) {
    if (ps.type[i] == kParticleFluid) ps.rho[i] *= drho(rng);
    for (int tries = 0; tries < 10; ++tries) {
      const float x = ps0.pos[i][0] + stray(rng), z = ps0.pos[i][1] + stray(rng);
      if (!gc.grid.keeps(cell[i], x, z, gc.keepMargin)) continue;
      ps.pos[i] = {{x, z}};
      break;
    }
  }
  std::vector<F2> pos(n);
  std::vector<F4> vrp(n);
  for (size_t k = 0; k < n; ++k) {
    const unsigned i = order[k];
    pos[k] = {ps.pos[i][0], ps.pos[i][1]};
    vrp[k] = {0.f, 0.f, ps.type[i] == kParticleFluid ? ps.rho[i] : -ps.rho[i], 0.f};
  }
  const PhysicsParams<2>& p = cfg.physics;
  const SortedState<F2, F4> state{gc.grid, cellStart.data(), pos.data(), vrp.data(), 4.0 * p.h * p.h, p.mass, p.rho0, p.B};
  const auto kern = WendlandC2<2>::make(p.h);
  ASSERT_EQ(sc.physics.kernel, KernelKind::WendlandC2);

  std::vector<float> pressure(n);
  for (size_t i = 0; i < n; ++i) pressure[i] = pressureFromDensity(ps.rho[i], p.rho0, p.B);
  const ParticleSetView view(ps, pressure, p.mass);
  const GaugeIndex index(view.view(), sc.physics.kernel, g.constants.h);

  const double zMin = cfg.grid.origin[1], zMax = sc.domainMax[1], h = p.h;
  const int scan = levelScanCount(zMin, zMax, h);
  ASSERT_FALSE(sc.gauges.empty());
  for (const Gauge& gauge : sc.gauges) {
    LevelScan s(h);
    double level = NAN;
    for (int k = 0; k < scan; ++k)
      if (s.feed(levelScanHeight(k, zMin, zMax, h), volumeFractionAt(state, kern, gauge.x, levelScanHeight(k, zMin, zMax, h)), zMax, level)) break;
    const double host = index.waterLevel(gauge.x, zMin, zMax);
    ASSERT_TRUE(std::isfinite(host)) << gauge.name;
    EXPECT_NEAR(level, host, 1e-4 * sc.dp) << gauge.name;
  }
  size_t wet = 0, dry = 0;
  for (const Probe& probe : sc.probes) {
    const ShepardPressure sum = probeSumsAt(state, kern, probe.point[0], probe.point[1]);
    const double host = index.probePressure(probe.point[0], probe.point[1]);
    ASSERT_EQ(!sum.dry(), std::isfinite(host)) << probe.name;
    if (sum.dry()) {
      ++dry;
      continue;
    }
    ++wet;
    EXPECT_NEAR(sum.value(), host, 1e-3 + 1e-6 * std::fabs(host)) << probe.name;
  }
  EXPECT_GT(wet, 10u);  // probes below the surface, on the plates' faces
  EXPECT_GT(dry, 0u);   // and some above it, where NaN is the answer
}

}  // namespace

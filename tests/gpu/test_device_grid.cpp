// The CUDA backend's neighbour-search argument, checked on the CPU (runs in CI, no GPU): with
// the backend's grid (device_grid.hpp) and its sort-skipping rule, the stencil of every
// particle still contains the binned cell of every neighbour within 2h.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "device_grid.hpp"
#include "sphflume/backend.hpp"
#include "sphflume/kernels.hpp"

namespace {

using namespace sph;
using namespace sph::cuda;

// The configuration's grid as Simulation builds it for a box [0, 1.6] x [0, 0.8].
CellGrid<2> configGrid(double h) {
  CellGrid<2> g{};
  const double cell = skinRadius(h);
  g.invCell = float(1.0 / cell);
  const double lo[2] = {0.0, 0.0}, hi[2] = {1.6, 0.8};
  for (int d = 0; d < 2; ++d) {
    g.origin[d] = float(lo[d] - cell);
    g.dims[d] = int(std::ceil((hi[d] - lo[d]) / cell)) + 3;
  }
  return g;
}

bool inStencil(const DeviceGrid& g, float xi, float zi, unsigned cellJ) {
  int cx, cz, lo, hi;
  g.coords(xi, zi, cx, cz);
  g.stencilX(cx, lo, hi);
  const int jx = int(cellJ % unsigned(g.nx)), jz = int(cellJ / unsigned(g.nx));
  return jz >= cz - 1 && jz <= cz + 1 && jx >= lo && jx <= hi;
}

// Particle j is binned at rj0, strays to rj1 (the state the corrector checks), then the next
// predictor moves it by up to h skin (dt |v| / 2). Every i within 2h of j, at either state,
// must see j's binned cell in its stencil. Returns the number of misses.
long misses(float keepMargin, long trials, unsigned seed, long* kept) {
  const float h = 0.01f;
  const GridChoice gc = makeDeviceGrid(configGrid(h), h, CudaOptions{}.sortMargin);
  const DeviceGrid& g = gc.grid;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> ux(0.05f, 1.55f), uz(0.05f, 0.75f), u01(0.f, 1.f), stray(-0.4f * h, 0.4f * h);
  long miss = 0;
  *kept = 0;
  for (long t = 0; t < trials; ++t) {
    const float xj0 = ux(rng), zj0 = uz(rng);
    const unsigned cellJ = g.cellOf(xj0, zj0);
    const float xj1 = xj0 + stray(rng), zj1 = zj0 + stray(rng);
    if (!g.keeps(cellJ, xj1, zj1, keepMargin)) continue;  // the corrector would ask for a sort
    ++*kept;
    const float a = 2.f * float(kPi) * u01(rng), s = h * kNeighbourSkin * u01(rng);
    const float xj2 = xj1 + s * std::cos(a), zj2 = zj1 + s * std::sin(a);
    for (int state = 0; state < 2; ++state) {
      const float xj = state ? xj2 : xj1, zj = state ? zj2 : zj1;
      // i within 2h of j, biased to the rim where misses would happen
      const float b = 2.f * float(kPi) * u01(rng), r = 2.f * h * std::sqrt(u01(rng)) * 0.999999f;
      const float xi = xj + r * std::cos(b), zi = zj + r * std::sin(b);
      if (!inStencil(g, xi, zi, cellJ)) ++miss;
    }
  }
  return miss;
}

// The worst case, placed deliberately: j binned at a cell's edge, strayed `keep` beyond it
// along an axis, moved a further h skin by the next half step, and i at the rim of j's
// support in the same direction.
long worstCaseMisses(float keep, float halfStep) {
  const float h = 0.01f;
  const DeviceGrid g = makeDeviceGrid(configGrid(h), h, CudaOptions{}.sortMargin).grid;
  long miss = 0;
  for (int cz = 2; cz < g.nz - 3; ++cz)
    for (int cx = 4; cx < g.nx - 5; cx += 3) {
      const unsigned cellJ = unsigned(cz * g.nx + cx);
      const float x0 = g.ox + cx * g.cellX, z0 = g.oz + cz * g.cellZ;
      const float ex[4] = {x0 + g.cellX * 0.999f, x0 + g.cellX * 0.001f, x0 + 0.5f * g.cellX, x0 + 0.5f * g.cellX};
      const float ez[4] = {z0 + 0.5f * g.cellZ, z0 + 0.5f * g.cellZ, z0 + g.cellZ * 0.999f, z0 + g.cellZ * 0.001f};
      const float dx[4] = {1, -1, 0, 0}, dz[4] = {0, 0, 1, -1};
      for (int d = 0; d < 4; ++d) {
        // to the edge of the widened cell (just inside: the corrector's check passes)
        const float edgeX = dx[d] > 0 ? x0 + g.cellX + keep : dx[d] < 0 ? x0 - keep : ex[d];
        const float edgeZ = dz[d] > 0 ? z0 + g.cellZ + keep : dz[d] < 0 ? z0 - keep : ez[d];
        const float xj1 = edgeX - dx[d] * 1e-6f, zj1 = edgeZ - dz[d] * 1e-6f;
        if (!g.keeps(cellJ, xj1, zj1, keep)) continue;
        const float xj2 = xj1 + dx[d] * halfStep, zj2 = zj1 + dz[d] * halfStep;
        const float xi = xj2 + dx[d] * 2.f * h * 0.99999f, zi = zj2 + dz[d] * 2.f * h * 0.99999f;
        miss += !inStencil(g, xi, zi, cellJ);
      }
    }
  return miss;
}

TEST(DeviceGrid, WorstCaseStrayIsStillFound) {
  const float h = 0.01f;
  const GridChoice gc = makeDeviceGrid(configGrid(h), h, CudaOptions{}.sortMargin);
  // The half step the host allows (dt |v| <= 2h skin), plus the third kept for moving walls.
  EXPECT_EQ(worstCaseMisses(gc.keepMargin, 1.5f * h * kNeighbourSkin), 0);
  // Sharp: a check looser by 0.1 h than the backend's misses neighbours.
  EXPECT_GT(worstCaseMisses(gc.keepMargin + 0.1f * h, 1.5f * h * kNeighbourSkin), 0);
}

TEST(DeviceGrid, SortSkippingNeverLosesANeighbour) {
  const float h = 0.01f;
  const GridChoice gc = makeDeviceGrid(configGrid(h), h, CudaOptions{}.sortMargin);
  ASSERT_GT(gc.keepMargin, 0.f);
  // Same reach as the 3x3 stencil of cells L: kSplitX cells of L / kSplitX.
  EXPECT_NEAR(gc.grid.cellX * kSplitX, gc.grid.cellZ, 1e-7f);
  long kept = 0;
  EXPECT_EQ(misses(gc.keepMargin, 2000000, 1u, &kept), 0);
  EXPECT_GT(kept, 100000);  // the test exercised strays that keep the order
}

TEST(DeviceGrid, TheCheckIsWhatKeepsItCorrect) {
  // Control: accept strays up to 0.4 h without sorting, and neighbours are missed.
  long kept = 0;
  EXPECT_GT(misses(1.f, 200000, 2u, &kept), 0);
}

TEST(DeviceGrid, CellsAndStencilRowsLikeCellGrid) {
  const float h = 0.01f;
  const DeviceGrid g = makeDeviceGrid(configGrid(h), h, CudaOptions{}.sortMargin).grid;
  // x fastest; clamped outside; stencil rows clamped at the grid's edges.
  EXPECT_EQ(g.cellOf(g.ox + 0.5f * g.cellX, g.oz + 1.5f * g.cellZ), unsigned(g.nx));
  EXPECT_EQ(g.cellOf(-10.f, -10.f), 0u);
  EXPECT_EQ(g.cellOf(10.f, 10.f), unsigned(g.numCells() - 1));
  int lo, hi;
  g.stencilX(0, lo, hi);
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, kSplitX);
  g.stencilX(g.nx - 1, lo, hi);
  EXPECT_EQ(lo, g.nx - 1 - kSplitX);
  EXPECT_EQ(hi, g.nx - 1);
  // The grid covers the configuration's.
  const CellGrid<2> c = configGrid(h);
  EXPECT_GE(g.nx * g.cellX, c.dims[0] / c.invCell);
  EXPECT_GE(g.nz * g.cellZ, c.dims[1] / c.invCell);
}

}  // namespace

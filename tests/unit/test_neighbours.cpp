// Cell-linked list against brute force on random particle sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "sphflume/cell_list.hpp"

namespace {

using namespace sph;

TEST(CellList, FindsExactlyTheBruteForceNeighbours) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 5; ++trial) {
    const float h = 0.01f + 0.01f * trial, support = 2.f * h;
    std::uniform_real_distribution<float> ux(-0.3f, 1.7f), uz(0.f, 0.6f);
    std::vector<Vec<2>> pos(3000);
    for (auto& p : pos) p = {ux(rng), uz(rng)};
    CellGrid<2> grid{};
    const float cell = support * (1.f + kNeighbourSkin);
    grid.origin = {-0.3f - cell, -cell};
    grid.invCell = 1.f / cell;
    grid.dims[0] = int(2.f / cell) + 3;
    grid.dims[1] = int(0.6f / cell) + 3;

    CellList<2> list;
    list.build(pos.data(), pos.size(), grid);
    std::vector<Vec<2>> sorted(pos.size());
    for (size_t k = 0; k < pos.size(); ++k) sorted[k] = pos[list.order[k]];
    // Cells really are sorted and every particle is counted once.
    ASSERT_EQ(list.cellStart.back(), pos.size());
    for (size_t k = 1; k < sorted.size(); ++k) ASSERT_LE(grid.cellOf(sorted[k - 1]), grid.cellOf(sorted[k]));

    for (size_t a = 0; a < sorted.size(); a += 7) {
      std::set<unsigned> viaCells, brute;
      forEachCandidate(grid, list.cellStart.data(), sorted[a], [&](unsigned j) {
        const Vec<2> d = sorted[a] - sorted[j];
        if (j != a && dot(d, d) < support * support) viaCells.insert(j);
      });
      for (size_t j = 0; j < sorted.size(); ++j) {
        const Vec<2> d = sorted[a] - sorted[j];
        if (j != a && dot(d, d) < support * support) brute.insert(unsigned(j));
      }
      ASSERT_EQ(viaCells, brute) << "trial " << trial << ", particle " << a;
    }
  }
}

TEST(CellList, ParticlesOutsideTheGridAreClampedIntoEdgeCells) {
  CellGrid<2> grid{};
  grid.origin = {0.f, 0.f};
  grid.invCell = 10.f;
  grid.dims[0] = 4;
  grid.dims[1] = 3;
  EXPECT_EQ(grid.cellOf(Vec<2>{-5.f, -5.f}), 0);
  EXPECT_EQ(grid.cellOf(Vec<2>{5.f, 5.f}), grid.numCells() - 1);
}

}  // namespace

#pragma once
// The CUDA backend's cell grid. Plain C++ with SPH_HD (no CUDA types), so the CPU tests check
// its neighbour-coverage argument too (tests/gpu/test_device_grid.cpp).
#include <cmath>

#include "sphflume/cell_grid.hpp"

namespace sph::cuda {

#ifndef SPHFLUME_SPLIT_X
#define SPHFLUME_SPLIT_X 3
#endif
constexpr int kSplitX = SPHFLUME_SPLIT_X;

// Cells L = 2h (1 + skin + margin) high in z and L / kSplitX wide in x, numbered x fastest like
// CellGrid. The stencil is 2 kSplitX + 1 cells in x by 3 in z, so it still reaches L around a
// particle in each direction, but covers (2 kSplitX + 1) / (3 kSplitX) of the 3x3 stencil's
// area: 7/9 with kSplitX = 3, i.e. 22 % fewer candidates per particle. Each stencil row is one
// contiguous range of the particles sorted by cell.
struct DeviceGrid {
  float ox, oz, cellX, cellZ, invCellX, invCellZ;
  int nx, nz;
  SPH_HD int numCells() const { return nx * nz; }
  // Clamped to the grid, as CellGrid::coords.
  SPH_HD void coords(float x, float z, int& cx, int& cz) const {
    cx = int((x - ox) * invCellX);
    cx = cx < 0 ? 0 : (cx >= nx ? nx - 1 : cx);
    cz = int((z - oz) * invCellZ);
    cz = cz < 0 ? 0 : (cz >= nz ? nz - 1 : cz);
  }
  SPH_HD unsigned cellOf(float x, float z) const {
    int cx, cz;
    coords(x, z, cx, cz);
    return static_cast<unsigned>(cz * nx + cx);
  }
  // The x cells of the stencil around cell column cx (rows are cz - 1 .. cz + 1).
  SPH_HD void stencilX(int cx, int& lo, int& hi) const {
    lo = cx - kSplitX < 0 ? 0 : cx - kSplitX;
    hi = cx + kSplitX >= nx ? nx - 1 : cx + kSplitX;
  }
  // Whether (x, z) lies within cell `cell` widened by `keep` on every side.
  SPH_HD bool keeps(unsigned cell, float x, float z, float keep) const {
    const int bx = static_cast<int>(cell % static_cast<unsigned>(nx));
    const int bz = static_cast<int>(cell / static_cast<unsigned>(nx));
    const float x0 = ox + bx * cellX, z0 = oz + bz * cellZ;
    return x >= x0 - keep && x <= x0 + cellX + keep && z >= z0 - keep && z <= z0 + cellZ + keep;
  }
};

// The grid for a configuration whose own grid has cells of 2h (1 + skin) (Simulation's), and
// how far a particle may stray from the cell it was binned into before the next step must
// sort: a neighbour is missed only if the binned cell of j is outside i's stencil, which needs
// |r_i - r_j,binned| > L in x or z; |r_i - r_j| < 2h, so j may stray by L - 2h. The corrector
// checks the state at t^n+1 against L - 2h - 1.5 h skin, leaving the next predictor's half
// step (dt |v| / 2 <= h skin, the host's limit) and a third of it again for moving walls and
// rounding. keepMargin <= 0 means the margin is too small: sort every step.
struct GridChoice {
  DeviceGrid grid;
  float keepMargin;
};

inline GridChoice makeDeviceGrid(const CellGrid<2>& cfg, float h, float margin) {
  GridChoice g{};
  const float oldCell = 1.f / cfg.invCell;
  const float cell = 2.f * h * (1.f + kNeighbourSkin + margin);
  g.grid.ox = cfg.origin[0];
  g.grid.oz = cfg.origin[1];
  g.grid.cellZ = cell;
  g.grid.cellX = cell / float(kSplitX);
  g.grid.invCellX = 1.f / g.grid.cellX;
  g.grid.invCellZ = 1.f / g.grid.cellZ;
  g.grid.nx = int(std::ceil(cfg.dims[0] * oldCell / g.grid.cellX)) + 1;
  g.grid.nz = int(std::ceil(cfg.dims[1] * oldCell / g.grid.cellZ)) + 1;
  g.keepMargin = cell - 2.f * h - 1.5f * h * kNeighbourSkin;
  return g;
}

}  // namespace sph::cuda

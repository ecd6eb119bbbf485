#pragma once
// Uniform grid of cubic cells for the cell-linked neighbour list. Cells are numbered with x
// fastest, so the 3 cells of a stencil row are contiguous after sorting by cell and a
// stencil is 3^(D-1) contiguous index ranges.
#include "hostdevice.hpp"
#include "vec.hpp"

namespace sph {

// A cell is slightly larger than the support 2h, so one binning per time step stays valid
// for both force evaluations as long as no pair closes in by more than the skin in a step
// (the time step enforces dt * max|v| <= kNeighbourSkin * 2h).
constexpr float kNeighbourSkin = 0.05f;

// The reach that covers every pair of a step: the support 2h plus the skin. The CPU's cells
// are this wide and its neighbour lists keep candidates within it.
SPH_HD double skinRadius(double h) { return 2.0 * h * (1.0 + kNeighbourSkin); }

template <int D>
struct CellGrid {
  Vec<D> origin;
  float invCell;
  int dims[D];

  SPH_HD int numCells() const {
    int n = 1;
    for (int d = 0; d < D; ++d) n *= dims[d];
    return n;
  }
  // Cell coordinates of a position, clamped to the grid (callers flag particles outside it).
  SPH_HD void coords(const Vec<D>& r, int c[D]) const {
    for (int d = 0; d < D; ++d) {
      int k = int((r[d] - origin[d]) * invCell);
      k = k < 0 ? 0 : (k >= dims[d] ? dims[d] - 1 : k);
      c[d] = k;
    }
  }
  SPH_HD int linear(const int c[D]) const {
    int idx = 0;
    for (int d = D - 1; d >= 0; --d) idx = idx * dims[d] + c[d];
    return idx;
  }
  SPH_HD int cellOf(const Vec<D>& r) const {
    int c[D];
    coords(r, c);
    return linear(c);
  }
  // Calls visit(begin, end) for each contiguous row of the 3^D stencil around cell c, where
  // [begin, end) indexes particles sorted by cell and cellStart has numCells()+1 entries.
  template <class Visit>
  SPH_HD void forEachStencilRow(const int c[D], const unsigned* cellStart, Visit&& visit) const {
    constexpr int rows = D == 2 ? 3 : 9;
    for (int row = 0; row < rows; ++row) {
      int cc[D];
      int code = row;
      bool inside = true;
      for (int d = 1; d < D; ++d) {
        cc[d] = c[d] + (code % 3) - 1;
        code /= 3;
        inside = inside && cc[d] >= 0 && cc[d] < dims[d];
      }
      if (!inside) continue;
      cc[0] = c[0] > 0 ? c[0] - 1 : 0;
      const int first = linear(cc);
      cc[0] = c[0] + 1 < dims[0] ? c[0] + 1 : dims[0] - 1;
      const int last = linear(cc);
      visit(cellStart[first], cellStart[last + 1]);
    }
  }
};

}  // namespace sph

#pragma once
// Cell-linked list built by a counting sort: O(N) binning into the cells of a CellGrid,
// giving the order that sorts particles by cell and the start of each cell in that order.
#include <vector>

#include "cell_grid.hpp"

namespace sph {

template <int D>
struct CellList {
  std::vector<unsigned> cellOf;     // cell of each particle (input order)
  std::vector<unsigned> order;      // order[k]: input index of the k-th particle sorted by cell
  std::vector<unsigned> cellStart;  // numCells + 1 offsets into the sorted order

  void build(const Vec<D>* pos, size_t n, const CellGrid<D>& grid) {
    cellOf.resize(n);
    order.resize(n);
    cellStart.assign(size_t(grid.numCells()) + 1, 0u);
    for (size_t i = 0; i < n; ++i) {
      cellOf[i] = unsigned(grid.cellOf(pos[i]));
      ++cellStart[cellOf[i] + 1];
    }
    for (size_t c = 1; c < cellStart.size(); ++c) cellStart[c] += cellStart[c - 1];
    cursor_.assign(cellStart.begin(), cellStart.end() - 1);
    for (size_t i = 0; i < n; ++i) order[cursor_[cellOf[i]]++] = unsigned(i);
  }

 private:
  std::vector<unsigned> cursor_;
};

// Calls visit(j) for every particle j (an index into the cell-sorted arrays) in the
// stencil of position r; the caller applies the distance cut.
template <int D, class Visit>
SPH_HD void forEachCandidate(const CellGrid<D>& grid, const unsigned* cellStart, const Vec<D>& r, Visit&& visit) {
  int c[D];
  grid.coords(r, c);
  grid.forEachStencilRow(c, cellStart, [&](unsigned begin, unsigned end) {
    for (unsigned j = begin; j < end; ++j) visit(j);
  });
}

}  // namespace sph

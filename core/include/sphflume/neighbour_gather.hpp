#pragma once
// The CPU backend's candidate filter: the particles of a stencil within a radius, appended to
// a list without a branch per candidate. In a developed flow whether a candidate lies inside
// the radius is a coin toss for the branch predictor; at rest, on a lattice, it is a pattern
// it learns. The branch made the first force evaluation 70 % dearer per step in a developed
// flume than at rest, on 5 % more pairs (tests/bench/NOTES.md, 2026-12-18).
#include <algorithm>
#include <vector>

#include "cell_grid.hpp"

namespace sph {

// Writes, from list[end] on, every j of the stencil of r with |r - pos[j]|^2 < radius2 (or NaN:
// a non-finite position reaches the sums and its fault, as a branch's "skip if >=" let it) and
// keep(j), in forEachCandidate's order, and returns the new end. list grows as needed and
// never shrinks: its size is room, not a count. keep must not branch either (use & and |).
template <int D, class Keep>
size_t appendWithin(const CellGrid<D>& grid, const unsigned* cellStart, const Vec<D>* pos, const Vec<D>& r,
                    float radius2, Keep&& keep, std::vector<unsigned>& list, size_t end) {
  int c[D];
  grid.coords(r, c);
  grid.forEachStencilRow(c, cellStart, [&](unsigned begin, unsigned stop) {
    const size_t need = end + (stop - begin);
    if (list.size() < need) list.resize(std::max(2 * list.size(), need));
    unsigned* out = list.data();
    for (unsigned j = begin; j < stop; ++j) {
      const Vec<D> d = r - pos[j];
      out[end] = j;
      end += size_t(!(dot(d, d) >= radius2)) & size_t(keep(j));
    }
  });
  return end;
}

// Copies the entries j of list[0, count) with |r - pos[j]|^2 < radius2 (or NaN) to within, in
// order and without a branch each, and returns how many there are.
template <int D>
unsigned keepWithin(const unsigned* list, unsigned count, const Vec<D>* pos, const Vec<D>& r, float radius2,
                    std::vector<unsigned>& within) {
  if (within.size() < count) within.resize(count);
  unsigned kept = 0;
  for (unsigned k = 0; k < count; ++k) {
    const Vec<D> d = r - pos[list[k]];
    within[kept] = list[k];
    kept += unsigned(!(dot(d, d) >= radius2));
  }
  return kept;
}

}  // namespace sph

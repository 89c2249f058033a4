// The paper's LPOCA binning (theory.md §2.6): a regular grid of cubic cells; each item gets the
// linear code of its cell; items sorted by code so that a cell is a contiguous range. Used to
// sort owned particles in memory and by every cell-based search (SPH neighbours, contact).
#pragma once

#include "core/Views.hpp"

namespace shrike {

struct CellGrid {
  double lo[3] = {0, 0, 0};
  double cell = 1;
  int n[3] = {1, 1, 1};
  long long numCells() const { return (long long)n[0] * n[1] * n[2]; }
  KOKKOS_INLINE_FUNCTION int coord(double x, int d) const {
    const double f = (x - lo[d]) / cell;
    if (!(f >= 0)) return 0;  // also NaN: binned somewhere; the fault checks report it
    return f >= n[d] ? n[d] - 1 : int(f);
  }
  KOKKOS_INLINE_FUNCTION int code(int cx, int cy, int cz) const {
    return (cz * n[1] + cy) * n[0] + cx;
  }
};

struct CellBins {
  CellGrid grid;
  IntView cellStart;  // numCells + 1 offsets into items
  IntView items;      // item indices sorted by cell code (stable: by index within a cell)
  IntView cellOf;     // cell code of each item
};

// Bins items [0, n) of `x` into cells of at least `cellSize`. The grid spans the items'
// bounding box; when that would need more than `maxCellsPerItem` cells per item (a far outlier),
// the cells are enlarged: correctness is kept, only the search gets slower.
CellBins binItems(const Vec3View& x, int n, double cellSize, double maxCellsPerItem = 8.0);

}  // namespace shrike

#include "core/CellGrid.hpp"

#include <cmath>
#include <vector>

namespace shrike {

CellBins binItems(const Vec3View& x, int n, double cellSize, double maxCellsPerItem) {
  CellBins b;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  if (n > 0) {
    for (int d = 0; d < 3; ++d) {
      double mn = 0, mx = 0;
      Kokkos::parallel_reduce(
          "shrike::cell_grid_bounds", RangePolicy(0, n),
          KOKKOS_LAMBDA(int i, double& a, double& z) {
            a = x(i, d) < a ? x(i, d) : a;
            z = x(i, d) > z ? x(i, d) : z;
          },
          Kokkos::Min<double>(mn), Kokkos::Max<double>(mx));
      lo[d] = mn, hi[d] = mx;
      if (!std::isfinite(mx - mn)) lo[d] = hi[d] = 0;  // an infinite position: one cell wide
    }
  }
  double cell = cellSize > 0 ? cellSize : 1.0;
  const double maxCells = std::max(1000.0, maxCellsPerItem * n);
  // Counted in double: a diverging run can spread items over 1e26 cells, which overflows any
  // integer count (and crashed here rather than reaching the non-finite check).
  for (;;) {
    double total = 1;
    for (int d = 0; d < 3; ++d) total *= std::floor((hi[d] - lo[d]) / cell) + 1;
    if (total <= maxCells) break;
    cell *= 1.25;
  }
  b.grid.cell = cell;
  for (int d = 0; d < 3; ++d) {
    b.grid.lo[d] = lo[d];
    b.grid.n[d] = int(std::floor((hi[d] - lo[d]) / cell)) + 1;
  }
  const int nc = int(b.grid.numCells());
  const CellGrid g = b.grid;
  b.cellOf = IntView("cells.cellOf", n);
  b.cellStart = IntView("cells.start", nc + 1);
  b.items = IntView("cells.items", n);
  auto cellOf = b.cellOf;
  auto start = b.cellStart;
  auto items = b.items;
  Kokkos::parallel_for(
      "shrike::cell_code", RangePolicy(0, n), KOKKOS_LAMBDA(int i) {
        const int c = g.code(g.coord(x(i, 0), 0), g.coord(x(i, 1), 1), g.coord(x(i, 2), 2));
        cellOf(i) = c;
        Kokkos::atomic_increment(&start(c + 1));
      });
  Kokkos::parallel_scan(
      "shrike::cell_offsets", RangePolicy(0, nc + 1), KOKKOS_LAMBDA(int c, int& sum, bool final) {
        const int v = start(c);
        sum += v;
        if (final) start(c) = sum;
      });
  // A stable fill (item order within a cell follows the index), so results are deterministic.
  // Serial here; a parallel backend would use Kokkos::BinSort on cellOf instead.
  auto hStart = Kokkos::create_mirror_view_and_copy(HostSpace(), start);
  auto hCell = Kokkos::create_mirror_view_and_copy(HostSpace(), cellOf);
  auto hItems = Kokkos::create_mirror_view(items);
  std::vector<int> fill(hStart.data(), hStart.data() + nc);
  for (int i = 0; i < n; ++i) hItems(fill[size_t(hCell(i))]++) = i;
  Kokkos::deep_copy(items, hItems);
  return b;
}

}  // namespace shrike

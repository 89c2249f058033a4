#include "modules/sph/NeighbourList.hpp"

#include "core/CellGrid.hpp"
#include "modules/sph/Kernel.hpp"

namespace shrike {

namespace {
// Fills offsets from per-centre counts and allocates the list.
void allocate(NeighbourList& nl, const IntView& counts, int n) {
  nl.numCentres = n;
  nl.offsets = IntView("neighbours.offsets", n + 1);
  auto off = nl.offsets;
  int total = 0;
  Kokkos::parallel_scan(
      "shrike::neighbour_offsets", RangePolicy(0, n),
      KOKKOS_LAMBDA(int i, int& sum, bool final) {
        if (final) off(i) = sum;
        sum += counts(i);
        if (final && i == n - 1) off(n) = sum;
      },
      total);
  nl.list = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "neighbours.list"), total);
}

// The list of the pairs `visit(i, emit)` emits for each centre: a counting pass, the offsets,
// then a filling pass (no cap on neighbours, no atomics).
template <class Visit>
NeighbourList listFrom(const Visit& visit, int numCentres) {
  IntView counts("neighbours.counts", numCentres);
  Kokkos::parallel_for(
      "shrike::neighbour_count", RangePolicy(0, numCentres), KOKKOS_LAMBDA(int i) {
        int n = 0;
        visit(i, [&](int) { ++n; });
        counts(i) = n;
      });
  NeighbourList nl;
  allocate(nl, counts, numCentres);
  auto off = nl.offsets;
  auto list = nl.list;
  Kokkos::parallel_for(
      "shrike::neighbour_fill", RangePolicy(0, numCentres), KOKKOS_LAMBDA(int i) {
        int p = off(i);
        visit(i, [&](int k) { list(p++) = k; });
      });
  return nl;
}
}  // namespace

NeighbourList buildNeighbourList(const Vec3View& x, const ScalarView& h, int numCentres,
                                 int numItems, double hMargin, double skin, bool half) {
  double hmax = 0, hmin = 0;
  Kokkos::parallel_reduce(
      "shrike::neighbour_hrange", RangePolicy(0, numItems),
      KOKKOS_LAMBDA(int i, double& mx, double& mn) {
        mx = h(i) > mx ? h(i) : mx;
        mn = h(i) < mn ? h(i) : mn;
      },
      Kokkos::Max<double>(hmax), Kokkos::Min<double>(hmin));
  hmax = hmax > 0 ? hmax : 0.0;
  hmin = hmin < hmax ? hmin : hmax;
  const double f = CubicSpline::kSupport * (1 + hMargin);
  // Cells of the smallest pair range: with uniform h that is the paper's 2 h_max grid and the
  // 27-cell stencil; with mixed h (a density jump) each particle widens its stencil to the
  // largest h around it instead of every particle searching the largest range.
  const CellBins bins = binItems(x, numItems, f * hmin + skin);
  const CellGrid g = bins.grid;
  auto start = bins.cellStart;
  auto items = bins.items;
  auto cellOf = bins.cellOf;
  const int nc = int(g.numCells());
  ScalarView hCell("neighbours.hcell", nc);
  Kokkos::parallel_for(
      "shrike::neighbour_cell_h", RangePolicy(0, nc), KOKKOS_LAMBDA(int c) {
        double m = 0;
        for (int s = start(c); s < start(c + 1); ++s) m = h(items(s)) > m ? h(items(s)) : m;
        hCell(c) = m;
      });
  const double cell = g.cell;

  auto visit = [=] KOKKOS_FUNCTION(int i, auto&& emit) {
    const int c = cellOf(i);
    const int cx = c % g.n[0], cy = (c / g.n[0]) % g.n[1], cz = c / (g.n[0] * g.n[1]);
    // Stencil radius in cells: grown until it covers f max(h_i, h of every cell inside) + skin.
    double H = h(i);
    int r = 1;
    for (int it = 0; it < 8; ++it) {
      const int need = int(kmath::ceil((f * H + skin) / cell));
      const int rr = need > 1 ? need : 1;
      if (rr <= r && it > 0) break;
      r = rr;
      for (int z = cz - r; z <= cz + r; ++z) {
        if (z < 0 || z >= g.n[2]) continue;
        for (int y = cy - r; y <= cy + r; ++y) {
          if (y < 0 || y >= g.n[1]) continue;
          for (int xx = cx - r; xx <= cx + r; ++xx) {
            if (xx < 0 || xx >= g.n[0]) continue;
            const double hc = hCell(g.code(xx, y, z));
            H = hc > H ? hc : H;
          }
        }
      }
    }
    for (int z = cz - r; z <= cz + r; ++z) {
      if (z < 0 || z >= g.n[2]) continue;
      for (int y = cy - r; y <= cy + r; ++y) {
        if (y < 0 || y >= g.n[1]) continue;
        for (int xx = cx - r; xx <= cx + r; ++xx) {
          if (xx < 0 || xx >= g.n[0]) continue;
          const int cc = g.code(xx, y, z);
          for (int s = start(cc); s < start(cc + 1); ++s) {
            const int k = items(s);
            if (k == i || (half && k < i)) continue;
            const double rx = x(i, 0) - x(k, 0), ry = x(i, 1) - x(k, 1), rz = x(i, 2) - x(k, 2);
            const double cut = f * (h(i) > h(k) ? h(i) : h(k)) + skin;
            if (rx * rx + ry * ry + rz * rz < cut * cut) emit(k);
          }
        }
      }
    }
  };
  return listFrom(visit, numCentres);
}

NeighbourList bruteForceNeighbourList(const Vec3View& x, const ScalarView& h, int numCentres,
                                      int numItems, double hMargin, double skin, bool half) {
  const double f = CubicSpline::kSupport * (1 + hMargin);
  auto visit = [=] KOKKOS_FUNCTION(int i, auto&& emit) {
    for (int k = 0; k < numItems; ++k) {
      if (k == i || (half && k < i)) continue;
      const double rx = x(i, 0) - x(k, 0), ry = x(i, 1) - x(k, 1), rz = x(i, 2) - x(k, 2);
      const double cut = f * (h(i) > h(k) ? h(i) : h(k)) + skin;
      if (rx * rx + ry * ry + rz * rz < cut * cut) emit(k);
    }
  };
  return listFrom(visit, numCentres);
}

}  // namespace shrike

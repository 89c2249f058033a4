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
}  // namespace

NeighbourList buildNeighbourList(const Vec3View& x, const ScalarView& h, int numCentres,
                                 int numItems, double hMargin, double skin) {
  double hmax = 0;
  Kokkos::parallel_reduce(
      "shrike::neighbour_hmax", RangePolicy(0, numItems),
      KOKKOS_LAMBDA(int i, double& m) { m = h(i) > m ? h(i) : m; }, Kokkos::Max<double>(hmax));
  hmax = hmax > 0 ? hmax : 0.0;
  const double f = CubicSpline::kSupport * (1 + hMargin);
  const CellBins bins = binItems(x, numItems, f * hmax + skin);
  const CellGrid g = bins.grid;
  auto start = bins.cellStart;
  auto items = bins.items;
  auto cellOf = bins.cellOf;

  // Two passes over the 27 cells around each centre: count, then fill.
  auto visit = [=] KOKKOS_FUNCTION(int i, auto&& emit) {
    const int c = cellOf(i);
    const int cx = c % g.n[0], cy = (c / g.n[0]) % g.n[1], cz = c / (g.n[0] * g.n[1]);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= g.n[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= g.n[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = cx + dx;
          if (xx < 0 || xx >= g.n[0]) continue;
          const int cc = g.code(xx, y, z);
          for (int s = start(cc); s < start(cc + 1); ++s) {
            const int k = items(s);
            if (k == i) continue;
            const double rx = x(i, 0) - x(k, 0), ry = x(i, 1) - x(k, 1), rz = x(i, 2) - x(k, 2);
            const double cut = f * (h(i) > h(k) ? h(i) : h(k)) + skin;
            if (rx * rx + ry * ry + rz * rz < cut * cut) emit(k);
          }
        }
      }
    }
  };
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

NeighbourList bruteForceNeighbourList(const Vec3View& x, const ScalarView& h, int numCentres,
                                      int numItems, double hMargin, double skin) {
  const double f = CubicSpline::kSupport * (1 + hMargin);
  auto visit = [=] KOKKOS_FUNCTION(int i, auto&& emit) {
    for (int k = 0; k < numItems; ++k) {
      if (k == i) continue;
      const double rx = x(i, 0) - x(k, 0), ry = x(i, 1) - x(k, 1), rz = x(i, 2) - x(k, 2);
      const double cut = f * (h(i) > h(k) ? h(i) : h(k)) + skin;
      if (rx * rx + ry * ry + rz * rz < cut * cut) emit(k);
    }
  };
  IntView counts("neighbours.counts", numCentres);
  Kokkos::parallel_for(
      "shrike::neighbour_brute_count", RangePolicy(0, numCentres), KOKKOS_LAMBDA(int i) {
        int n = 0;
        visit(i, [&](int) { ++n; });
        counts(i) = n;
      });
  NeighbourList nl;
  allocate(nl, counts, numCentres);
  auto off = nl.offsets;
  auto list = nl.list;
  Kokkos::parallel_for(
      "shrike::neighbour_brute_fill", RangePolicy(0, numCentres), KOKKOS_LAMBDA(int i) {
        int p = off(i);
        visit(i, [&](int k) { list(p++) = k; });
      });
  return nl;
}

}  // namespace shrike

#include "modules/sph/NeighbourList.hpp"

#include <algorithm>
#include <stdexcept>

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

namespace {
// The rows of cells particle i searches (theory.md §2.6): operator()(i, run) calls
// run(first, end) for each row of cells within its range, the row's ends trimmed by their
// distance. A functor, not a lambda: CUDA takes no generic device lambdas.
struct CellRows {
  CellGrid g;
  IntView cellOf, start;
  Vec3View x;
  ScalarView h, hBox;
  double f, skin, cell, slack;
  int rb;

  template <class Run>
  KOKKOS_INLINE_FUNCTION void operator()(int i, Run&& run) const {
    const int c = cellOf(i);
    const int cx = c % g.n[0], cy = (c / g.n[0]) % g.n[1], cz = c / (g.n[0] * g.n[1]);
    const double xi[3] = {x(i, 0), x(i, 1), x(i, 2)};
    // Distance from x_i to the slab of cells j along axis d (0 inside it).
    auto slab = [&](int d, int j) {
      const double a = g.lo[d] + j * cell, b = a + cell;
      const double t = xi[d] < a ? a - xi[d] : (xi[d] > b ? xi[d] - b : 0.0);
      return t > slack ? t - slack : 0.0;
    };
    const double H = hBox(c) > h(i) ? hBox(c) : h(i);
    const int need = int(kmath::ceil((f * H + skin) / cell));
    const int r = need < 1 ? 1 : (need > rb ? rb : need);
    const double R = f * H + skin;
    const double R2 = R * R;
    const int x0 = cx - r > 0 ? cx - r : 0, x1 = cx + r < g.n[0] - 1 ? cx + r : g.n[0] - 1;
    for (int z = cz - r; z <= cz + r; ++z) {
      if (z < 0 || z >= g.n[2]) continue;
      const double dz = slab(2, z);
      if (dz * dz >= R2) continue;
      for (int y = cy - r; y <= cy + r; ++y) {
        if (y < 0 || y >= g.n[1]) continue;
        const double dy = slab(1, y);
        const double ryz = dz * dz + dy * dy;
        if (ryz >= R2) continue;
        // The row's cells within range: trimmed from both ends.
        int a = x0, b = x1;
        while (a < cx) {
          const double d = slab(0, a);
          if (ryz + d * d < R2) break;
          ++a;
        }
        while (b > cx) {
          const double d = slab(0, b);
          if (ryz + d * d < R2) break;
          --b;
        }
        run(start(g.code(a, y, z)), start(g.code(b, y, z) + 1));
      }
    }
  }
};
}  // namespace

namespace {
// `key`, when given: the ordered half list (every item a centre, a pair at its smaller key,
// no ghost-ghost pairs); otherwise the plain or half list by index.
NeighbourList buildList(const Vec3View& x, const ScalarView& h, int numCentres, int numItems,
                        double hMargin, double skin, bool half, const GidView* keyed, int numOwned,
                        const NeighbourList* previous, const IntView* status) {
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
  // Cells of half the smallest pair range R_min = f h_min + s. Each particle searches the
  // cells within its own range of its position (theory.md §2.6): the rows of cells (runs of
  // consecutive x cells, contiguous in the sorted items) whose box comes within the range, the
  // ends of each row trimmed by their distance. With half-range cells that is about 8 R^3 of
  // volume tested for a 4/3 pi R^3 sphere, against 27 R^3 for a 27-cell stencil of full-range
  // cells, and it does not jump to 125 R^3 when h varies a little above h_min (the whole range
  // just over one cell: a 5^3 stencil, which made the build 5x slower in the fan run).
  const CellBins bins = binItems(x, numItems, 0.5 * (f * hmin + skin));
  const CellGrid g = bins.grid;
  auto start = bins.cellStart;
  auto items = bins.items;
  auto cellOf = bins.cellOf;
  const int nc = int(g.numCells());
  const double cell = g.cell;
  // hCell: the largest h in each cell; then its running maximum over the box of rb cells
  // around each cell (three passes, one per axis), where rb covers the largest pair range
  // f h_max + s. Every neighbour k of a particle in cell c lies within rb cells of c, so the
  // box maximum bounds h_k and the particle's search range f max(h_i, h_k) + s; with mixed h
  // only the particles near the larger ones search further.
  const int rb = std::max(1, int(kmath::ceil((f * hmax + skin) / cell)));
  ScalarView hCell("neighbours.hcell", nc), hTmp("neighbours.hbox", nc);
  Kokkos::parallel_for(
      "shrike::neighbour_cell_h", RangePolicy(0, nc), KOKKOS_LAMBDA(int c) {
        double m = 0;
        for (int s = start(c); s < start(c + 1); ++s) m = h(items(s)) > m ? h(items(s)) : m;
        hCell(c) = m;
      });
  for (int d = 0; d < 3; ++d) {
    const ScalarView src = d == 1 ? hTmp : hCell, dst = d == 1 ? hCell : hTmp;
    const int stride = d == 0 ? 1 : (d == 1 ? g.n[0] : g.n[0] * g.n[1]);
    const int len = g.n[d];
    Kokkos::parallel_for(
        "shrike::neighbour_box_h", RangePolicy(0, nc), KOKKOS_LAMBDA(int c) {
          const int j = (c / stride) % len;
          double m = 0;
          for (int o = j - rb < 0 ? -j : -rb; o <= rb && j + o < len; ++o)
            m = src(c + o * stride) > m ? src(c + o * stride) : m;
          dst(c) = m;
        });
  }
  const ScalarView hBox = hTmp;  // x, then y, then z passes: hCell -> hTmp -> hCell -> hTmp
  // Rounding slack of the cell boxes (an item's cell comes from floor((x - lo) / cell)).
  const double slack = 1e-9 * cell;

  // The runs of items particle i tests: rows(i, run) calls run(first, end) for each row of
  // cells in its range.
  const CellRows rows{g, cellOf, start, x, h, hBox, f, skin, cell, slack, rb};

  // One pass of distance tests (no counting pass that repeats them), in chunks of centres:
  // an upper bound of each list (the items in its rows), the lists written at those bounds
  // into scratch, then packed at the end of the list. The scratch holds one chunk (a few MB,
  // kept from the previous build), not the whole model's candidates.
  const int n = numCentres;
  const bool ordered = keyed != nullptr;
  const GidView key = ordered ? *keyed : GidView();
  const bool filtered = status != nullptr;
  const IntView st = filtered ? *status : IntView();
  constexpr int kChunk = 8192;
  NeighbourList nl;
  nl.numCentres = n;
  nl.offsets = IntView("neighbours.offsets", n + 1);
  auto off = nl.offsets;
  IntView bound("neighbours.bound", std::min(n, kChunk) + 1);
  IntView counts("neighbours.counts", std::min(n, kChunk));
  IntView scratch = previous ? previous->scratch : IntView();
  IntView list(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, "neighbours.list"),
      std::max<size_t>(previous ? size_t(previous->numPairs()) + size_t(n) : size_t(64) * n, 1));
  long long total = 0;
  for (int c0 = 0; c0 < n; c0 += kChunk) {
    const int m = std::min(kChunk, n - c0);
    Kokkos::parallel_for(
        "shrike::neighbour_bound", RangePolicy(0, m), KOKKOS_LAMBDA(int j) {
          int b = 0;
          rows(c0 + j, [&](int s0, int s1) { b += s1 - s0; });
          bound(j) = b;
        });
    long long chunkBound = 0;
    Kokkos::parallel_scan(
        "shrike::neighbour_bound_offsets", RangePolicy(0, m),
        KOKKOS_LAMBDA(int j, long long& sum, bool final) {
          const int b = bound(j);
          if (final) bound(j) = int(sum);
          sum += b;
        },
        chunkBound);
    if (size_t(chunkBound) > scratch.extent(0))
      scratch = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "neighbours.scratch"),
                        size_t(chunkBound) + size_t(chunkBound) / 4);
    Kokkos::parallel_for(
        "shrike::neighbour_fill", RangePolicy(0, m), KOKKOS_LAMBDA(int j) {
          const int i = c0 + j;
          const int p0 = bound(j);
          int p = p0;
          const double xi[3] = {x(i, 0), x(i, 1), x(i, 2)};
          const double hi = h(i);
          const GlobalId ki = ordered ? key(i) : 0;
          const bool ghostCentre = i >= numOwned;
          if (filtered && st(i) != kActive) {
            counts(j) = 0;
            return;
          }
          rows(i, [&](int s0, int s1) {
            for (int s = s0; s < s1; ++s) {
              const int k = items(s);
              if (filtered && st(k) != kActive) continue;
              if (ordered) {
                // (key, index): ties (duplicate ids, in tests) still list a pair once.
                if (key(k) < ki || (key(k) == ki && k <= i) || (ghostCentre && k >= numOwned))
                  continue;
              } else if (k == i || (half && k < i)) {
                continue;
              }
              const double rx = xi[0] - x(k, 0), ry = xi[1] - x(k, 1), rz = xi[2] - x(k, 2);
              const double cut = f * (hi > h(k) ? hi : h(k)) + skin;
              if (rx * rx + ry * ry + rz * rz < cut * cut) scratch(p++) = k;
            }
          });
          counts(j) = p - p0;
        });
    long long chunkPairs = 0;
    Kokkos::parallel_scan(
        "shrike::neighbour_offsets", RangePolicy(0, m),
        KOKKOS_LAMBDA(int j, long long& sum, bool final) {
          if (final) off(c0 + j) = int(total + sum);
          sum += counts(j);
        },
        chunkPairs);
    if (total + chunkPairs > 2000000000LL)
      throw std::runtime_error("neighbour search: more than 2e9 pairs on one rank");
    if (size_t(total + chunkPairs) > list.extent(0))
      Kokkos::resize(list, size_t(total + chunkPairs) + size_t(total + chunkPairs) / 2);
    auto dst = list;
    Kokkos::parallel_for(
        "shrike::neighbour_pack", RangePolicy(0, m), KOKKOS_LAMBDA(int j) {
          const int p0 = bound(j), q0 = off(c0 + j), cnt = counts(j);
          for (int q = 0; q < cnt; ++q) dst(q0 + q) = scratch(p0 + q);
        });
    total += chunkPairs;
  }
  Kokkos::deep_copy(Kokkos::subview(off, n), int(total));
  nl.list = Kokkos::subview(list, std::make_pair(0LL, total));  // contiguous: still an IntView
  nl.scratch = scratch;
  return nl;
}
}  // namespace

NeighbourList buildNeighbourList(const Vec3View& x, const ScalarView& h, int numCentres,
                                 int numItems, double hMargin, double skin, bool half,
                                 const NeighbourList* previous, const IntView* status) {
  return buildList(x, h, numCentres, numItems, hMargin, skin, half, nullptr, 0, previous, status);
}

NeighbourList buildOrderedHalfList(const Vec3View& x, const ScalarView& h, const GidView& key,
                                   int numOwned, int numItems, double hMargin, double skin,
                                   const NeighbourList* previous, const IntView* status) {
  NeighbourList nl =
      buildList(x, h, numItems, numItems, hMargin, skin, true, &key, numOwned, previous, status);
  // Each row by ascending key (rows are short: insertion sort).
  auto off = nl.offsets;
  auto list = nl.list;
  Kokkos::parallel_for(
      "shrike::neighbour_row_sort", RangePolicy(0, numItems), KOKKOS_LAMBDA(int i) {
        const int b = off(i), e = off(i + 1);
        for (int s = b + 1; s < e; ++s) {
          const int k = list(s);
          const GlobalId kk = key(k);
          int t = s - 1;
          while (t >= b && (key(list(t)) > kk || (key(list(t)) == kk && list(t) > k))) {
            list(t + 1) = list(t);
            --t;
          }
          list(t + 1) = k;
        }
      });
  // The centres by ascending key.
  auto hk = Kokkos::create_mirror_view_and_copy(HostSpace(), key);
  nl.order = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "neighbours.order"),
                     size_t(numItems));
  auto ho = Kokkos::create_mirror_view(nl.order);
  for (int i = 0; i < numItems; ++i) ho(i) = i;
  std::sort(ho.data(), ho.data() + numItems,
            [&](int a, int b) { return hk(a) != hk(b) ? hk(a) < hk(b) : a < b; });
  Kokkos::deep_copy(nl.order, ho);
  return nl;
}

namespace {
// Every item within range of centre i, by testing all of them (the brute-force reference):
// operator()(i, emit) calls emit(k) for each neighbour k.
struct AllPairs {
  Vec3View x;
  ScalarView h;
  int numItems;
  double f, skin;
  bool half;

  template <class Emit>
  KOKKOS_INLINE_FUNCTION void operator()(int i, Emit&& emit) const {
    for (int k = 0; k < numItems; ++k) {
      if (k == i || (half && k < i)) continue;
      const double rx = x(i, 0) - x(k, 0), ry = x(i, 1) - x(k, 1), rz = x(i, 2) - x(k, 2);
      const double cut = f * (h(i) > h(k) ? h(i) : h(k)) + skin;
      if (rx * rx + ry * ry + rz * rz < cut * cut) emit(k);
    }
  }
};
}  // namespace

NeighbourList bruteForceNeighbourList(const Vec3View& x, const ScalarView& h, int numCentres,
                                      int numItems, double hMargin, double skin, bool half) {
  const double f = CubicSpline::kSupport * (1 + hMargin);
  return listFrom(AllPairs{x, h, numItems, f, skin, half}, numCentres);
}

}  // namespace shrike

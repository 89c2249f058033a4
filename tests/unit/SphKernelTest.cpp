// VERIFICATION.md case 1: the kernel, SPH interpolation on a lattice, the corrected velocity
// gradient and the cell-grid neighbour search.
//
// These tests build their particles directly in a Model (no input file, no MPI): every rank
// builds and checks the same particles, so they are valid at any number of ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <vector>

#include "core/Comm.hpp"
#include "core/Model.hpp"
#include "modules/sph/Kernel.hpp"
#include "modules/sph/NeighbourList.hpp"
#include "modules/sph/SphSolver.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A cubic lattice of n^3 particles of spacing dx, density rho, h = cslh dx, in a fresh model.
// Returns the indices of the interior particles: at least `margin` lattice layers (so that
// the whole support 2h lies inside the lattice) from every face.
std::vector<int> makeLattice(Model& model, int n, double dx, double rho, double cslh, int margin) {
  auto& P = model.particles;
  P.appendOwned(n * n * n);
  auto x = Kokkos::create_mirror_view(P.x);
  auto m = Kokkos::create_mirror_view(P.m);
  auto r = Kokkos::create_mirror_view(P.rho);
  auto h = Kokkos::create_mirror_view(P.h);
  std::vector<int> interior;
  int i = 0;
  for (int c = 0; c < n; ++c)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a, ++i) {
        // A non-zero origin, so that nothing relies on x = 0 at a lattice site.
        x(i, 0) = 0.3 + a * dx, x(i, 1) = -1.7 + b * dx, x(i, 2) = 2.9 + c * dx;
        m(i) = rho * dx * dx * dx;
        r(i) = rho;
        h(i) = cslh * dx;
        auto in = [&](int q) { return q >= margin && q < n - margin; };
        if (in(a) && in(b) && in(c)) interior.push_back(i);
      }
  Kokkos::deep_copy(P.x, x), Kokkos::deep_copy(P.m, m), Kokkos::deep_copy(P.rho, r);
  Kokkos::deep_copy(P.h, h), Kokkos::deep_copy(P.h0, h);
  return interior;
}

// The number of lattice layers between particle i of makeLattice and the nearest face (0 on
// the surface).
int latticeDepth(int i, int n) {
  const int a = i % n, b = (i / n) % n, c = i / (n * n);
  return std::min({a, n - 1 - a, b, n - 1 - b, c, n - 1 - c});
}

}  // namespace

// The pair loops' gradient factor g (CubicSpline::pairGradient, written to save divisions) is
// dWdr(|r|, h) / |r| to round-off on both pieces of the kernel, and no pair outside the support
// or at zero distance is taken.
TEST(SphKernel, PairGradientMatchesDerivative) {
  double worst = 0;
  for (double h : {0.37, 1.0, 2.5}) {
    for (int k = 1; k < 400; ++k) {
      const double rr = 2 * h * k / 400.0;
      const double r[3] = {0.6 * rr, -0.48 * rr, 0.64 * rr};  // |(0.6, -0.48, 0.64)| = 1
      double r2 = 0, g = 0;
      ASSERT_TRUE(CubicSpline::pairGradient(r, h, r2, g)) << "r = " << rr << ", h = " << h;
      const double ref = CubicSpline::dWdr(std::sqrt(r2), h) / std::sqrt(r2);
      worst = std::max(worst, std::fabs(g - ref) / std::fabs(ref));
    }
    const double out[3] = {0, 2 * h, 0}, zero[3] = {0, 0, 0};
    double r2, g;
    EXPECT_FALSE(CubicSpline::pairGradient(out, h, r2, g));
    EXPECT_FALSE(CubicSpline::pairGradient(zero, h, r2, g));
  }
  EXPECT_LT(worst, 1e-13);
}

// The kernel is normalised (4 pi int_0^2h r^2 W dr = 1) and dWdr is the derivative of W.
TEST(SphKernel, NormalisationAndDerivative) {
  for (double h : {0.37, 1.0, 2.5}) {
    // Composite Simpson on [0, h] and [h, 2h] separately: W is piecewise cubic, so each piece
    // (times r^2, a quintic) is integrated to ~1e-12 with 2000 intervals.
    double integral = 0;
    const int n = 2000;
    for (int piece = 0; piece < 2; ++piece) {
      const double a = piece * h, b = (piece + 1) * h, s = (b - a) / n;
      auto f = [&](double r) {
        // Inside each piece, evaluate the piece's formula up to its end point.
        const double rr = std::min(std::max(r, a + 1e-15 * h), b - 1e-15 * h);
        return 4 * kPi * rr * rr * CubicSpline::W(rr, h);
      };
      double sum = f(a) + f(b);
      for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * f(a + k * s);
      integral += sum * s / 3;
    }
    EXPECT_NEAR(integral, 1.0, 1e-10) << "h = " << h;
    // Compact support, continuity at u = 1 and u = 2.
    EXPECT_EQ(CubicSpline::W(2 * h, h), 0.0);
    EXPECT_EQ(CubicSpline::W(2.5 * h, h), 0.0);
    EXPECT_NEAR(CubicSpline::W(h * (1 - 1e-12), h), CubicSpline::W(h * (1 + 1e-12), h),
                1e-10 * CubicSpline::W(0, h));
    EXPECT_DOUBLE_EQ(CubicSpline::W(0, h), 1.0 / (kPi * h * h * h));

    // dW/dr against a central difference of W (away from the knots at 0, h, 2h, where the
    // second derivative jumps).
    double worst = 0;
    const double scale = std::fabs(CubicSpline::dWdr(h * 2.0 / 3.0, h));  // |dW/dr| max at u = 2/3
    for (int k = 1; k < 200; ++k) {
      const double r = 2 * h * k / 200.0;
      if (std::fabs(r - h) < 1e-3 * h) continue;
      const double d = 1e-6 * h;
      const double fd = (CubicSpline::W(r + d, h) - CubicSpline::W(r - d, h)) / (2 * d);
      worst = std::max(worst, std::fabs(fd - CubicSpline::dWdr(r, h)) / scale);
    }
    EXPECT_LT(worst, 1e-8) << "h = " << h;
    EXPECT_EQ(CubicSpline::dWdr(0, h), 0.0);
    EXPECT_EQ(CubicSpline::dWdr(2 * h, h), 0.0);
  }
}

// Sum_k V_k W_ik (self term included) = 1 within 1 % for interior particles of a cubic lattice
// with h = 1.2 dx.
TEST(SphKernel, LatticePartitionOfUnity) {
  Model model;
  const double dx = 0.5, rho = 2.7e-6, cslh = 1.2;
  const int n = 12, margin = 3;  // support 2h = 2.4 dx: 3 layers keep it inside the lattice
  const std::vector<int> interior = makeLattice(model, n, dx, rho, cslh, margin);
  ASSERT_EQ(interior.size(), size_t(6 * 6 * 6));
  auto& P = model.particles;
  const NeighbourList nl = buildNeighbourList(P.x, P.h, P.numOwned, P.size(), 0.0, 0.0);
  auto off = Kokkos::create_mirror_view_and_copy(HostSpace(), nl.offsets);
  auto list = Kokkos::create_mirror_view_and_copy(HostSpace(), nl.list);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
  auto r = Kokkos::create_mirror_view_and_copy(HostSpace(), P.rho);
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), P.h);
  std::vector<double> sums(size_t(P.numOwned));
  for (int i = 0; i < P.numOwned; ++i) {
    double sum = m(i) / r(i) * CubicSpline::W(0, h(i));
    for (int s = off(i); s < off(i + 1); ++s) {
      const int k = list(s);
      const double d = std::hypot(x(i, 0) - x(k, 0), x(i, 1) - x(k, 1), x(i, 2) - x(k, 2));
      sum += m(k) / r(k) * CubicSpline::W(d, 0.5 * (h(i) + h(k)));
    }
    sums[size_t(i)] = sum;
  }
  double lo = 1e300, hi = -1e300;
  for (int i : interior) {
    const double sum = sums[size_t(i)];
    lo = std::min(lo, sum), hi = std::max(hi, sum);
    EXPECT_NEAR(sum, 1.0, 0.01) << "particle " << i;
  }
  // The plot of every particle's sum against its depth in the lattice (docs/verification.md).
  if (const std::string f = verification::plotDataFile("case1_kernel_sum.csv"); !f.empty()) {
    std::FILE* o = std::fopen(f.c_str(), "w");
    std::fprintf(o, "depth,sum\n");
    for (int i = 0; i < P.numOwned; ++i)
      std::fprintf(o, "%d,%.15g\n", latticeDepth(i, n), sums[size_t(i)]);
    std::fclose(o);
  }
  if (Comm::world().root())
    std::printf("[ SphKernel ] sum_k V_k W_ik on the lattice interior (h = 1.2 dx): %.6f .. %.6f\n",
                lo, hi);
}

namespace {
// The velocity gradient L of every particle from the solver's D (symmetric part) and W (the
// spin components R_yz, R_zx, R_xy), row-major L[a][b] = dv_a/dx_b.
std::vector<std::array<double, 9>> velocityGradients(const ParticleSet& P) {
  auto D = Kokkos::create_mirror_view_and_copy(HostSpace(), P.D);
  auto W = Kokkos::create_mirror_view_and_copy(HostSpace(), P.W);
  std::vector<std::array<double, 9>> L(size_t(P.numOwned));
  for (int i = 0; i < P.numOwned; ++i) {
    auto& l = L[size_t(i)];
    l[0] = D(i, 0), l[4] = D(i, 1), l[8] = D(i, 2);
    l[1] = D(i, 3) + W(i, 2), l[3] = D(i, 3) - W(i, 2);  // xy, yx
    l[5] = D(i, 4) + W(i, 0), l[7] = D(i, 4) - W(i, 0);  // yz, zy
    l[6] = D(i, 5) + W(i, 1), l[2] = D(i, 5) - W(i, 1);  // zx, xz
  }
  return L;
}
}  // namespace

// The velocity gradient of SphSolver::computeRates reproduces a linear field v = G x (G general,
// not symmetric) to round-off with the gradient correction, for interior particles (and, the
// correction being a per-particle normalisation, for every particle with a well-conditioned
// neighbourhood). The uncorrected error is reported.
TEST(SphKernel, LinearVelocityGradient) {
  const double G[3][3] = {{0.7, -1.3, 0.4}, {2.1, -0.2, -0.9}, {-0.6, 1.1, 0.35}};
  double gmax = 0;
  for (auto& row : G)
    for (double g : row) gmax = std::max(gmax, std::fabs(g));
  const double dx = 0.5, rho = 2.7e-6, cslh = 1.2;
  const int n = 12, margin = 3;
  for (bool correct : {true, false}) {
    Model model;
    const std::vector<int> interior = makeLattice(model, n, dx, rho, cslh, margin);
    auto& P = model.particles;
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
    auto v = Kokkos::create_mirror_view(P.v);
    for (int i = 0; i < P.numOwned; ++i)
      for (int a = 0; a < 3; ++a)
        v(i, a) = G[a][0] * x(i, 0) + G[a][1] * x(i, 1) + G[a][2] * x(i, 2) + 10.0 * (a + 1);
    Kokkos::deep_copy(P.v, v);
    SphOptions o;
    o.gradientCorrection = correct;
    SphSolver solver(o);
    model.t.dtPrev = 0;              // rates only: no density update
    solver.noteInitialH(cslh * dx);  // sets the Verlet skin
    solver.buildNeighbours(model);
    solver.computeRates(model);
    const auto L = velocityGradients(P);
    double errInterior = 0, errAll = 0;
    const std::string f = verification::plotDataFile(correct ? "case1_gradient_corrected.csv"
                                                             : "case1_gradient_uncorrected.csv");
    std::FILE* out = f.empty() ? nullptr : std::fopen(f.c_str(), "w");
    if (out) std::fprintf(out, "depth,error\n");
    for (int i = 0; i < P.numOwned; ++i) {
      double e = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) e = std::max(e, std::fabs(L[size_t(i)][3 * a + b] - G[a][b]));
      errAll = std::max(errAll, e / gmax);
      if (out) std::fprintf(out, "%d,%.6e\n", latticeDepth(i, n), e / gmax);
    }
    if (out) std::fclose(out);
    for (int i : interior) {
      double e = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) e = std::max(e, std::fabs(L[size_t(i)][3 * a + b] - G[a][b]));
      errInterior = std::max(errInterior, e / gmax);
    }
    if (Comm::world().root())
      std::printf(
          "[ SphKernel ] linear field, gradient correction %s: max |L - G| / max |G| = "
          "%.3e (interior), %.3e (all particles)\n",
          correct ? "on " : "off", errInterior, errAll);
    // Only the interior is asserted: the solver keeps the correction only where B^{-1} is
    // moderate (|B^{-1}|_F^2 < 27), which excludes the lattice's edges and corners.
    if (correct) {
      EXPECT_LT(errInterior, 1e-10);
    }
  }
}

// The cell-grid neighbour list equals the brute-force list, as sets per particle, on a random
// cloud with h varying by a factor 3, and with h varying by 1 % (every range just over an
// integer number of cells, where the stencil is trimmed by distance), with ghosts
// (centres < items), an h margin and a skin; full and half lists, and a cloud of more centres
// than one chunk of the build (8192).
struct NeighbourCase {
  double hLo, hHi;
  int numItems;
  bool half;
};
class SphKernelNeighbours : public ::testing::TestWithParam<NeighbourCase> {};

TEST_P(SphKernelNeighbours, MatchesBruteForce) {
  const NeighbourCase c = GetParam();
  std::mt19937 gen(12345);
  const double scale = std::cbrt(c.numItems / 3000.0);  // the same density
  std::uniform_real_distribution<double> ux(-3.0 * scale, 7.0 * scale), uy(0.0, 4.0 * scale),
      uz(-1.0 * scale, 2.0 * scale);
  std::uniform_real_distribution<double> uh(c.hLo, c.hHi);
  const int numItems = c.numItems, numCentres = c.numItems - c.numItems / 8;  // the rest: ghosts
  const bool half = c.half;
  Vec3View x("x", numItems);
  ScalarView h("h", numItems);
  auto hx = Kokkos::create_mirror_view(x);
  auto hh = Kokkos::create_mirror_view(h);
  for (int i = 0; i < numItems; ++i) hx(i, 0) = ux(gen), hx(i, 1) = uy(gen), hx(i, 2) = uz(gen);
  for (int i = 0; i < numItems; ++i) hh(i) = uh(gen);
  // A few exact duplicates and a clump: coincident points must be neighbours too.
  for (int d = 0; d < 3; ++d) hx(10, d) = hx(11, d), hx(2700, d) = hx(12, d);
  Kokkos::deep_copy(x, hx), Kokkos::deep_copy(h, hh);

  for (auto [margin, skin] : {std::pair{0.0, 0.0}, std::pair{0.05, 0.03}, std::pair{0.2, 0.1}}) {
    const NeighbourList a = buildNeighbourList(x, h, numCentres, numItems, margin, skin, half);
    const NeighbourList b = bruteForceNeighbourList(x, h, numCentres, numItems, margin, skin, half);
    ASSERT_EQ(a.numCentres, numCentres);
    ASSERT_EQ(b.numCentres, numCentres);
    auto ao = Kokkos::create_mirror_view_and_copy(HostSpace(), a.offsets);
    auto al = Kokkos::create_mirror_view_and_copy(HostSpace(), a.list);
    auto bo = Kokkos::create_mirror_view_and_copy(HostSpace(), b.offsets);
    auto bl = Kokkos::create_mirror_view_and_copy(HostSpace(), b.list);
    EXPECT_EQ(a.numPairs(), b.numPairs());
    int mismatches = 0;
    long long pairs = 0;
    for (int i = 0; i < numCentres; ++i) {
      std::vector<int> sa(al.data() + ao(i), al.data() + ao(i + 1));
      std::vector<int> sb(bl.data() + bo(i), bl.data() + bo(i + 1));
      std::sort(sa.begin(), sa.end()), std::sort(sb.begin(), sb.end());
      EXPECT_TRUE(std::adjacent_find(sa.begin(), sa.end()) == sa.end())
          << "duplicate, centre " << i;
      if (sa != sb && ++mismatches <= 5) ADD_FAILURE() << "centre " << i << ": lists differ";
      pairs += (long long)sa.size();
    }
    EXPECT_EQ(mismatches, 0);
    // The coincident pair is listed.
    std::vector<int> s10(al.data() + ao(10), al.data() + ao(11));
    EXPECT_NE(std::find(s10.begin(), s10.end(), 11), s10.end());
    std::vector<int> s12(al.data() + ao(12), al.data() + ao(13));
    EXPECT_NE(std::find(s12.begin(), s12.end(), 2700), s12.end());
    if (Comm::world().root())
      std::printf(
          "[ SphKernel ] neighbour list (margin %.2f, skin %.2f): %lld pairs, %d mismatches\n",
          margin, skin, pairs, mismatches);
    EXPECT_GT(pairs, (half ? 5LL : 10LL) * numCentres);  // a meaningful density of pairs
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, SphKernelNeighbours,
                         ::testing::Values(NeighbourCase{0.15, 0.45, 3000, false},    // h ratio 3
                                           NeighbourCase{0.300, 0.303, 3000, false},  // 1 %
                                           NeighbourCase{0.15, 0.45, 3000, true},
                                           NeighbourCase{0.300, 0.303, 20000, true}));

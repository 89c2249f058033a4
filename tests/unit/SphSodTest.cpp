// VERIFICATION.md case 4: Sod's shock tube. Ideal gas, gamma = 1.4; left rho = 1, p = 1; right
// rho = 0.125, p = 0.1; u = 0. Exact solution (Toro, Table 4.3): p* = 0.30313, u* = 0.92745,
// rho*L = 0.42632, rho*R = 0.26557; rarefaction head -1.18322, tail -0.07027, contact 0.92745,
// shock 1.75216 (speeds x/t). Plateau values within 5 %, shock position within 2 particle
// spacings.
//
// Setup (input/verification/sod.xml): a tube 0.04 x 0.04 across with symmetry planes on its
// four side walls, left gas x in [-0.6, 0] at spacing 0.005, right gas x in [0, 1] at spacing
// 0.01 (equal-mass particles), sharp initial discontinuity, renormalized form, CSLH 1.6; read
// at t = 0.2.
//
// What is measured, from every particle of every rank at t = 0.2:
//  - the plateaux: mean density over state 3 (rarefaction tail to contact) and over state 4
//    (contact to shock), mean pressure and velocity over both; each window keeps 0.03 (about
//    2.5 h of the states there) away from the exact wave positions, where SPH smears the
//    waves;
//  - the shock position: where the density, averaged in bins 0.01 wide (one unshocked layer
//    each), first reaches (rho*R + rho_R)/2 coming from the right; compared with 1.75216 t
//    within 2 spacings of the unshocked gas it runs into (2 x 0.01).
// Also printed (not asserted, there is no stated tolerance): the spread within each plateau
// and the L1 density error over the whole wave pattern.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

constexpr double kGamma = 1.4;
constexpr double kRhoL = 1.0, kPL = 1.0, kRhoR = 0.125, kPR = 0.1;
// Toro, Table 4.3.
constexpr double kPStar = 0.30313, kUStar = 0.92745, kRhoStarL = 0.42632, kRhoStarR = 0.26557;
constexpr double kHead = -1.18322, kTail = -0.07027, kContact = 0.92745, kShock = 1.75216;

// The exact density at x/t = s (left rarefaction, two star states, right state).
double exactDensity(double s) {
  if (s < kHead) return kRhoL;
  if (s < kTail) {
    const double cL = std::sqrt(kGamma * kPL / kRhoL);
    const double c = 2 / (kGamma + 1) * cL - (kGamma - 1) / (kGamma + 1) * s;
    return kRhoL * std::pow(c / cL, 2 / (kGamma - 1));
  }
  if (s < kContact) return kRhoStarL;
  if (s < kShock) return kRhoStarR;
  return kRhoR;
}

// Mean, minimum and maximum of a particle field over x in (lo, hi), over all ranks.
struct Stats {
  double mean = 0, min = 0, max = 0;
  long long n = 0;
};
template <class X, class View>
Stats window(const X& x, int n, const View& f, int comp, double lo, double hi) {
  double sum = 0, mn = 1e300, mx = -1e300;
  long long cnt = 0;
  for (int i = 0; i < n; ++i) {
    if (!(x(i, 0) > lo && x(i, 0) < hi)) continue;
    const double v = comp < 0 ? f(i, 0) : f(i, comp);
    sum += v, mn = std::min(mn, v), mx = std::max(mx, v), ++cnt;
  }
  const Comm& c = Comm::world();
  Stats s;
  s.n = c.sumAll(cnt);
  s.mean = s.n > 0 ? c.sumAll(sum) / double(s.n) : NAN;
  s.min = c.minAll(mn), s.max = c.maxAll(mx);
  return s;
}

}  // namespace

TEST(SphSod, ShockTube) {
  const ScratchDirectory dir("sod");
  Simulation sim(inputFile("sod.xml"), quietRun(dir));
  sim.setup();
  const long long steps = sim.run();
  Model& model = sim.model();
  const double t = model.t.time;
  ASSERT_NEAR(t, 0.2, 1e-12);

  const auto& P = model.particles;
  const int n = P.numOwned;
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  auto rho = Kokkos::create_mirror_view_and_copy(HostSpace(), P.rho);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), P.p);
  auto u = Kokkos::create_mirror_view_and_copy(HostSpace(), P.vs);  // velocity at t^n
  // One-column views as (i, 0) accessors.
  Kokkos::View<double*[1], Layout, HostSpace> r1("rho", n), p1("p", n);
  for (int i = 0; i < n; ++i) r1(i, 0) = rho(i), p1(i, 0) = p(i);

  // Plateau windows, 0.03 inside the exact wave positions.
  const double m = 0.03;
  const double tail = kTail * t, contact = kContact * t, shock = kShock * t;
  const Stats rho3 = window(x, n, r1, -1, tail + m, contact - m);
  const Stats rho4 = window(x, n, r1, -1, contact + m, shock - m);
  const Stats p3 = window(x, n, p1, -1, tail + m, contact - m);
  const Stats p4 = window(x, n, p1, -1, contact + m, shock - m);
  const Stats u3 = window(x, n, u, 0, tail + m, contact - m);
  const Stats u4 = window(x, n, u, 0, contact + m, shock - m);
  ASSERT_GT(rho3.n, 100);
  ASSERT_GT(rho4.n, 100);
  // Pressure and velocity are continuous across the contact: one plateau over both windows.
  const double pStar = (p3.mean * p3.n + p4.mean * p4.n) / double(p3.n + p4.n);
  const double uStar = (u3.mean * u3.n + u4.mean * u4.n) / double(u3.n + u4.n);

  // Density in bins 0.01 wide aligned with the unshocked right lattice (one layer per bin).
  const double binLo = -0.4, bin = 0.01;
  const int nb = 100;
  std::vector<double> sums(2 * nb, 0.0);
  double l1 = 0;
  for (int i = 0; i < n; ++i) {
    const int b = int(std::floor((x(i, 0) - binLo) / bin));
    if (b >= 0 && b < nb) sums[size_t(b)] += rho(i), sums[size_t(nb + b)] += 1;
  }
  Comm::world().sumAll(sums);
  std::vector<double> prof(nb, NAN);
  for (int b = 0; b < nb; ++b)
    if (sums[size_t(nb + b)] > 0) prof[size_t(b)] = sums[size_t(b)] / sums[size_t(nb + b)];
  // L1 error of the binned density over [-0.4, 0.6) (the tube ends' own release excluded).
  int nl = 0;
  for (int b = 0; b < nb; ++b) {
    if (std::isnan(prof[size_t(b)])) continue;
    const double xc = binLo + (b + 0.5) * bin;
    l1 += std::fabs(prof[size_t(b)] - exactDensity(xc / t)), ++nl;
  }
  l1 /= std::max(nl, 1);
  const double mid = 0.5 * (kRhoStarR + kRhoR);
  double xShock = NAN;
  for (int b = nb - 1; b > 0; --b) {
    const double hi = prof[size_t(b)], lo = prof[size_t(b - 1)];
    if (!std::isnan(hi) && !std::isnan(lo) && lo >= mid && hi < mid) {
      const double x0 = binLo + (b - 0.5) * bin;  // centre of bin b - 1
      xShock = x0 + bin * (lo - mid) / (lo - hi);
      break;
    }
  }

  if (Comm::world().root()) {
    std::printf("[ SphSod ] %lld steps to t = %.4f\n", steps, t);
    auto line = [](const char* name, const Stats& s, double ref) {
      std::printf(
          "[ SphSod ] %-6s mean %.5f (%+.2f %% of %.5f), range %.5f .. %.5f, %lld particles\n",
          name, s.mean, 100 * (s.mean / ref - 1), ref, s.min, s.max, s.n);
    };
    line("rho*L", rho3, kRhoStarL);
    line("rho*R", rho4, kRhoStarR);
    line("p (3)", p3, kPStar);
    line("p (4)", p4, kPStar);
    line("u (3)", u3, kUStar);
    line("u (4)", u4, kUStar);
    std::printf(
        "[ SphSod ] p* %.5f (%+.2f %%), u* %.5f (%+.2f %%); shock at x = %.4f, exact %.4f "
        "(%+.4f = %+.2f spacings); L1 density error over [-0.4, 0.6): %.4f\n",
        pStar, 100 * (pStar / kPStar - 1), uStar, 100 * (uStar / kUStar - 1), xShock, shock,
        xShock - shock, (xShock - shock) / 0.01, l1);
  }
  EXPECT_NEAR(rho3.mean / kRhoStarL, 1.0, 0.05);
  EXPECT_NEAR(rho4.mean / kRhoStarR, 1.0, 0.05);
  EXPECT_NEAR(pStar / kPStar, 1.0, 0.05);
  EXPECT_NEAR(uStar / kUStar, 1.0, 0.05);
  // Each side on its own as well: a pressure jump held at the contact must not average out.
  EXPECT_NEAR(p3.mean / kPStar, 1.0, 0.05);
  EXPECT_NEAR(p4.mean / kPStar, 1.0, 0.05);
  EXPECT_NEAR(u3.mean / kUStar, 1.0, 0.05);
  EXPECT_NEAR(u4.mean / kUStar, 1.0, 0.05);
  ASSERT_FALSE(std::isnan(xShock)) << "no shock found in the density profile";
  EXPECT_NEAR(xShock, shock, 2 * 0.01);
}

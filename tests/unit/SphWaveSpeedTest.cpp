// VERIFICATION.md case 5: the elastic front in a slender SPH bar struck at one end travels at
// the bar speed c0 = sqrt(E / rho) within 3 %.
//
// Setup (input/verification/wave_speed.xml): a bar of 3 x 3 particles across (dx = 1 mm) and
// 160 along x; a two-layer "striker" part at its end is driven at V = 1 m/s along x by the
// "Velocity" condition, lateral motion free. The front's arrival at a station is the time at
// which the station layer's mean axial velocity first reaches V/2 (linear interpolation
// between steps); the speed is the least-squares slope of station position against arrival.
//
// Why the bar speed applies: the front of a step smooths out as it runs, over a length that
// grows like (nu^2 r_g^2 x)^(1/3) (Rayleigh-Love lateral inertia, r_g^2 = a^2/6 for a square
// of side a = 3 mm), i.e. 2-3 mm at these stations. Its wavelengths are thus several times
// the cross-section, the lateral stress has time to relax, and the half-amplitude point moves
// at c0; the residual bias of the fitted slope from that spreading is about -0.5 %. A wide
// block would instead carry the front at the dilatational speed sqrt((K + 4G/3)/rho), 16 %
// faster for nu = 0.3.
//
// Status (2026-12-14): the solver's front runs at 4350 mm/ms, -14.6 %. The bar is all surface:
// the momentum sum (theory.md eq. 13) and the continuity sum (eq. 12) use the uncorrected kernel
// gradient, whose moment B = sum_k V_k (x_k - x_i) (x) grad W is ~0.73 across a 3-particle
// section, and the stiffness scales with it (c^2 ~ B E / rho). Applying the gradient
// correction to those sums too gives -0.1 % (3 x 3) and -0.5 % (7 x 7); see the report.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "modules/materials/Material.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

TEST(SphWaveSpeed, BarStruckAtOneEnd) {
  const ScratchDirectory dir("wave-speed");
  Simulation sim(inputFile("wave_speed.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const Material& mat = materials(model)[0];
  const double rho0 = mat.density(), K = mat.bulkModulus(), G = mat.shearModulus();
  const double E = 9 * K * G / (3 * K + G);
  const double c0 = std::sqrt(E / rho0), cL = std::sqrt((K + 4 * G / 3) / rho0);
  const double V = 1.0, end = model.input.sublist("Time").real("End Time");
  const int barPart = model.partId("bar");

  // Stations (lattice layers of the bar, mm from the struck end).
  std::vector<double> xs;
  for (double x = 20.5; x <= 120.5; x += 10) xs.push_back(x);
  const size_t ns = xs.size();
  std::vector<double> arrival(ns, -1), previous(ns, 0);
  double tPrev = 0;
  long long steps = 0;
  while (model.t.time < end * (1 - 1e-12)) {
    sim.scheduler().step(model);
    ++steps;
    // The mean axial velocity of each station layer at t^n, summed over all ranks.
    const auto& P = model.particles;
    auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x0);
    auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), P.vs);
    auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), P.part);
    std::vector<double> sum(2 * ns, 0.0);
    for (int i = 0; i < P.numOwned; ++i) {
      if (part(i) != barPart) continue;
      for (size_t s = 0; s < ns; ++s)
        if (std::fabs(x0(i, 0) - xs[s]) < 0.25) sum[s] += vs(i, 0), sum[ns + s] += 1;
    }
    Comm::world().sumAll(sum);
    const double t = model.t.time;
    for (size_t s = 0; s < ns; ++s) {
      const double u = sum[s] / sum[ns + s];
      if (arrival[s] < 0 && u >= 0.5 * V)
        arrival[s] = tPrev + (t - tPrev) * (0.5 * V - previous[s]) / (u - previous[s]);
      previous[s] = u;
    }
    tPrev = t;
    bool all = true;
    for (double a : arrival) all = all && a >= 0;
    if (all) break;
  }
  // Least-squares slope of x against t.
  double st = 0, sx = 0, stt = 0, stx = 0;
  int n = 0;
  for (size_t s = 0; s < ns; ++s) {
    ASSERT_GE(arrival[s], 0) << "the front did not reach x = " << xs[s];
    st += arrival[s], sx += xs[s], stt += arrival[s] * arrival[s], stx += arrival[s] * xs[s];
    ++n;
  }
  const double c = (n * stx - st * sx) / (n * stt - st * st);
  if (Comm::world().root()) {
    std::printf("[ SphWaveSpeed ] %lld steps; arrivals (x mm: t ms):", steps);
    for (size_t s = 0; s < ns; ++s) std::printf(" %.1f: %.6f", xs[s], arrival[s]);
    std::printf(
        "\n[ SphWaveSpeed ] fitted front speed %.1f mm/ms; bar speed sqrt(E/rho) = %.1f "
        "(error %+.2f %%), dilatational speed %.1f\n",
        c, c0, 100 * (c / c0 - 1), cL);
  }
  EXPECT_NEAR(c / c0, 1.0, 0.03);
}

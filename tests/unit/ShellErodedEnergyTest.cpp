// Eroded shells in the energy balance (theory.md §5.5, eqs. (73)-(74)): an eroded shell keeps
// its mass on its nodes and its layers' energy, and the history reports its share in
// eroded_mass, eroded_kinetic_energy and eroded_internal_energy, as for the hex8.
//
// input/verification/shell_erosion_energy.xml: a free J2 steel strip (20 x 2 shells) spun in
// its plane at 40 rad/ms tears at its centre, where elements erode; no boundary condition, no
// contact. ShellErodedEnergy.ErodedSharesCloseTheBalance computes, after every step and
// independently of the code's sums, the live shells' part of the totals from the fields: mass
// m_e, kinetic energy of the node shares 1/2 (m_e/4) |v_a|^2 + 1/2 (m_e/4)(t^2 + A_0)/8 |w_a|^2
// (integer-time velocities, the lumped inertia of theory.md §4.3), internal energy
// m_e sum_k w_k e_k with the 3-point Gauss weights in closed form, and checks
//   - live + eroded = the history's mass, kinetic and internal energy (1e-12),
//   - the balance E_0 = K_live + U_live + E_hg + K_er + U_er within 1e-3 (the eroded terms are
//     about 10 % of E_0 at the end, so a missing term fails it),
//   - eroded_mass = (number of eroded shells) m_e, and eroded_internal_energy changes only in a
//     step in which a shell erodes (the eroded layers' energy is frozen).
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

TEST(ShellErodedEnergy, ErodedSharesCloseTheBalance) {
  const ScratchDirectory dir("shell-eroded-energy");
  Simulation sim(inputFile("shell_erosion_energy.xml"), quietRun(dir));
  sim.setup();
  const double rho0 = 7.85e-6, th = 1.0, area = 1.0;  // the input's steel, 1 x 1 mm shells
  const double me = rho0 * th * area;
  const double wk[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};  // Gauss weights on (-1, 1), halved
  const double e0 = sim.sums().total();
  double worstMass = 0, worstKinetic = 0, worstInternal = 0, worstBalance = 0, lastUer = 0;
  double lastEroded = 0, last[3] = {0, 0, 0};
  int frozenBroken = 0;
  stepToEnd(sim, [&](Model& model) {
    const GlobalSums s = sim.sums();
    const ElementBlockData& E = model.elements[0];
    // [live mass, live kinetic, live internal, eroded count] over this rank's shells.
    std::vector<double> live(4, 0.0);
    if (E.numElements() > 0) {
      auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
      auto mass = Kokkos::create_mirror_view_and_copy(HostSpace(), E.mass);
      auto en = Kokkos::create_mirror_view_and_copy(HostSpace(), E.e);
      auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
      auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.vs);
      auto ws = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.ws);
      for (int el = 0; el < E.numElements(); ++el) {
        if (st(el) != 0) {
          live[3] += 1;
          continue;
        }
        const double m = mass(el), a0 = m / (rho0 * th);
        live[0] += m;
        for (int a = 0; a < 4; ++a)
          for (int d = 0; d < 3; ++d) {
            const double v = vs(conn(el, a), d), w = ws(conn(el, a), d);
            live[1] += 0.5 * m / 4 * v * v + 0.5 * m / 4 * (th * th + a0) / 8 * w * w;
          }
        for (int k = 0; k < 3; ++k) live[2] += m * wk[k] * en(el * 3 + k);
      }
    }
    model.sumAll(live);
    const double mer = historyColumn(s, "eroded_mass");
    const double ker = historyColumn(s, "eroded_kinetic_energy");
    const double uer = historyColumn(s, "eroded_internal_energy");
    worstMass = std::max(worstMass, std::fabs(live[0] + mer - s.mass) / s.mass);
    worstKinetic = std::max(worstKinetic, std::fabs(live[1] + ker - s.kinetic) / e0);
    worstInternal = std::max(worstInternal, std::fabs(live[2] + uer - s.internal) / e0);
    const double balance = live[1] + live[2] + s.hourglass + ker + uer;
    worstBalance = std::max(worstBalance, std::fabs(balance - e0) / e0);
    EXPECT_NEAR(mer, live[3] * me, 1e-12 * s.mass) << "eroded mass at step " << model.t.step;
    if (live[3] == lastEroded && uer != lastUer) ++frozenBroken;
    lastEroded = live[3], lastUer = uer;
    last[0] = mer, last[1] = ker, last[2] = uer;
  });
  if (Comm::world().root())
    std::printf(
        "[ ShellErodedEnergy ] %.0f of 40 shells eroded: eroded mass %.4g kg, kinetic %.4g J, "
        "internal %.4g J (%.2f %% of E0 = %.4g J); live + eroded - total: mass %.2e, kinetic "
        "%.2e, internal %.2e of E0; balance with the eroded terms %.3e of E0\n",
        lastEroded, last[0], last[1], last[2], 100 * (last[1] + last[2]) / e0, e0, worstMass,
        worstKinetic, worstInternal, worstBalance);
  EXPECT_GE(lastEroded, 2) << "too few shells eroded for the test";
  EXPECT_GT(last[1] + last[2], 0.05 * e0) << "the eroded energy is too small to test";
  EXPECT_LT(worstMass, 1e-12);
  EXPECT_LT(worstKinetic, 1e-12);
  EXPECT_LT(worstInternal, 1e-12);
  EXPECT_LT(worstBalance, 1e-3);
  EXPECT_EQ(frozenBroken, 0) << "the eroded shells' internal energy changed without an erosion";
}

}  // namespace

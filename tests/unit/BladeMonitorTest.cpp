// The blade monitor (theory.md §7.1, eqs. (77), (78)) on a small rotor of three straight steel
// blades pre-stressed at 10,000 rpm (input/verification/blade_monitor.xml), against the static
// solution of a rotating bar of constant section A (PreloadTest.cpp; Timoshenko & Goodier §33):
//   tip stretch   rho omega^2 / (2 E) [r1^2 (r1 - r0) - (r1^3 - r0^3) / 3],
//   root force    the centrifugal force of the blade's free lumped masses,
//                 rho A omega^2 [(r1^2 - r0^2) / 2 - h r0 / 2] (the root nodes' own half element,
//                 at r0, rides on the hub), radial; no axial or tangential force, no moment;
// then the material columns against the element fields they summarise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

constexpr double kRho = 7.85e-6, kE = 210, kR0 = 100, kR1 = 300, kA = 10 * 6, kH = 10;
const double kOmega = 10000 * 2 * M_PI / 60000;  // rad/ms

double stretch() {
  return kRho * kOmega * kOmega / (2 * kE) *
         (kR1 * kR1 * (kR1 - kR0) - (kR1 * kR1 * kR1 - kR0 * kR0 * kR0) / 3);
}
double rootForce() {
  return kRho * kA * kOmega * kOmega * ((kR1 * kR1 - kR0 * kR0) / 2 - kH * kR0 / 2);
}
std::string column(int blade, const std::string& what) {
  char b[64];
  std::snprintf(b, sizeof b, "blade_%02d_%s", blade, what.c_str());
  return b;
}

}  // namespace

// After the pre-load and while the rotor spins on: every blade's tip stretch and root force are
// the static ones, the other components vanish; the columns hold on 1, 2 and 3 ranks.
TEST(BladeMonitor, PrestressedRotorHasTheStaticTipStretchAndRootForce) {
  const ScratchDirectory dir("blade-monitor");
  Simulation sim(inputFile("blade_monitor.xml"), quietRun(dir));
  sim.setup();
  double worstStretch = 0, worstForce = 0, worstTip = 0, worstOther = 0, worstMoment = 0;
  auto check = [&](const GlobalSums& s) {
    for (int b = 1; b <= 3; ++b) {
      worstStretch = std::max(worstStretch,
                              std::fabs(historyColumn(s, column(b, "tip_radial")) / stretch() - 1));
      worstForce =
          std::max(worstForce,
                   std::fabs(historyColumn(s, column(b, "root_force_radial")) / rootForce() - 1));
      for (const char* c : {"tip_axial", "tip_tangential"})
        worstTip = std::max(worstTip, std::fabs(historyColumn(s, column(b, c))) / stretch());
      for (const char* c : {"root_force_axial", "root_force_tangential"})
        worstOther = std::max(worstOther, std::fabs(historyColumn(s, column(b, c))) / rootForce());
      // The moment against the root force over the blade's span.
      for (const char* c : {"root_moment_axial", "root_moment_tangential", "root_moment_radial"})
        worstMoment = std::max(
            worstMoment, std::fabs(historyColumn(s, column(b, c))) / (rootForce() * (kR1 - kR0)));
    }
  };
  // The moment's start transient (the blades leave the rotating frame's equilibrium for the
  // inertial one within a few steps) is over after 0.03 ms: the moment is checked from then.
  stepToEnd(sim, [&](Model& m) {
    const GlobalSums s = sim.sums();
    if (m.t.time > 0.03) check(s);
  });
  if (Comm::world().root())
    std::printf(
        "[ BladeMonitor ] %d ranks: tip stretch within %.3f %% of %.5f mm, root force "
        "within %.3f %% of %.4f kN; tip axial, tangential %.2e of the stretch, root force "
        "axial, tangential %.2e of the radial, moments %.2e of F (r1 - r0)\n",
        Comm::world().size(), 100 * worstStretch, stretch(), 100 * worstForce, rootForce(),
        worstTip, worstOther, worstMoment);
  EXPECT_LT(worstStretch, 0.01);
  EXPECT_LT(worstForce, 0.005);
  EXPECT_LT(worstTip, 1e-3);
  EXPECT_LT(worstOther, 1e-3);
  EXPECT_LT(worstMoment, 1e-4);
}

// The material columns: the largest plastic strain and damage of each blade's points and its
// eroded mass, set here on chosen elements of blade 2 (whichever rank holds them).
TEST(BladeMonitor, MaterialColumnsFollowTheElements) {
  const ScratchDirectory dir("blade-monitor-material");
  const std::string input = editedInput(dir, "material.xml", inputFile("blade_monitor.xml"),
                                        {{"value=\"0.1\"/>", "value=\"0.001\"/>"},
                                         {"../meshes/", SHRIKE_SOURCE_DIR "/input/meshes/"}});
  Simulation sim(input, quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  // The blades lie at 0, 120 and 240 degrees about x from +y: an element's blade is the angle
  // of its centroid. Chosen: the four lowest ids of blade 2 and the lowest of blade 1.
  auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x0);
  auto bladeOf = [&](int el, const HostMirror<Int2DView>& conn) {
    double y = 0, z = 0;
    for (int a = 0; a < 8; ++a) y += x0(conn(el, a), 1), z += x0(conn(el, a), 2);
    const double deg = std::atan2(z, y) * 180 / M_PI;
    return deg > 60 ? 2 : deg < -60 ? 3 : 1;
  };
  std::vector<double> ids;  // (blade, gid) pairs of this rank
  for (auto& E : model.elements) {
    if (E.body >= 0) continue;
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
    auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
    for (int el = 0; el < E.numElements(); ++el)
      ids.push_back(bladeOf(el, conn)), ids.push_back(double(gid(el)));
  }
  const std::vector<double> all = model.allGather(ids);
  std::vector<long long> blade1, blade2;
  for (size_t k = 0; k + 1 < all.size(); k += 2) {
    if (all[k] == 1) blade1.push_back((long long)all[k + 1]);
    if (all[k] == 2) blade2.push_back((long long)all[k + 1]);
  }
  std::sort(blade1.begin(), blade1.end()), std::sort(blade2.begin(), blade2.end());
  ASSERT_EQ(blade1.size(), 40u);
  ASSERT_EQ(blade2.size(), 40u);
  double erodedMass = 0;
  for (auto& E : model.elements) {
    if (E.body >= 0) continue;
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
    auto epsp = Kokkos::create_mirror_view_and_copy(HostSpace(), E.epsp);
    auto damage = Kokkos::create_mirror_view_and_copy(HostSpace(), E.damage);
    auto status = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
    auto mass = Kokkos::create_mirror_view_and_copy(HostSpace(), E.mass);
    for (int el = 0; el < E.numElements(); ++el) {
      if (gid(el) == blade2[0]) epsp(el) = 0.0375;
      if (gid(el) == blade2[1]) epsp(el) = 0.0125, damage(el) = 0.625;
      if (gid(el) == blade2[2] || gid(el) == blade2[3]) status(el) = 1, erodedMass += mass(el);
      if (gid(el) == blade1[0]) epsp(el) = 0.002;
    }
    Kokkos::deep_copy(E.epsp, epsp);
    Kokkos::deep_copy(E.damage, damage);
    Kokkos::deep_copy(E.status, status);
  }
  std::vector<double> m{erodedMass};
  model.sumAll(m);
  const GlobalSums s = sim.sums();
  EXPECT_EQ(historyColumn(s, column(2, "max_plastic_strain")), 0.0375);
  EXPECT_EQ(historyColumn(s, column(2, "max_damage")), 0.625);
  EXPECT_NEAR(historyColumn(s, column(2, "eroded_mass")), m[0], 1e-15);
  EXPECT_GT(m[0], 0.0);
  EXPECT_EQ(historyColumn(s, column(1, "max_plastic_strain")), 0.002);
  EXPECT_EQ(historyColumn(s, column(1, "eroded_mass")), 0.0);
  EXPECT_EQ(historyColumn(s, column(3, "max_plastic_strain")), 0.0);
  EXPECT_EQ(historyColumn(s, column(3, "max_damage")), 0.0);
}

// Erosion at a tip: the nodes it frees leave the tip's mean (eq. (77) through live elements).
// Blade 1's two tip elements (r = 290 ... 300 mm) share two of their six tip nodes; one erodes
// and its four free nodes are moved 100 mm along the axis: the tip deflection stays that of
// the remaining element's nodes (a plain mean over all six would move by 67 mm).
TEST(BladeMonitor, NodesFreedByErosionLeaveTheTip) {
  const ScratchDirectory dir("blade-monitor-erosion");
  Simulation sim(inputFile("blade_monitor.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const double before = historyColumn(sim.sums(), column(1, "tip_axial"));
  // Blade 1 lies along +y: its tip elements have all their nodes at y >= 290 - 1e-9 about the
  // axis x; the one with the lower mesh id erodes.
  auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x0);
  auto ngid = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.gid);
  std::vector<double> tipEls;  // (element id, its node ids ...) of this rank's tip elements
  for (auto& E : model.elements) {
    if (E.body >= 0) continue;
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
    auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
    for (int el = 0; el < E.numElements(); ++el) {
      bool tip = true;
      for (int a = 0; a < 8; ++a)
        tip = tip && x0(conn(el, a), 1) > 290 - 1e-9 && std::fabs(x0(conn(el, a), 2)) < 10;
      if (!tip) continue;
      tipEls.push_back(double(gid(el)));
      for (int a = 0; a < 8; ++a) tipEls.push_back(double(ngid(conn(el, a))));
    }
  }
  const std::vector<double> all = model.allGather(tipEls);
  ASSERT_EQ(all.size(), 18u);  // two elements, nine numbers each
  const int gone = all[0] < all[9] ? 0 : 9, kept = 9 - gone;
  std::vector<long long> freed;
  for (int a = 1; a <= 8; ++a) {
    bool shared = false;
    for (int b = 1; b <= 8; ++b) shared = shared || all[size_t(gone + a)] == all[size_t(kept + b)];
    if (!shared) freed.push_back((long long)all[size_t(gone + a)]);
  }
  ASSERT_EQ(freed.size(), 4u);
  for (auto& E : model.elements) {
    if (E.body >= 0) continue;
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
    auto status = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
    for (int el = 0; el < E.numElements(); ++el)
      if (double(gid(el)) == all[size_t(gone)]) status(el) = 1;
    Kokkos::deep_copy(E.status, status);
  }
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
  for (int i = 0; i < model.nodes.count; ++i)
    if (std::find(freed.begin(), freed.end(), (long long)ngid(i)) != freed.end()) x(i, 0) += 100;
  Kokkos::deep_copy(model.nodes.x, x);
  const double after = historyColumn(sim.sums(), column(1, "tip_axial"));
  // The reference: the kept element's tip nodes (r = 300 mm), each with the weight 1 / (its
  // elements): 1 for its own two, 1/2 for the two it shares; the axial displacement at t = 0.
  auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.counted);
  std::vector<double> u;  // (weight, axial displacement) of this rank's counted copies
  for (int i = 0; i < model.nodes.count; ++i) {
    if (!counted(i) || !(x0(i, 1) > 300 - 1e-9) || !(std::fabs(x0(i, 2)) < 10)) continue;
    for (int a = 1; a <= 8; ++a)
      if (double(ngid(i)) == all[size_t(kept + a)]) {
        bool shared = false;
        for (int b = 1; b <= 8; ++b) shared = shared || all[size_t(gone + b)] == double(ngid(i));
        u.push_back(shared ? 0.5 : 1.0), u.push_back(x(i, 0) - x0(i, 0));
      }
  }
  const std::vector<double> nodes = model.allGather(u);
  ASSERT_EQ(nodes.size(), 8u);  // four tip nodes
  double num = 0, den = 0;
  for (size_t k = 0; k < nodes.size(); k += 2) num += nodes[k] * nodes[k + 1], den += nodes[k];
  if (Comm::world().root())
    std::printf(
        "[ BladeMonitor ] tip axial deflection %.4e mm intact, %.4e mm after the erosion "
        "(the kept element's tip nodes: %.4e mm)\n",
        before, after, num / den);
  EXPECT_NEAR(after, num / den, 1e-12);
}

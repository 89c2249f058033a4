// Failure by maximum velocity (METHOD.md §3, theory.md §3.3): a particle faster than its part's
// `Max Velocity` is deactivated: it stops interacting (no force on it, none from it), moves on
// at its last velocity and keeps STATUS = 2.
//
// Input (input/verification/max_velocity.xml): a 3 x 3 x 3 bullet at 200 m/s, 5 mm in front of a
// 6 x 6 x 6 target at rest, both elastic aluminium; at 0.06 ms the bullet would be well inside
// the target.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

// The input with the Max Velocity of the target and of the bullet replaced, written into `dir`.
std::string withLimits(const std::string& dir, double target, double bullet) {
  const std::string file = dir + "/max_velocity.xml";
  if (Comm::world().root()) {
    std::ifstream in(inputFile("max_velocity.xml"));
    std::stringstream s;
    s << in.rdbuf();
    std::string xml = s.str();
    auto replace = [&](const std::string& from, const std::string& to) {
      const size_t at = xml.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      xml.replace(at, from.size(), to);
    };
    const std::string key = "<Parameter name=\"Max Velocity\" type=\"double\" value=\"";
    replace(key + "0\"/>", key + std::to_string(target) + "\"/>");
    replace(key + "100\"/>", key + std::to_string(bullet) + "\"/>");
    std::filesystem::create_directories(dir);
    std::ofstream(file) << xml;
  }
  Comm::world().barrier();
  return file;
}

struct PartState {
  long long active = 0, deactivated = 0, other = 0;
  double vmaxActive = 0;  // largest speed of an active particle
  double smax = 0;        // largest |S| component or |p|
};

PartState partState(const Model& model, int part) {
  const auto& P = model.particles;
  auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), P.status);
  auto pt = Kokkos::create_mirror_view_and_copy(HostSpace(), P.part);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), P.v);
  auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), P.S);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), P.p);
  PartState s;
  for (int i = 0; i < P.numOwned; ++i) {
    if (pt(i) != part) continue;
    if (st(i) == kActive) {
      ++s.active;
      s.vmaxActive = std::max(s.vmaxActive, std::hypot(v(i, 0), v(i, 1), v(i, 2)));
    } else if (st(i) == kDeactivated) {
      ++s.deactivated;
    } else {
      ++s.other;
    }
    for (int k = 0; k < 6; ++k) s.smax = std::max(s.smax, std::fabs(S(i, k)));
    s.smax = std::max(s.smax, std::fabs(p(i)));
  }
  const Comm& c = Comm::world();
  s.active = c.sumAll(s.active), s.deactivated = c.sumAll(s.deactivated);
  s.other = c.sumAll(s.other);
  s.vmaxActive = c.maxAll(s.vmaxActive), s.smax = c.maxAll(s.smax);
  return s;
}

}  // namespace

// The bullet (200 m/s, limit 100 m/s) is deactivated at t = 0 and passes through the target,
// which stays exactly at rest and unstressed; the bullet's particles fly on at 200 m/s.
TEST(SphFailure, DeactivatedParticlesDoNotInteract) {
  const ScratchDirectory dir("failure-pass-through");
  Simulation sim(inputFile("max_velocity.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const int target = model.partId("target"), bullet = model.partId("bullet");
  const PartState b0 = partState(model, bullet);
  EXPECT_EQ(b0.deactivated, 27) << "the bullet must be deactivated at t = 0";
  EXPECT_EQ(b0.active, 0);
  sim.run();
  const PartState t1 = partState(model, target), b1 = partState(model, bullet);
  if (Comm::world().root())
    std::printf(
        "[ SphFailure ] pass-through to t = %.3f ms: target %lld active, max speed %.3g, "
        "max |S|, |p| %.3g; bullet %lld deactivated\n",
        model.t.time, t1.active, t1.vmaxActive, t1.smax, b1.deactivated);
  EXPECT_EQ(t1.active, 216);
  EXPECT_EQ(t1.vmaxActive, 0.0) << "the target felt the deactivated bullet";
  EXPECT_EQ(t1.smax, 0.0) << "the target felt the deactivated bullet";
  EXPECT_EQ(b1.deactivated, 27);
  // Ballistic flight: x = x0 + v0 t, v = v0.
  const auto& P = model.particles;
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x0);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), P.v);
  auto pt = Kokkos::create_mirror_view_and_copy(HostSpace(), P.part);
  double err = 0;
  for (int i = 0; i < P.numOwned; ++i) {
    if (pt(i) != bullet) continue;
    err = std::max(err, std::fabs(x(i, 0) - (x0(i, 0) + 200 * model.t.time)));
    err = std::max(err, std::fabs(x(i, 1) - x0(i, 1)) + std::fabs(x(i, 2) - x0(i, 2)));
    err = std::max(err, std::fabs(v(i, 0) - 200) + std::fabs(v(i, 1)) + std::fabs(v(i, 2)));
  }
  EXPECT_LT(Comm::world().maxAll(err), 1e-9);
}

// The same input with the bullet's limit above its speed (300 m/s) and the target's at 40 m/s:
// the bullet strikes the target (the control: without deactivation the blocks interact), and
// the particles the impact throws faster than 40 m/s are deactivated as they pass it. After
// every step no active target particle is faster than the limit, the number deactivated never
// falls, and a deactivated particle's velocity never changes again.
TEST(SphFailure, LimitCrossedDuringImpact) {
  const ScratchDirectory dir("failure-impact");
  const std::string input = withLimits(dir, 40, 300);
  Simulation sim(input, quietRun(std::string(dir) + "/out"));
  sim.setup();
  Model& model = sim.model();
  const int target = model.partId("target"), bullet = model.partId("bullet");
  EXPECT_EQ(partState(model, bullet).active, 27);
  const double end = model.input.sublist("Time").real("End Time");
  long long lastCount = 0, steps = 0;
  double firstTime = -1, vmaxTarget = 0;
  bool frozen = true;
  std::map<long long, std::array<double, 3>> seen;  // gid -> velocity at deactivation (this rank)
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    ++steps;
    const PartState t = partState(model, target);
    vmaxTarget = std::max(vmaxTarget, t.vmaxActive);
    ASSERT_LE(t.vmaxActive, 40.0) << "an active target particle is faster than its limit at step "
                                  << steps;
    ASSERT_GE(t.deactivated, lastCount) << "a deactivated particle came back at step " << steps;
    ASSERT_EQ(t.active + t.deactivated, 216) << "at step " << steps;
    if (t.deactivated > 0 && firstTime < 0) firstTime = model.t.time;
    lastCount = t.deactivated;
    const auto& P = model.particles;
    auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), P.status);
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), P.gid);
    auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), P.v);
    for (int i = 0; i < P.numOwned; ++i) {
      if (st(i) != kDeactivated) continue;
      const std::array<double, 3> vi = {v(i, 0), v(i, 1), v(i, 2)};
      auto [it, added] = seen.emplace((long long)gid(i), vi);
      if (!added && it->second != vi) frozen = false;
    }
  }
  const PartState t = partState(model, target), b = partState(model, bullet);
  if (Comm::world().root())
    std::printf(
        "[ SphFailure ] impact, %lld steps: first deactivation at t = %.4f ms; %lld of 216 "
        "target particles deactivated, fastest active target particle %.1f m/s; bullet %lld "
        "active, %lld "
        "deactivated\n",
        steps, firstTime, t.deactivated, vmaxTarget, b.active, b.deactivated);
  EXPECT_GT(t.deactivated, 0) << "the impact deactivated no target particle";
  EXPECT_GT(t.active, 0);
  EXPECT_GT(t.smax, 0.0) << "the bullet did not strike the target";
  EXPECT_EQ(b.deactivated, 0);
  EXPECT_TRUE(Comm::world().anyAll(!frozen) == false)
      << "a deactivated particle's velocity changed: it still interacts";
}

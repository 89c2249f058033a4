// Johnson-Cook damage and failure (theory.md §3.3, eqs. (58)-(62)): D = sum dep / ef with
// ef = [D1 + D2 exp(D3 s*)][1 + D4 ln rate*][1 + D5 T*], s* = -p/q; a point fails at D = 1.
//
// The Ti-6Al-4V constants D1 = -0.09, D2 = 0.25, D3 = -0.5 (and D4 = 0.014, D5 = 3.87 at the
// material points) are driven at constant triaxiality through uniaxial tension (s* = 1/3),
// shear (s* = 0) and equibiaxial tension (s* = 2/3); each item must fail when its plastic
// strain reaches the analytic ef(s*) within 2 %:
//   - JohnsonCookDamage.ParticlesFailAtTheFailureStrain: particles (ParticleSet views, through
//     Material::update as the SPH solver calls it) given the strain rate, the density that makes
//     the pressure -s* q, and a temperature held at T* = 0 or 0.2; the rate and temperature
//     factors enter ef;
//   - JohnsonCookDamage.Hex8FailsAtTheFailureStrain: a hex8 element in a uniform state driven by
//     node velocities (input/verification/jc_damage_hex8_*.xml: one element, held by one of the
//     ranks at 2 ranks since issue 17's fix of RCB for fewer items than ranks); it erodes
//     (STATUS 1, no stress) and DAMAGE / FAILED_POINTS are in the Exodus results;
//   - JohnsonCookDamage.ShellFailsAtTheFailureStrain: the same with Johnson-Cook shells
//     (jc_damage_shell_*.xml), plane stress.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "modules/materials/Material.hpp"
#include "tests/unit/ExodusTestUtil.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

constexpr double kD1 = -0.09, kD2 = 0.25, kD3 = -0.5, kD4 = 0.014, kD5 = 3.87;

// theory.md eq. (59), computed here independently of the code.
double failureStrain(double triax, double rateStar = 1, double tstar = 0, bool full = false) {
  double ef = kD1 + kD2 * std::exp(kD3 * triax);
  if (full) ef *= (1 + kD4 * std::log(std::max(rateStar, 1.0))) * (1 + kD5 * tstar);
  return ef;
}

struct State {
  const char* name;
  double triax;
};
const State kStates[] = {{"uniaxial", 1.0 / 3.0}, {"shear", 0.0}, {"biaxial", 2.0 / 3.0}};

// ------------------------------------------------------------------ particles / points ---

TEST(JohnsonCookDamage, ParticlesFailAtTheFailureStrain) {
  Simulation sim(inputFile("jc_damage_points.xml"), quietRun(""));  // the input only
  const Material& mat = materials(sim.model())[0];
  ASSERT_TRUE(mat.hasDamage());
  const double K = mat.bulkModulus(), rho0 = mat.density();
  const double rate = 10.0, rate0 = 1e-3, dt = 2e-5;  // 1/ms, 1/ms, ms: dep ~ 2e-4 per step
  const double tmelt = 1878, troom = 293;
  const std::vector<double> tstars = {0.0, 0.2};
  // Points: every state at every temperature.
  const int n = int(std::size(kStates) * tstars.size());
  ParticleSet P;
  P.resize(n);
  P.numOwned = n;
  MaterialPoints pts;  // as SphSolver::updateMaterials builds them
  pts.count = P.numOwned;
  pts.material = P.material, pts.status = P.status, pts.rho = P.rho, pts.e = P.e;
  pts.p = P.p, pts.c = P.c, pts.epsp = P.epsp, pts.S = P.S, pts.D = P.D, pts.W = P.W;
  pts.damage = P.damage, pts.T = P.temperature;
  auto hT = Kokkos::create_mirror(P.temperature);  // a copy: the held temperatures
  auto hD = Kokkos::create_mirror_view(P.D);
  std::vector<double> triax(static_cast<size_t>(n)), tstar(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    triax[size_t(i)] = kStates[size_t(i) % std::size(kStates)].triax;
    tstar[size_t(i)] = tstars[size_t(i) / std::size(kStates)];
    hT(i) = troom + tstar[size_t(i)] * (tmelt - troom);
    // The deviatoric stretch of each state (the triaxiality comes from the pressure; the
    // direction only has to be deviatoric with sqrt(2/3 D:D) = rate).
    for (int k = 0; k < 6; ++k) hD(i, k) = 0;
    hD(i, 0) = rate, hD(i, 1) = hD(i, 2) = -0.5 * rate;
  }
  Kokkos::deep_copy(P.D, hD);
  std::vector<double> failedAt(static_cast<size_t>(n), -1), q(static_cast<size_t>(n), 0);
  auto hr = Kokkos::create_mirror_view(P.rho);
  for (int step = 0; step < 20000; ++step) {
    // The density that gives p = -s* q with the last von Mises stress (linear bulk EOS).
    for (int i = 0; i < n; ++i) hr(i) = rho0 * (1 - triax[size_t(i)] * q[size_t(i)] / K);
    Kokkos::deep_copy(P.rho, hr);
    // The temperature held at its T* (the plastic work would heat the points, eq. (26b)).
    Kokkos::deep_copy(P.temperature, hT);
    mat.update(pts, 0, dt);
    auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), P.S);
    auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), P.status);
    auto ep = Kokkos::create_mirror_view_and_copy(HostSpace(), P.epsp);
    bool all = true;
    for (int i = 0; i < n; ++i) {
      std::array<double, 6> s;
      for (int k = 0; k < 6; ++k) s[size_t(k)] = S(i, k);
      q[size_t(i)] = vonMises(s);
      if (st(i) == kEroded && failedAt[size_t(i)] < 0) failedAt[size_t(i)] = ep(i);
      all = all && failedAt[size_t(i)] >= 0;
    }
    if (all) break;
  }
  auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), P.S);
  auto dmg = Kokkos::create_mirror_view_and_copy(HostSpace(), P.damage);
  for (int i = 0; i < n; ++i) {
    const double ef = failureStrain(triax[size_t(i)], rate / rate0, tstar[size_t(i)], true);
    std::printf(
        "[ JohnsonCookDamage ] particle, %-8s s* = %.4f, T* = %.1f, rate* = %.0e: "
        "failed at ep = %.5f, analytic ef = %.5f (%+.3f %%), D = %.4f\n",
        kStates[size_t(i) % std::size(kStates)].name, triax[size_t(i)], tstar[size_t(i)],
        rate / rate0, failedAt[size_t(i)], ef, 100 * (failedAt[size_t(i)] / ef - 1), dmg(i));
    ASSERT_GT(failedAt[size_t(i)], 0) << "particle " << i << " never failed";
    EXPECT_NEAR(failedAt[size_t(i)], ef, 0.02 * ef) << "particle " << i;
    EXPECT_GE(dmg(i), 1.0);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(S(i, k), 0.0) << "failed particle keeps a deviator";
  }
}

// ------------------------------------------------------------------------ one element ---

struct ElementRun {
  double epMin = 0, epMax = 0;  // smallest and largest plastic strain of the points at the end
  double damage = 0;            // largest damage
  double triaxMin = 1e9, triaxMax = -1e9;  // over the plastic steps before failure
  long long active = -1;                   // elements still active at the end
  double stressAfter = 0;                  // largest |stress| of a failed element
  std::vector<double> exodus;              // last frame: DAMAGE, FAILED_POINTS, STATUS (rank 0)
};

// Runs `input` (one element in block 0, on one rank at 2 ranks) to its end time,
// watching the elements after every step.
ElementRun runElement(const std::string& input, const std::string& dirName) {
  const ScratchDirectory dir(dirName);
  Simulation sim(input, quietRun(dir));
  sim.setup();
  ElementRun r;
  const Comm& c = Comm::world();
  double lastEp = 0;
  stepToEnd(sim, [&](Model& model) {
    const ElementBlockData& E = model.elements[0];
    double ep = 0, tmin = 1e9, tmax = -1e9, smax = 0;
    long long active = 0;
    if (E.numElements() > 0) {
      auto hep = Kokkos::create_mirror_view_and_copy(HostSpace(), E.epsp);
      auto hS = Kokkos::create_mirror_view_and_copy(HostSpace(), E.S);
      auto hp = Kokkos::create_mirror_view_and_copy(HostSpace(), E.p);
      auto hst = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
      const int per = E.pointsPerElement();
      for (int el = 0; el < E.numElements(); ++el) {
        active += hst(el) == 0 ? 1 : 0;
        for (int k = el * per; k < (el + 1) * per; ++k) {
          ep = std::max(ep, hep(k));
          std::array<double, 6> s;
          for (int q = 0; q < 6; ++q) s[size_t(q)] = hS(k, q);
          const double q = vonMises(s);
          if (hst(el) == 0 && q > 0)
            tmin = std::min(tmin, -hp(k) / q), tmax = std::max(tmax, -hp(k) / q);
          if (hst(el) != 0) {
            for (int q2 = 0; q2 < 6; ++q2) smax = std::max(smax, std::fabs(hS(k, q2)));
            smax = std::max(smax, std::fabs(hp(k)));
          }
        }
      }
    }
    ep = c.maxAll(ep), active = c.sumAll(active), smax = c.maxAll(smax);
    tmin = c.minAll(tmin), tmax = c.maxAll(tmax);
    if (active > 0 && ep > lastEp + 1e-12 && ep > 0.01) {
      // Plastic steps past the elastic transient: the triaxiality the damage saw.
      r.triaxMin = std::min(r.triaxMin, tmin), r.triaxMax = std::max(r.triaxMax, tmax);
    }
    r.stressAfter = std::max(r.stressAfter, smax);
    lastEp = ep;
    r.active = active;
  });
  sim.run();  // at the end time already: writes the last frame
  {
    const ElementBlockData& E = sim.model().elements[0];
    double d = 0, lo = 1e9, hi = 0;
    if (E.numElements() > 0) {
      auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), E.damage);
      auto ep = Kokkos::create_mirror_view_and_copy(HostSpace(), E.epsp);
      for (int k = 0; k < int(h.extent(0)); ++k)
        d = std::max(d, h(k)), lo = std::min(lo, ep(k)), hi = std::max(hi, ep(k));
    }
    r.damage = c.maxAll(d), r.epMin = c.minAll(lo), r.epMax = c.maxAll(hi);
  }
  if (c.root()) {
    // The last frame's DAMAGE, FAILED_POINTS and STATUS of the element.
    r.exodus = lastFrameElementValues(sim.resultsFile(), {"DAMAGE", "FAILED_POINTS", "STATUS"});
  }
  return r;
}

void checkElement(const char* kind) {
  for (const State& s : kStates) {
    SCOPED_TRACE(std::string(kind) + " " + s.name);
    const std::string input = inputFile(std::string("jc_damage_") + kind + "_" + s.name + ".xml");
    const ElementRun r = runElement(input, std::string("jc-damage-") + kind + "-" + s.name);
    const double ef = failureStrain(s.triax);
    if (Comm::world().root())
      std::printf(
          "[ JohnsonCookDamage ] %-5s %-8s s* = %.4f (seen %.4f .. %.4f): failed at "
          "ep = %.5f .. %.5f, analytic ef = %.5f (%+.3f %%), D = %.4f, %lld active\n",
          kind, s.name, s.triax, r.triaxMin, r.triaxMax, r.epMin, r.epMax, ef,
          100 * (r.epMax / ef - 1), r.damage, r.active);
    EXPECT_EQ(r.active, 0) << "an element did not fail";
    EXPECT_NEAR(r.epMin, ef, 0.02 * ef);
    EXPECT_NEAR(r.epMax, ef, 0.02 * ef);
    EXPECT_GE(r.damage, 1.0);
    EXPECT_LT(r.damage, 1.05);  // failed at the step it reached 1
    EXPECT_EQ(r.stressAfter, 0.0) << "a failed element carries stress";
    if (Comm::world().root()) {
      ASSERT_EQ(r.exodus.size(), 3u);
      EXPECT_GE(r.exodus[0], 1.0) << "DAMAGE in the results";
      EXPECT_GE(r.exodus[1], 1.0) << "FAILED_POINTS in the results";
      EXPECT_EQ(r.exodus[2], 1.0) << "STATUS in the results";
    }
  }
}

TEST(JohnsonCookDamage, Hex8FailsAtTheFailureStrain) {
  checkElement("hex8");
}

TEST(JohnsonCookDamage, ShellFailsAtTheFailureStrain) {
  checkElement("shell");
}

}  // namespace

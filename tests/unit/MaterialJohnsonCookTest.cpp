// Johnson-Cook thermal softening (theory.md eqs. 26, 26a, 26b): sigma_y = (A + B ep^n)(1 + C ln
// rate*)(1 - T*^m), T* = (T - T_room)/(T_melt - T_room), T the point's temperature, raised by
// the Taylor-Quinney share chi of the plastic work, dT = chi sigma_y dep / (rho c_p).
//
// MaterialJohnsonCook.ThermalSoftening: points of the two materials of
// input/verification/johnson_cook.xml ("thermal" with T_melt = 1800 K, T_room = 300 K, c_p =
// 477 J/(kg K), m = 1.3; "isothermal" the same without the thermal parameters) are driven far
// past yield in one step of a deviatoric stretch, each at its own temperature; after the return
// the von Mises stress must lie on the yield surface computed here from the formula, at the
// plastic strain the return reached. A point at room temperature with a large internal energy
// (shock heating, viscous heating) must not soften: the temperature is not the energy's.
//
// MaterialJohnsonCook.PlasticWorkHeats: a point of "adiabatic" (no hardening, no rate term,
// m = 1) stretched over 2,000 steps to a plastic strain of about 2: its temperature follows
// T* = 1 - exp(-k ep), k = chi A / (rho c_p (T_melt - T_room)), and its stress q = A (1 - T*);
// "adiabatic_half" (chi = 0.45) follows the same curve with k / 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/Simulation.hpp"
#include "modules/materials/Material.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

constexpr double kA = 0.35, kB = 0.275, kN = 0.36, kC = 0.022, kRate0 = 1e-3;
constexpr double kM = 1.3, kTroom = 300, kTmelt = 1800, kCp = 477;
constexpr double kRate = 100;  // 1/ms: the deviatoric strain rate of the stretch
constexpr double kDt = 1e-4;   // ms: one step, trial von Mises 3 G rate dt = 2.3 GPa >> A

struct Result {
  double q, ep;
};

// One material update of points at temperatures `T` and specific energies `e` under the stretch
// D = rate diag(1, -1/2, -1/2) (deviatoric: sqrt(2/3 D:D) = rate).
std::vector<Result> stretch(const Material& mat, const std::vector<double>& T,
                            const std::vector<double>& e) {
  const int n = int(T.size());
  MaterialPoints pts;
  pts.count = n;
  pts.material = IntView("mat", n), pts.status = IntView("st", n);
  pts.rho = ScalarView("rho", n), pts.e = ScalarView("e", n), pts.p = ScalarView("p", n);
  pts.c = ScalarView("c", n), pts.epsp = ScalarView("ep", n), pts.T = ScalarView("T", n);
  pts.S = SymTensorView("S", n), pts.D = SymTensorView("D", n), pts.W = Vec3View("W", n);
  auto he = Kokkos::create_mirror_view(pts.e);
  auto hT = Kokkos::create_mirror_view(pts.T);
  auto hr = Kokkos::create_mirror_view(pts.rho);
  auto hD = Kokkos::create_mirror_view(pts.D);
  for (int i = 0; i < n; ++i) {
    he(i) = e[size_t(i)], hT(i) = T[size_t(i)], hr(i) = mat.density();
    hD(i, 0) = kRate, hD(i, 1) = hD(i, 2) = -0.5 * kRate;
  }
  Kokkos::deep_copy(pts.e, he), Kokkos::deep_copy(pts.T, hT);
  Kokkos::deep_copy(pts.rho, hr), Kokkos::deep_copy(pts.D, hD);
  mat.update(pts, 0, kDt);  // material ids are all 0 here
  auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), pts.S);
  auto ep = Kokkos::create_mirror_view_and_copy(HostSpace(), pts.epsp);
  std::vector<Result> r(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::array<double, 6> s;
    for (int k = 0; k < 6; ++k) s[size_t(k)] = S(i, k);
    r[size_t(i)] = {vonMises(s), ep(i)};
  }
  return r;
}

// The yield stress of eq. (26) times the softening of eq. (26a), computed here independently.
double yieldStress(double ep, double T, bool thermal) {
  double sy = (kA + kB * std::pow(ep, kN)) * (1 + kC * std::log(kRate / kRate0));
  if (!thermal) return sy;
  const double ts = (T - kTroom) / (kTmelt - kTroom);
  if (ts <= 0) return sy;
  if (ts >= 1) return 0;
  return sy * (1 - std::pow(ts, kM));
}

const Material& byName(Model& model, const std::string& name) {
  const MaterialLibrary& lib = materials(model);
  for (int k = 0; k < lib.size(); ++k)
    if (lib[k].name() == name) return lib[k];
  throw std::runtime_error("no material " + name);
}

}  // namespace

TEST(MaterialJohnsonCook, ThermalSoftening) {
  Simulation sim(inputFile("johnson_cook.xml"), quietRun(""));  // the input only
  const Material& thermal = byName(sim.model(), "thermal");
  const Material& iso = byName(sim.model(), "isothermal");
  const double G = thermal.shearModulus();
  // Homologous temperatures T* and the temperatures that give them; the energy is 0.
  const std::vector<double> tstar = {-0.2, 0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 1.0, 1.3};
  std::vector<double> T, e;
  for (double t : tstar) T.push_back(kTroom + t * (kTmelt - kTroom)), e.push_back(0);
  const auto rt = stretch(thermal, T, e), ri = stretch(iso, T, e);
  const double qTrial = 3 * G * kRate * kDt;
  for (size_t k = 0; k < T.size(); ++k) {
    const double sy = yieldStress(rt[k].ep, T[k], true);
    std::printf(
        "[ MaterialJohnsonCook ] T* = %5.2f (T = %6.1f K): q = %.6f GPa, formula %.6f at "
        "ep = %.5f; isothermal q = %.6f GPa\n",
        tstar[k], T[k], rt[k].q, sy, rt[k].ep, ri[k].q);
    // On the softened yield surface at the plastic strain reached...
    EXPECT_NEAR(rt[k].q, sy, 1e-9 * kA) << "T* = " << tstar[k];
    // ...and that plastic strain is the radial return's: q = q_trial - 3 G dep (0 once melted).
    if (tstar[k] < 1) {
      EXPECT_NEAR(rt[k].q, qTrial - 3 * G * rt[k].ep, 1e-9 * kA);
    }
    // The isothermal material ignores the temperature.
    EXPECT_NEAR(ri[k].q, ri[0].q, 1e-12 * kA);
    EXPECT_NEAR(ri[k].q, yieldStress(ri[k].ep, T[k], false), 1e-9 * kA);
  }
  // At and below room temperature the two materials agree exactly; above it the thermal one is
  // softer, monotonically, and has no strength at and above the melt.
  EXPECT_EQ(rt[0].q, ri[0].q);
  EXPECT_EQ(rt[1].q, ri[1].q);
  for (size_t k = 2; k < T.size(); ++k) {
    if (tstar[k] < 1) {
      EXPECT_LT(rt[k].q, rt[k - 1].q) << "T* = " << tstar[k];
    } else {
      EXPECT_EQ(rt[k].q, 0.0) << "T* = " << tstar[k];
    }
  }
  // A value by hand, T* = 0.5 at ep = 0.00871 (rounded): (0.35 + 0.275 x 0.00871^0.36)
  // (1 + 0.022 ln 1e5)(1 - 0.5^1.3) = 0.39986 x 1.25328 x 0.59387 = 0.29761 GPa.
  EXPECT_NEAR(rt[4].q, 0.29761, 2e-5);
  // Internal energy is not temperature: at room temperature with e = 1e6 J/kg (shock or
  // viscous heating; T_room + e / c_p would be 2,400 K, past the melt) the point is as strong
  // as the isothermal one.
  const auto hot = stretch(thermal, {kTroom}, {1e6});
  const auto cold = stretch(iso, {kTroom}, {1e6});
  std::printf("[ MaterialJohnsonCook ] T = T_room, e = 1e6 J/kg: q = %.6f GPa, isothermal %.6f\n",
              hot[0].q, cold[0].q);
  EXPECT_EQ(hot[0].q, cold[0].q);
}

// theory.md eq. (26b): adiabatic heating by the plastic work at a single point.
TEST(MaterialJohnsonCook, PlasticWorkHeats) {
  Simulation sim(inputFile("johnson_cook.xml"), quietRun(""));  // the input only
  constexpr double A = 1.098, rho = 4.428e-6, cp = 141, tr = 293, tm = 1878;
  for (const auto& [name, chi] :
       {std::make_pair("adiabatic", 0.9), std::make_pair("adiabatic_half", 0.45)}) {
    SCOPED_TRACE(name);
    const Material& mat = byName(sim.model(), name);
    EXPECT_EQ(mat.initialTemperature(), tr);
    const double k = chi * A / (rho * cp * (tm - tr));
    MaterialPoints pts;
    pts.count = 1;
    pts.material = IntView("mat", 1), pts.status = IntView("st", 1);
    pts.rho = ScalarView("rho", 1), pts.e = ScalarView("e", 1), pts.p = ScalarView("p", 1);
    pts.c = ScalarView("c", 1), pts.epsp = ScalarView("ep", 1), pts.T = ScalarView("T", 1);
    pts.S = SymTensorView("S", 1), pts.D = SymTensorView("D", 1), pts.W = Vec3View("W", 1);
    Kokkos::deep_copy(pts.rho, rho), Kokkos::deep_copy(pts.T, tr);
    const double rate = 10, dt = 1e-4;  // 1/ms, ms: dep = 1e-3 per step once flowing
    auto hD = Kokkos::create_mirror_view(pts.D);
    hD(0, 0) = rate, hD(0, 1) = hD(0, 2) = -0.5 * rate;
    Kokkos::deep_copy(pts.D, hD);
    double worst = 0, worstQ = 0, ep = 0, ts = 0;
    for (int step = 0; step < 2000; ++step) {
      mat.update(pts, 0, dt);
      auto hS = Kokkos::create_mirror_view_and_copy(HostSpace(), pts.S);
      std::array<double, 6> s6;
      for (int c = 0; c < 6; ++c) s6[size_t(c)] = hS(0, c);
      ep = Kokkos::create_mirror_view_and_copy(HostSpace(), pts.epsp)(0);
      const double T = Kokkos::create_mirror_view_and_copy(HostSpace(), pts.T)(0);
      ts = (T - tr) / (tm - tr);
      worst = std::max(worst, std::fabs(ts - (1 - std::exp(-k * ep))));
      // The stress of this step is on the yield surface of the temperature it started at.
      if (ep > 0) worstQ = std::max(worstQ, std::fabs(vonMises(s6) / A - (1 - ts)));
    }
    std::printf(
        "[ MaterialJohnsonCook ] %s: chi = %.2f, ep = %.4f, T* = %.6f against 1 - exp(-k ep) = "
        "%.6f (largest difference %.2e), q / A - (1 - T*) at most %.2e\n",
        name, chi, ep, ts, 1 - std::exp(-k * ep), worst, worstQ);
    EXPECT_GT(ep, 1.9);
    // The update heats by the flow stress of the step's start temperature (explicit in T):
    // T*_n = 1 - (1 - k dep)^n, within k^2 ep dep / 2 = 1e-3 k^2 of the exact curve.
    EXPECT_LT(worst, 1e-3 * k * k + 1e-12);
    // One step's heating: q changes by k dep (1 - T*) A within a step.
    EXPECT_LT(worstQ, 2e-3 * k);
  }
}

// Johnson-Cook thermal softening (theory.md eqs. 26, 26a): sigma_y = (A + B ep^n)(1 + C ln
// rate*)(1 - T*^m), T* = (T - T_room)/(T_melt - T_room), T = T_room + e / c_p.
//
// Points of the two materials of input/verification/johnson_cook.xml ("thermal" with T_melt =
// 1800 K, T_room = 300 K, c_p = 477 J/(kg K), m = 1.3; "isothermal" the same without the thermal
// parameters) are driven far past yield in one step of a deviatoric stretch, each at its own
// internal energy; after the return the von Mises stress must lie on the yield surface computed
// here from the formula, at the plastic strain the return reached.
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

// One material update of points at specific energies `e` under the stretch
// D = rate diag(1, -1/2, -1/2) (deviatoric: sqrt(2/3 D:D) = rate).
std::vector<Result> stretch(const Material& mat, const std::vector<double>& e) {
  const int n = int(e.size());
  MaterialPoints pts;
  pts.count = n;
  pts.material = IntView("mat", n), pts.status = IntView("st", n);
  pts.rho = ScalarView("rho", n), pts.e = ScalarView("e", n), pts.p = ScalarView("p", n);
  pts.c = ScalarView("c", n), pts.epsp = ScalarView("ep", n);
  pts.S = SymTensorView("S", n), pts.D = SymTensorView("D", n), pts.W = Vec3View("W", n);
  auto he = Kokkos::create_mirror_view(pts.e);
  auto hr = Kokkos::create_mirror_view(pts.rho);
  auto hD = Kokkos::create_mirror_view(pts.D);
  for (int i = 0; i < n; ++i) {
    he(i) = e[size_t(i)], hr(i) = mat.density();
    hD(i, 0) = kRate, hD(i, 1) = hD(i, 2) = -0.5 * kRate;
  }
  Kokkos::deep_copy(pts.e, he), Kokkos::deep_copy(pts.rho, hr), Kokkos::deep_copy(pts.D, hD);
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
double yieldStress(double ep, double e, bool thermal) {
  double sy = (kA + kB * std::pow(ep, kN)) * (1 + kC * std::log(kRate / kRate0));
  if (!thermal) return sy;
  const double ts = e / kCp / (kTmelt - kTroom);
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
  // Homologous temperatures T* and the energies that give them, e = T* c_p (T_melt - T_room).
  const std::vector<double> tstar = {-0.2, 0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 1.0, 1.3};
  std::vector<double> e;
  for (double t : tstar) e.push_back(t * kCp * (kTmelt - kTroom));
  const auto rt = stretch(thermal, e), ri = stretch(iso, e);
  const double qTrial = 3 * G * kRate * kDt;
  for (size_t k = 0; k < e.size(); ++k) {
    const double sy = yieldStress(rt[k].ep, e[k], true);
    std::printf(
        "[ MaterialJohnsonCook ] T* = %5.2f (T = %6.1f K): q = %.6f GPa, formula %.6f at "
        "ep = %.5f; isothermal q = %.6f GPa\n",
        tstar[k], kTroom + e[k] / kCp, rt[k].q, sy, rt[k].ep, ri[k].q);
    // On the softened yield surface at the plastic strain reached...
    EXPECT_NEAR(rt[k].q, sy, 1e-9 * kA) << "T* = " << tstar[k];
    // ...and that plastic strain is the radial return's: q = q_trial - 3 G dep (0 once melted).
    if (tstar[k] < 1) {
      EXPECT_NEAR(rt[k].q, qTrial - 3 * G * rt[k].ep, 1e-9 * kA);
    }
    // The isothermal material ignores the energy.
    EXPECT_NEAR(ri[k].q, ri[0].q, 1e-12 * kA);
    EXPECT_NEAR(ri[k].q, yieldStress(ri[k].ep, e[k], false), 1e-9 * kA);
  }
  // At and below room temperature the two materials agree exactly; above it the thermal one is
  // softer, monotonically, and has no strength at and above the melt.
  EXPECT_EQ(rt[0].q, ri[0].q);
  EXPECT_EQ(rt[1].q, ri[1].q);
  for (size_t k = 2; k < e.size(); ++k) {
    if (tstar[k] < 1) {
      EXPECT_LT(rt[k].q, rt[k - 1].q) << "T* = " << tstar[k];
    } else {
      EXPECT_EQ(rt[k].q, 0.0) << "T* = " << tstar[k];
    }
  }
  // A value by hand, T* = 0.5 at ep = 0.00871 (rounded): (0.35 + 0.275 x 0.00871^0.36)
  // (1 + 0.022 ln 1e5)(1 - 0.5^1.3) = 0.39986 x 1.25328 x 0.59387 = 0.29761 GPa.
  EXPECT_NEAR(rt[4].q, 0.29761, 2e-5);
}

// Johnson-Cook heating by plastic work (theory.md eq. (26b)): dT = chi sigma_y dep / (rho c_p),
// with the thermal softening of eq. (26a) at that temperature.
//
// One hex8 and one shell (one element, held by one of the ranks at 2 ranks) of the material
// "adiabatic" (input/verification/jc_heating_*_shear.xml: no hardening, no rate term, m = 1)
// are sheared by their nodes to a shear strain of 1. While the element flows, q = A (1 - T*)
// and dT*/dep = k (1 - T*), k = chi A / (rho c_p (T_melt - T_room)), so at the end
// T = T_room + (T_melt - T_room)(1 - exp(-k ep)) at the plastic strain it reached, whatever
// the path. Checked on the element's fields and on the TEMPERATURE of the last results frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "tests/unit/ExodusTestUtil.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

constexpr double kA = 1.098, kRho = 4.428e-6, kCp = 141, kChi = 0.9;
constexpr double kTroom = 293, kTmelt = 1878;
constexpr double kK = kChi * kA / (kRho * kCp * (kTmelt - kTroom));  // 0.9986

struct Heated {
  double ep = -1, T = -1, q = -1;      // the element's largest over its points
  double exodusT = -1, exodusEp = -1;  // its TEMPERATURE and PLASTIC_STRAIN in the results
};

Heated shear(const std::string& kind) {
  const ScratchDirectory dir("jc-heating-" + kind);
  Simulation sim(inputFile("jc_heating_" + kind + "_shear.xml"), quietRun(dir));
  sim.setup();
  sim.run();
  const Comm& c = Comm::world();
  Heated h;
  const ElementBlockData& E = sim.model().elements[0];
  double ep = -1, T = -1, q = -1;
  if (E.numElements() > 0) {
    auto hep = Kokkos::create_mirror_view_and_copy(HostSpace(), E.epsp);
    auto hT = Kokkos::create_mirror_view_and_copy(HostSpace(), E.temperature);
    auto hS = Kokkos::create_mirror_view_and_copy(HostSpace(), E.S);
    for (int k = 0; k < int(hep.extent(0)); ++k) {
      ep = std::max(ep, hep(k)), T = std::max(T, hT(k));
      std::array<double, 6> s;  // the deviator (shell layers: of their plane stress)
      for (int i = 0; i < 6; ++i) s[size_t(i)] = hS(k, i);
      q = std::max(q, vonMises(s));
    }
  }
  h.ep = c.maxAll(ep), h.T = c.maxAll(T), h.q = c.maxAll(q);
  if (c.root()) {
    const auto v = lastFrameElementValues(sim.resultsFile(), {"TEMPERATURE", "PLASTIC_STRAIN"});
    h.exodusT = v[0], h.exodusEp = v[1];
  }
  return h;
}

void check(const std::string& kind) {
  const Heated h = shear(kind);
  const double ts = 1 - std::exp(-kK * h.ep);
  const double T = kTroom + (kTmelt - kTroom) * ts;
  if (Comm::world().root())
    std::printf(
        "[ JohnsonCookHeating ] %-5s ep = %.5f: T = %.3f K against T_room + (T_melt - T_room)(1 "
        "- exp(-k ep)) = %.3f K (%+.2e of the rise); q = %.6f GPa against A (1 - T*) = %.6f; "
        "results: TEMPERATURE %.3f, PLASTIC_STRAIN %.5f\n",
        kind.c_str(), h.ep, h.T, T, (h.T - T) / (T - kTroom), h.q, kA * (1 - ts), h.exodusT,
        h.exodusEp);
  // A shear strain of 1: ep = 1/sqrt(3) less the elastic part.
  EXPECT_GT(h.ep, 0.5);
  EXPECT_LT(h.ep, 0.6);
  // The heating is explicit in T (the flow stress of the step's start temperature): within
  // k dep of the curve per unit of T*, dep ~ 6e-5 a step here.
  EXPECT_NEAR(h.T, T, 1e-3 * (T - kTroom));
  // The element flows on the softened yield surface (one step's heating apart).
  EXPECT_NEAR(h.q, kA * (1 - ts), 1e-3 * kA);
  if (Comm::world().root()) {
    EXPECT_NEAR(h.exodusT, h.T, 1e-9 * h.T) << "TEMPERATURE in the results";
    EXPECT_NEAR(h.exodusEp, h.ep, 1e-12) << "PLASTIC_STRAIN in the results";
  }
}

TEST(JohnsonCookHeating, Hex8HeatsByPlasticWork) {
  check("hex8");
}

TEST(JohnsonCookHeating, ShellHeatsByPlasticWork) {
  check("shell");
}

}  // namespace

// The density floor (theory.md eq. 28a): a particle's density, integrated as
// rho exp(dt rho_dot / rho), is kept at or above `SPH/Min Density Ratio` x its material's
// density, so that a spray particle with a meaningless divergence cannot reach rho = 0 (an
// infinite volume m / rho, NaN in its neighbours' sums).
//
// Input (input/verification/density_floor.xml): a 6 x 6 x 6 fluid cube given the velocity
// v = k (x - centre), k = 30 /ms, after the setup: div v = 90 /ms, the density falls by e^-90t.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

struct Expansion {
  double minRho = 0;      // smallest density of an active particle at the end (kg/mm^3)
  long long atFloor = 0;  // particles at the floor (relative 1e-12)
  long long active = 0;
  double endTime = 0;
};

// Runs the cube with the given floor ratio and expansion rate k (1/ms).
Expansion expand(const std::string& dir, double ratio, double k) {
  std::ifstream in(inputFile("density_floor.xml"));
  std::stringstream s;
  s << in.rdbuf();
  std::string xml = s.str();
  const std::string key = "name=\"Min Density Ratio\" type=\"double\" value=\"0.1\"";
  const size_t at = xml.find(key);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) {
    std::ostringstream v;
    v << "name=\"Min Density Ratio\" type=\"double\" value=\"" << ratio << "\"";
    xml.replace(at, key.size(), v.str());
  }
  const std::string input = writeScratchFile(dir, "density_floor.xml", xml);
  Simulation sim(input, quietRun(dir + "/out"));
  sim.setup();
  Model& model = sim.model();
  {
    auto& P = model.particles;
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
    auto v = Kokkos::create_mirror_view(P.v);
    for (int i = 0; i < P.numOwned; ++i)
      for (int d = 0; d < 3; ++d) v(i, d) = k * (x(i, d) - 3.0);
    Kokkos::deep_copy(P.v, v);
    Kokkos::deep_copy(Kokkos::subview(P.vs, std::make_pair(0, P.numOwned), Kokkos::ALL),
                      Kokkos::subview(P.v, std::make_pair(0, P.numOwned), Kokkos::ALL));
  }
  sim.run();
  const auto& P = model.particles;
  auto rho = Kokkos::create_mirror_view_and_copy(HostSpace(), P.rho);
  auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), P.status);
  const double floor = ratio * 1.0e-6;
  Expansion e;
  e.minRho = 1e300;
  for (int i = 0; i < P.numOwned; ++i) {
    if (st(i) != kActive) continue;
    ++e.active;
    e.minRho = std::min(e.minRho, rho(i));
    if (std::fabs(rho(i) - floor) <= 1e-12 * floor) ++e.atFloor;
  }
  const Comm& c = Comm::world();
  e.minRho = c.minAll(e.minRho);
  e.atFloor = c.sumAll(e.atFloor), e.active = c.sumAll(e.active);
  e.endTime = model.t.time;
  return e;
}

}  // namespace

TEST(SphDensityFloor, FreeExpansionStopsAtTheFloor) {
  const ScratchDirectory dir("density-floor");
  const Expansion kept = expand(dir, 0.1, 30.0);
  // The control: the same expansion with a floor far below: the density goes under 10 % (to 6 %,
  // where the particles lose their last neighbours).
  const ScratchDirectory dir2("density-floor-control");
  const Expansion free = expand(dir2, 1e-9, 30.0);
  if (Comm::world().root())
    std::printf(
        "[ SphDensityFloor ] to t = %.3f ms: floor 0.1: min rho / rho0 = %.6g, %lld of "
        "%lld at the floor; floor 1e-9: min rho / rho0 = %.3g\n",
        kept.endTime, kept.minRho / 1e-6, kept.atFloor, kept.active, free.minRho / 1e-6);
  EXPECT_NEAR(kept.endTime, 0.08, 1e-12);
  EXPECT_EQ(kept.active, 216);
  EXPECT_GE(kept.minRho, 0.1e-6 * (1 - 1e-12));
  EXPECT_GT(kept.atFloor, 0) << "the expansion never reached the floor";
  EXPECT_LT(free.minRho, 0.1e-6) << "without the floor the density should fall below 10 %";
  EXPECT_GT(free.minRho, 0.0);
}

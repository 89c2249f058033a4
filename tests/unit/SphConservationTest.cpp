// VERIFICATION.md case 3: two elastic SPH blocks colliding at 2 x 100 m/s, no external forces.
// Total linear momentum is conserved to 1e-12 relative and total energy (kinetic + internal)
// to 1 % over the whole run, read from every row of the run's time history.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

// The time history as columns by name (rank 0 reads it; empty elsewhere).
std::map<std::string, std::vector<double>> readHistory(const std::string& file) {
  std::map<std::string, std::vector<double>> cols;
  if (!Comm::world().root()) return cols;
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> names;
  if (std::getline(in, line)) {
    std::stringstream s(line);
    for (std::string n; std::getline(s, n, ',');) names.push_back(n);
  }
  while (std::getline(in, line)) {
    std::stringstream s(line);
    size_t k = 0;
    for (std::string v; std::getline(s, v, ',') && k < names.size(); ++k)
      cols[names[k]].push_back(std::stod(v));
  }
  return cols;
}

}  // namespace

TEST(SphConservation, CollidingBlocks) {
  const ScratchDirectory dir("conservation");
  Simulation sim(inputFile("collision.xml"), quietRun(dir));
  sim.setup();
  // The momentum scale: sum |m v| (the net momentum is zero by symmetry), over all ranks.
  double scale = 0;
  {
    const auto& P = sim.model().particles;
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
    auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), P.vs);
    for (int i = 0; i < P.numOwned; ++i) scale += m(i) * std::hypot(v(i, 0), v(i, 1), v(i, 2));
    scale = Comm::world().sumAll(scale);
  }
  const GlobalSums s0 = sim.sums();
  const long long steps = sim.run();
  const GlobalSums s1 = sim.sums();

  // Every history row (rank 0), the result broadcast as the worst drifts.
  const auto h = readHistory(sim.historyFile());
  std::vector<double> worst(6, 0.0);  // |dp_x|, |dp_y|, |dp_z| / scale, |dE| / E0, KE min/max
  if (Comm::world().root() && h.count("total_energy") == 0) {
    ADD_FAILURE() << "no time history in " << sim.historyFile();
    worst.assign(6, 1.0);
  } else if (Comm::world().root()) {
    const auto& E = h.at("total_energy");
    const auto& K = h.at("kinetic_energy");
    const double E0 = E.front();
    worst[4] = 1e300;
    for (size_t r = 0; r < E.size(); ++r) {
      for (int d = 0; d < 3; ++d) {
        const auto& p = h.at(std::string("momentum_") + char('x' + d));
        worst[size_t(d)] = std::max(worst[size_t(d)], std::fabs(p[r] - p.front()) / scale);
      }
      worst[3] = std::max(worst[3], std::fabs(E[r] - E0) / E0);
      worst[4] = std::min(worst[4], K[r] / K.front());
      worst[5] = std::max(worst[5], h.at("internal_energy")[r] / E0);
    }
  }
  Comm::world().sumAll(worst);  // only rank 0 holds non-zero values
  if (Comm::world().root())
    std::printf(
        "[ SphConservation ] %lld steps, %lld particles, momentum scale sum|mv| = %.6e: "
        "max |p(t) - p(0)| / scale = %.2e %.2e %.2e (x y z); max |E(t) - E(0)| / E(0) = "
        "%.3e; E(end)/E(0) - 1 = %.3e; min KE(t)/KE(0) = %.3f, max IE(t)/E(0) = %.3f\n",
        steps, s1.particles, scale, worst[0], worst[1], worst[2], worst[3],
        s1.total() / s0.total() - 1, worst[4], worst[5]);
  EXPECT_GT(steps, 100);
  for (int d = 0; d < 3; ++d) {
    EXPECT_LT(worst[size_t(d)], 1e-12) << "momentum component " << d;
    EXPECT_LT(std::fabs(s1.momentum[size_t(d)] - s0.momentum[size_t(d)]) / scale, 1e-12);
  }
  EXPECT_LT(worst[3], 0.01);
  EXPECT_LT(std::fabs(s1.total() - s0.total()) / s0.total(), 0.01);
  // The collision happened: a good part of the kinetic energy went into the blocks.
  EXPECT_LT(worst[4], 0.9);
  EXPECT_EQ(s1.particles, s0.particles);
  EXPECT_NEAR(s1.mass, s0.mass, 1e-12 * s0.mass);
}

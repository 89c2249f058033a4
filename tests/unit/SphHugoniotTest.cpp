// VERIFICATION.md case 6: the seed's bird Mie-Gruneisen EOS, a slab hitting a rigid wall at
// u = 116 m/s. The shock speed solves Us = C + S1 u + S2 (u/Us) u + S3 (u/Us)^2 u and the
// pressure behind it is P_H = rho0 Us u = 0.2067 GPa (Us = 1782 m/s); the SPH pressure behind
// the shock must be within 5 % of it.
//
// Setup (input/verification/hugoniot.xml): a slab 48 x 48 x 22 particles (dx = 1 mm) whose
// first layer starts on the wall. Symmetry planes on the sides would make it 1D; without them
// the slab is wide and the pressure is read on its centre line (the 2 x 2 particle columns
// nearest the axis) at t = 0.009 ms, when the shock is ~15 mm from the wall and the release
// from the free sides (24 mm away, c = 1939 mm/ms in the shocked state) has not yet reached
// the axis; the test checks the latter by comparing with the 8 x 8 columns nearest the axis.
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

namespace {

constexpr double kRho0 = 1e-6, kC = 1500, kS1 = 2.5599999, kS2 = -1.9859999, kS3 = 0.2268;
constexpr double kU = 116;  // mm/ms = m/s

double shockSpeed(double u) {
  double us = kC + kS1 * u;
  for (int it = 0; it < 200; ++it)
    us = kC + kS1 * u + kS2 * (u / us) * u + kS3 * (u / us) * (u / us) * u;
  return us;
}

// Mean pressure on the centre line in 1 mm bins of the current z, [0, nb) mm, over all ranks;
// bins with no particle hold NaN.
std::vector<double> centreLineProfile(const Model& model, int nb, double halfWidth) {
  const auto& P = model.particles;
  auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x0);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), P.p);
  std::vector<double> sum(size_t(2 * nb), 0.0);
  for (int i = 0; i < P.numOwned; ++i) {
    if (std::fabs(x0(i, 0)) > halfWidth || std::fabs(x0(i, 1)) > halfWidth) continue;
    const int b = int(std::floor(x(i, 2) + 0.5));  // layers sit near integer z
    if (b < 0 || b >= nb) continue;
    sum[size_t(b)] += p(i), sum[size_t(nb + b)] += 1;
  }
  Comm::world().sumAll(sum);
  std::vector<double> prof(static_cast<size_t>(nb));
  for (int b = 0; b < nb; ++b)
    prof[size_t(b)] = sum[size_t(nb + b)] > 0 ? sum[size_t(b)] / sum[size_t(nb + b)] : NAN;
  return prof;
}

// The shock position: the largest z at which the profile is still above P_H / 2 (linear
// interpolation to the next bin).
double shockPosition(const std::vector<double>& prof, double pH) {
  for (size_t b = prof.size() - 1; b > 0; --b)
    if (prof[b - 1] >= 0.5 * pH && !(prof[b] >= 0.5 * pH))
      return double(b - 1) +
             (prof[b - 1] - 0.5 * pH) / (prof[b - 1] - (std::isnan(prof[b]) ? 0 : prof[b]));
  return 0;
}

}  // namespace

// The EOS itself: at the Hugoniot state (rho = rho0 Us / (Us - u), e = u^2 / 2) its pressure is
// P_H. (The paper's form has gamma0 rho e where LS-DYNA has gamma0 rho0 e, +0.1 % here.)
TEST(SphHugoniot, EosOnTheHugoniot) {
  const double us = shockSpeed(kU), pH = kRho0 * us * kU;
  EXPECT_NEAR(us, 1782.08, 0.01);
  EXPECT_NEAR(pH, 0.2067, 5e-5);
  Simulation sim(inputFile("hugoniot.xml"), quietRun(""));  // the input only: no setup, no output
  const Material& mat = materials(sim.model())[0];
  double p = 0, c = 0;
  mat.eos().pointValue(kRho0 * us / (us - kU), 0.5 * kU * kU, p, c);
  if (Comm::world().root())
    std::printf(
        "[ SphHugoniot ] Us = %.2f mm/ms, P_H = %.5f GPa; EOS at the Hugoniot state: %.5f "
        "GPa (%+.2f %%), c = %.1f mm/ms\n",
        us, pH, p, 100 * (p / pH - 1), c);
  EXPECT_NEAR(p / pH, 1.0, 0.005);
}

TEST(SphHugoniot, SlabOnRigidWall) {
  const double us = shockSpeed(kU), pH = kRho0 * us * kU;
  const ScratchDirectory dir("hugoniot");
  Simulation sim(inputFile("hugoniot.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const double end = model.input.sublist("Time").real("End Time");
  const int nb = 22;
  std::vector<double> ts, zs;  // shock position history (the half-pressure point)
  double nextSample = 0.001;
  long long steps = 0;
  std::vector<double> prof;
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    ++steps;
    if (model.t.time >= nextSample * (1 - 1e-9) || model.t.time >= end * (1 - 1e-12)) {
      prof = centreLineProfile(model, nb, 1.0);
      ts.push_back(model.t.time), zs.push_back(shockPosition(prof, pH));
      if (Comm::world().root()) {
        std::printf("[ SphHugoniot ] t = %.4f ms, shock at z = %5.2f mm, p(z = 0, 1, ...) / P_H:",
                    model.t.time, zs.back());
        for (double v : prof) std::printf(" %.3f", v / pH);
        std::printf("\n");
      }
      nextSample += 0.001;
    }
  }
  // The plateau: from 3 mm off the wall (the wall layers lack half their kernel support) to
  // 4 mm behind the shock (its SPH width is about 3 h).
  const double zShock = zs.back();
  double sum = 0, lo = 1e300, hi = -1e300;
  int n = 0;
  for (int b = 3; b <= int(zShock) - 4; ++b) {
    sum += prof[size_t(b)], ++n;
    lo = std::min(lo, prof[size_t(b)]), hi = std::max(hi, prof[size_t(b)]);
  }
  ASSERT_GE(n, 5) << "the shock did not get far enough from the wall";
  const double plateau = sum / n;
  // The side release has not reached the centre line: the plateau reads the same over a wider
  // band of columns.
  const std::vector<double> wide = centreLineProfile(model, nb, 4.0);
  double wsum = 0;
  for (int b = 3; b <= int(zShock) - 4; ++b) wsum += wide[size_t(b)];
  const double widePlateau = wsum / n;
  if (Comm::world().root())
    std::printf(
        "[ SphHugoniot ] %lld steps; plateau z = 3..%d mm: mean p = %.5f GPa = %.4f P_H "
        "(layers %.4f .. %.4f P_H; over |x|,|y| < 4 mm: %.4f P_H). Half-pressure point at "
        "z = %.2f mm; a sharp shock would be at (Us - u) t = %.2f mm\n",
        steps, int(zShock) - 4, plateau, plateau / pH, lo / pH, hi / pH, widePlateau / pH, zShock,
        (us - kU) * model.t.time);
  EXPECT_NEAR(widePlateau / plateau, 1.0, 0.01) << "the side release reached the centre line";
  EXPECT_NEAR(plateau / pH, 1.0, 0.05);
}

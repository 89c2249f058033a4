// 'Failed Layers' of Johnson-Cook shells (theory.md §3.3, eqs. (58)-(61)): a layer fails when
// its damage reaches 1, the element erodes when 'Failed Layers' of its layers have failed.
//
// input/verification/shell_failed_layers.xml prescribes every node's motion of one shell
// (1 x 1 x 1 mm, 5 Gauss layers): stretching at v = 1 mm/ms with bending at Omega = 1 rad/ms,
// so that layer k (mid-surface offset z_k) stretches at d_xx = (v + z_k Omega) / L(t),
// L = 1 + v t, with d_yy = 0. Every layer is in tension and follows the same strain path,
// eps_k(t) = (1 + z_k Omega / v) ln(1 + v t); with no rate term (C = 0) a layer's state depends
// on that strain alone, so the layers fail one after another from the top fibre, each at the
// same total strain eps*. ShellFailedLayers.ErodesWhenThatManyLayersHaveFailed runs it with
// Failed Layers = 1, 2, 3 and checks, against the strains computed here from the prescribed
// motion and the Gauss points in closed form:
//   - the element erodes at the step at which its N-th layer fails, with exactly N failed
//     (in the model and as FAILED_POINTS in the last Exodus frame), and not before;
//   - the failed layers are the N highest, in order from the top;
//   - each failed layer's eps_k at its failure step is the same eps* within 0.5 %;
//   - a failed layer's plastic strain is the failure strain ef(s*) of plane strain at
//     s* = 1/sqrt(3) (eq. (59)) within 2 %;
//   - the first layers fail at the same time in the three runs (bit for bit).
#include <gtest/gtest.h>

#include <exodusII.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

constexpr int kLayers = 5;
constexpr double kThickness = 1.0, kV = 1.0, kOmega = 1.0;  // mm, mm/ms, rad/ms

// The 5-point Gauss-Legendre abscissae in closed form, ascending (independent of the code's
// Newton iteration).
std::vector<double> layerZ() {
  const double a = std::sqrt(5 - 2 * std::sqrt(10.0 / 7)) / 3,
               b = std::sqrt(5 + 2 * std::sqrt(10.0 / 7)) / 3;
  std::vector<double> z = {-b, -a, 0, a, b};
  for (double& x : z) x *= 0.5 * kThickness;
  return z;
}

// theory.md eq. (59) with D4 = D5 = 0.
double failureStrain(double triax) {
  return -0.09 + 0.25 * std::exp(-0.5 * triax);
}

struct LayerRun {
  std::vector<double> failedAt = std::vector<double>(kLayers, -1);  // time of each layer's failure
  std::vector<double> epAtFailure = std::vector<double>(kLayers, -1);
  double erodedAt = -1;
  int failedWhenEroded = -1, mostFailedBefore = 0;
  double exodusFailedPoints = -1, exodusStatus = -1;
};

// FAILED_POINTS and STATUS of the one element in the last frame of `file` (rank 0).
void readLastFrame(const std::string& file, LayerRun& r) {
  int cpu = 8, io = 0;
  float version = 0;
  const int id = ex_open(file.c_str(), EX_READ, &cpu, &io, &version);
  ASSERT_GE(id, 0) << file;
  const int steps = int(ex_inquire_int(id, EX_INQ_TIME));
  int nv = 0;
  ex_get_variable_param(id, EX_ELEM_BLOCK, &nv);
  for (int v = 1; v <= nv; ++v) {
    char name[MAX_NAME_LENGTH + 1] = {0};
    ex_get_variable_name(id, EX_ELEM_BLOCK, v, name);
    double value = -1;
    ex_get_var(id, steps, EX_ELEM_BLOCK, v, 1, 1, &value);
    if (std::string(name) == "FAILED_POINTS") r.exodusFailedPoints = value;
    if (std::string(name) == "STATUS") r.exodusStatus = value;
  }
  ex_close(id);
}

LayerRun runLayers(int failedLayers) {
  const std::string tag = "shell-failed-layers-" + std::to_string(failedLayers);
  const ScratchDirectory dir(tag);
  const std::string input = editedInput(
      dir, "layers.xml", inputFile("shell_failed_layers.xml"),
      {{"name=\"Failed Layers\" type=\"int\" value=\"1\"",
        "name=\"Failed Layers\" type=\"int\" value=\"" + std::to_string(failedLayers) + "\""}});
  Simulation sim(input, quietRun(dir));
  sim.setup();
  LayerRun r;
  stepToEnd(sim, [&](Model& model) {
    const ElementBlockData& E = model.elements[0];
    // [status of each layer, plastic strain of each layer, element status], from its rank.
    std::vector<double> s(2 * kLayers + 1, 0.0);
    if (E.numElements() > 0) {
      EXPECT_EQ(E.numElements(), 1);
      EXPECT_EQ(E.pointsPerElement(), kLayers);
      auto pst = Kokkos::create_mirror_view_and_copy(HostSpace(), E.pointStatus);
      auto ep = Kokkos::create_mirror_view_and_copy(HostSpace(), E.epsp);
      auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
      for (int k = 0; k < kLayers; ++k) s[size_t(k)] = pst(k) != 0, s[size_t(kLayers + k)] = ep(k);
      s[2 * kLayers] = st(0) != 0;
    }
    model.sumAll(s);
    int failed = 0;
    for (int k = 0; k < kLayers; ++k) {
      failed += s[size_t(k)] > 0 ? 1 : 0;
      if (s[size_t(k)] > 0 && r.failedAt[size_t(k)] < 0)
        r.failedAt[size_t(k)] = model.t.time, r.epAtFailure[size_t(k)] = s[size_t(kLayers + k)];
    }
    if (s[2 * kLayers] > 0 && r.erodedAt < 0)
      r.erodedAt = model.t.time, r.failedWhenEroded = failed;
    if (r.erodedAt < 0) r.mostFailedBefore = std::max(r.mostFailedBefore, failed);
  });
  sim.run();  // at the end time already: writes the last frame
  if (Comm::world().root()) readLastFrame(sim.resultsFile(), r);
  return r;
}

TEST(ShellFailedLayers, ErodesWhenThatManyLayersHaveFailed) {
  const std::vector<double> z = layerZ();
  const double ef = failureStrain(1 / std::sqrt(3.0));  // plane strain in plane stress
  std::vector<LayerRun> runs;
  for (int n = 1; n <= 3; ++n) {
    SCOPED_TRACE("Failed Layers = " + std::to_string(n));
    const LayerRun r = runLayers(n);
    runs.push_back(r);
    ASSERT_GT(r.erodedAt, 0) << "the shell did not erode";
    EXPECT_EQ(r.failedWhenEroded, n) << "failed layers when the shell eroded";
    EXPECT_LT(r.mostFailedBefore, n) << "the shell should have eroded earlier";
    // The failed layers: the n highest, in order from the top; the last of them at the erosion.
    double strainRef = -1;
    for (int j = 0; j < kLayers; ++j) {
      const int k = kLayers - 1 - j;  // from the top
      const double t = r.failedAt[size_t(k)];
      if (j >= n) {
        EXPECT_LT(t, 0) << "layer " << k << " (z = " << z[size_t(k)] << ") failed";
        continue;
      }
      ASSERT_GT(t, 0) << "layer " << k << " (z = " << z[size_t(k)] << ") did not fail";
      if (j > 0) {
        EXPECT_GT(t, r.failedAt[size_t(k + 1)]) << "layer " << k << " before the one above";
      }
      if (j == n - 1) {
        EXPECT_EQ(t, r.erodedAt) << "the erosion is not at the n-th failure";
      }
      const double strain = (1 + z[size_t(k)] * kOmega / kV) * std::log(1 + kV * t);
      if (strainRef < 0) strainRef = strain;
      if (Comm::world().root())
        std::printf(
            "[ ShellFailedLayers ] Failed Layers = %d: layer %d (z = %+.4f mm) failed at t = %.5f "
            "ms, strain (1 + z Omega/v) ln(1 + v t) = %.5f (%+.3f %% of the top's), ep = %.5f "
            "(ef(1/sqrt 3) = %.5f, %+.2f %%)\n",
            n, k, z[size_t(k)], t, strain, 100 * (strain / strainRef - 1), r.epAtFailure[size_t(k)],
            ef, 100 * (r.epAtFailure[size_t(k)] / ef - 1));
      EXPECT_NEAR(strain, strainRef, 0.005 * strainRef) << "layer " << k;
      EXPECT_NEAR(r.epAtFailure[size_t(k)], ef, 0.02 * ef) << "layer " << k;
    }
    if (Comm::world().root()) {
      std::printf(
          "[ ShellFailedLayers ] Failed Layers = %d: eroded at t = %.5f ms with %d failed "
          "layers; last frame FAILED_POINTS = %g, STATUS = %g\n",
          n, r.erodedAt, r.failedWhenEroded, r.exodusFailedPoints, r.exodusStatus);
      EXPECT_EQ(r.exodusFailedPoints, double(n)) << "FAILED_POINTS in the results";
      EXPECT_EQ(r.exodusStatus, 1.0) << "STATUS in the results";
    }
  }
  // The same motion until the first erosion: the top layer fails at the same step in every run,
  // the second in the runs that keep the shell past it.
  EXPECT_EQ(runs[1].failedAt[kLayers - 1], runs[0].failedAt[kLayers - 1]);
  EXPECT_EQ(runs[2].failedAt[kLayers - 1], runs[0].failedAt[kLayers - 1]);
  EXPECT_EQ(runs[2].failedAt[kLayers - 2], runs[1].failedAt[kLayers - 2]);
}

}  // namespace

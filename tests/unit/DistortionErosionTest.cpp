// Distortion erosion of hex8 elements (issue 20 part 2, theory.md eqs. (83)-(84)): the Solid
// part's 'Erosion Jacobian' (the smallest corner scaled Jacobian) and 'Erosion Time Step Ratio'
// (the element step against its first) fail an element exactly when the analytic distortion of
// a one-element case crosses the threshold; a failing element named by a 'Converted' SPH part
// turns into particles. Bad values are refused naming the parameter.
//   - DistortionErosion.ScaledJacobianOfKnownShapes: the metric on a cube, a sheared cube
//     (1 / sqrt(1 + s^2)), a stretched one (unchanged: it measures angles, not aspect) and a
//     folded one (negative);
//   - DistortionErosion.ShearedElementConvertsAtTheJacobian: distortion_jacobian.xml, simple
//     shear s = u t, threshold 0.5: fails in the step that crosses t* = sqrt(3) / u, and the
//     particle takes the element's mass;
//   - DistortionErosion.CompressedElementErodesAtTheStepRatio: distortion_step_ratio.xml,
//     uniaxial strain h = 1 - u t, step proportional to sqrt(h), ratio 0.5: fails in the step
//     that crosses t* = (1 - 0.25) / u;
//   - DistortionErosion.BadInputsAreRefused.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "modules/fem/Hex8.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

// The unit cube's corners in the Exodus hex order, mapped by f.
template <class F>
double jacobianOf(F&& f) {
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  double x[8], y[8], z[8];
  for (int a = 0; a < 8; ++a) {
    const std::array<double, 3> p = f(c[a][0], c[a][1], c[a][2]);
    x[a] = p[0], y[a] = p[1], z[a] = p[2];
  }
  return hex8::scaledJacobian(x, y, z);
}

struct Failure {
  double time = -1;      // the time of the step the element failed in (-1: never)
  double dt = 0;         // that step's length
  long long status = 0;  // the element's status at the end (on whichever rank holds it)
  double convertedMass = 0, particleMass = 0, elementMass = 0;
};

// Runs a one-element input to its end, noting the step in which the element stops being active.
Failure runOneElement(const std::string& input, const std::string& tag) {
  const ScratchDirectory dir(tag);
  Simulation sim(inputFile(input), quietRun(dir));
  sim.setup();
  const Comm& comm = Comm::world();
  Failure r;
  {
    const ElementBlockData& E = sim.model().elements[0];
    double m = 0;
    if (E.numElements() > 0) m = Kokkos::create_mirror_view_and_copy(HostSpace(), E.mass)(0);
    r.elementMass = comm.sumAll(m);
  }
  stepToEnd(sim, [&](Model& model) {
    const ElementBlockData& E = model.elements[0];
    long long st = 0;
    if (E.numElements() > 0) st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status)(0);
    st = comm.sumAll(st);
    if (st != kActive && r.time < 0) r.time = model.t.time, r.dt = model.t.dtPrev;
    r.status = st;
  });
  const GlobalSums s = sim.sums();
  for (const auto& [k, v] : s.extra)
    if (k == "converted_mass") r.convertedMass = v;  // with a 'Converted' part only
  auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.model().particles.m);
  auto pst = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.model().particles.status);
  double pm = 0;
  for (int i = 0; i < sim.model().particles.numOwned; ++i)
    if (pst(i) == kActive) pm += m(i);
  r.particleMass = comm.sumAll(pm);
  return r;
}

}  // namespace

TEST(DistortionErosion, ScaledJacobianOfKnownShapes) {
  using P = std::array<double, 3>;
  EXPECT_NEAR(jacobianOf([](double x, double y, double z) { return P{x, y, z}; }), 1.0, 1e-15);
  for (double s : {0.3, 1.0, std::sqrt(3.0)})
    EXPECT_NEAR(jacobianOf([s](double x, double y, double z) {
                  return P{x + s * y, y, z};
                }),
                1 / std::sqrt(1 + s * s), 1e-14)
        << "shear " << s;
  EXPECT_NEAR(jacobianOf([](double x, double y, double z) {
                return P{5 * x, 0.2 * y, z};
              }),
              1.0, 1e-14);
  // The top face pushed through the bottom one at one corner: that corner folds.
  EXPECT_LT(jacobianOf([](double x, double y, double z) {
              return P{x, y, x > 0.5 && y > 0.5 ? -0.5 * z : z};
            }),
            0.0);
}

TEST(DistortionErosion, ShearedElementConvertsAtTheJacobian) {
  const Failure r = runOneElement("distortion_jacobian.xml", "distortion-jacobian");
  const double u = 1.0, tstar = std::sqrt(1 / (0.5 * 0.5) - 1) / u;  // 1/sqrt(1 + s^2) = 0.5
  if (Comm::world().root())
    std::printf(
        "[ DistortionErosion ] shear: failed in the step to t = %.6f ms (dt %.3g), analytic "
        "t* = %.6f ms; converted mass %.6g of the element's %.6g, particles %.6g kg\n",
        r.time, r.dt, tstar, r.convertedMass, r.elementMass, r.particleMass);
  ASSERT_GT(r.time, 0) << "the element never failed";
  // The criterion is checked at x^n: the first step whose end lies past t*.
  EXPECT_GE(r.time, tstar);
  EXPECT_LT(r.time - r.dt, tstar);
  EXPECT_EQ(r.status, 3) << "the element should have turned into particles (status 3)";
  EXPECT_NEAR(r.convertedMass, r.elementMass, 1e-15 * r.elementMass);
  EXPECT_NEAR(r.particleMass, r.elementMass, 1e-15 * r.elementMass);
}

TEST(DistortionErosion, CompressedElementErodesAtTheStepRatio) {
  const Failure r = runOneElement("distortion_step_ratio.xml", "distortion-step-ratio");
  const double u = 1.0, tstar = (1 - 0.5 * 0.5) / u;  // sqrt(h) = 0.5
  if (Comm::world().root())
    std::printf(
        "[ DistortionErosion ] compression: failed in the step to t = %.6f ms (dt %.3g), "
        "analytic t* = %.6f ms\n",
        r.time, r.dt, tstar);
  ASSERT_GT(r.time, 0) << "the element never failed";
  EXPECT_GE(r.time, tstar);
  EXPECT_LT(r.time - r.dt, tstar);
  EXPECT_EQ(r.status, 1) << "the element should have eroded (status 1)";
}

TEST(DistortionErosion, BadInputsAreRefused) {
  const ScratchDirectory dir("distortion-bad");
  const std::string src = inputFile("distortion_jacobian.xml");
  const std::string jac = "<Parameter name=\"Erosion Jacobian\" type=\"double\" value=\"0.5\"/>";
  struct Case {
    std::vector<std::pair<std::string, std::string>> edits;
    std::vector<std::string> expected;
  };
  const std::string rigid =
      "<ParameterList name=\"steel\">\n      <Parameter name=\"Type\" type=\"string\" "
      "value=\"Rigid\"/>\n      <Parameter name=\"Density\" type=\"double\" value=\"7.85e-6\"/>\n"
      "      <Parameter name=\"Young's Modulus\" type=\"double\" value=\"210\"/>\n      "
      "<Parameter name=\"Poisson's Ratio\" type=\"double\" value=\"0.3\"/>\n    </ParameterList>\n"
      "    <ParameterList name=\"rubber\">";
  const std::vector<Case> cases = {
      {{{jac, "<Parameter name=\"Erosion Jacobian\" type=\"double\" value=\"1\"/>"}},
       {"Shrike/Parts/cube", "'Erosion Jacobian'"}},
      {{{jac, "<Parameter name=\"Erosion Time Step Ratio\" type=\"double\" value=\"-0.1\"/>"}},
       {"Shrike/Parts/cube", "'Erosion Time Step Ratio'"}},
      {{{"<ParameterList name=\"rubber\">", rigid},
        {"<Parameter name=\"Material\" type=\"string\" value=\"rubber\"/>\n      "
         "<Parameter name=\"Generate\" type=\"string\" value=\"Box\"/>",
         "<Parameter name=\"Material\" type=\"string\" value=\"steel\"/>\n      "
         "<Parameter name=\"Generate\" type=\"string\" value=\"Box\"/>"}},
       {"Shrike/Parts/cube", "'Erosion Jacobian' is given", "'steel' is Rigid"}},
      // Without the Jacobian the source part has no failure criterion; the message offers both.
      {{{jac, ""}},
       {"Shrike/Parts/debris", "no failure criterion", "'Erosion Time Step Ratio'",
        "'Erosion Jacobian'"}},
  };
  for (const auto& c : cases) {
    const std::string msg = setupError(editedInput(dir, "bad.xml", src, c.edits), dir);
    for (const auto& e : c.expected) EXPECT_NE(msg.find(e), std::string::npos) << msg;
  }
}

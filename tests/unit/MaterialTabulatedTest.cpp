// Piecewise-linear hardening (theory.md eq. (25b); LS-DYNA *MAT_024 with its curve): points of
// a `Piecewise-Linear Plastic` material are driven past yield in one step of a deviatoric
// stretch, to plastic strains in each segment of the curve and past its last point; after the
// return the von Mises stress must be the curve's yield stress (interpolated here) at the
// plastic strain reached, and that strain the radial return's. The shells' plane-stress return
// with the same law lands on the curve too. A malformed curve is refused with its reason.
// The tabulated equation of state (theory.md eq. (24b)) gives the table's pressure and sound
// speed.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/Simulation.hpp"
#include "modules/fem/Shell4.hpp"
#include "modules/materials/Eos.hpp"
#include "modules/materials/Material.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

const std::vector<double> kEp = {0, 0.01, 0.05, 0.2};
const std::vector<double> kSy = {0.3, 0.4, 0.5, 0.55};  // GPa
constexpr double kE = 200, kNu = 0.3, kRate = 100;      // GPa; 1/ms

// The curve's yield stress at ep, computed here: linear between the points, along the last
// segment past the last one.
double curve(double ep) {
  size_t k = 0;
  while (k + 2 < kEp.size() && ep >= kEp[k + 1]) ++k;
  return kSy[k] + (ep - kEp[k]) * (kSy[k + 1] - kSy[k]) / (kEp[k + 1] - kEp[k]);
}

std::string list(const std::string& v) {
  return "{" + v + "}";
}

// The end of the input: a 2 x 2 x 2 SPH cube of `material` and the end time.
std::string cube(const std::string& material) {
  return "<ParameterList name=\"Parts\"><ParameterList name=\"cube\">"
         "<Parameter name=\"Type\" type=\"string\" value=\"SPH\"/>"
         "<Parameter name=\"Material\" type=\"string\" value=\"" +
         material +
         "\"/>"
         "<Parameter name=\"Generate\" type=\"string\" value=\"Box\"/>"
         "<Parameter name=\"Upper Corner\" type=\"Array(double)\" value=\"{2, 2, 2}\"/>"
         "<Parameter name=\"Spacing\" type=\"double\" value=\"1\"/>"
         "</ParameterList></ParameterList><ParameterList name=\"Time\">"
         "<Parameter name=\"End Time\" type=\"double\" value=\"1e-3\"/>"
         "</ParameterList></ParameterList>";
}

std::string input(const std::string& strains, const std::string& stresses) {
  return "<ParameterList name=\"Shrike\"><ParameterList name=\"Materials\">"
         "<ParameterList name=\"steel\">"
         "<Parameter name=\"Type\" type=\"string\" value=\"Piecewise-Linear Plastic\"/>"
         "<Parameter name=\"Density\" type=\"double\" value=\"7.85e-6\"/>"
         "<Parameter name=\"Young's Modulus\" type=\"double\" value=\"200\"/>"
         "<Parameter name=\"Poisson's Ratio\" type=\"double\" value=\"0.3\"/>"
         "<Parameter name=\"Plastic Strains\" type=\"Array(double)\" value=\"" +
         list(strains) +
         "\"/>"
         "<Parameter name=\"Yield Stresses\" type=\"Array(double)\" value=\"" +
         list(stresses) +
         "\"/>"
         "</ParameterList></ParameterList>" +
         cube("steel");
}

}  // namespace

TEST(MaterialTabulated, ReturnLandsOnTheCurve) {
  const ScratchDirectory dir("tabulated");
  const std::string file =
      writeScratchFile(dir, "in.xml", input("0, 0.01, 0.05, 0.2", "0.3, 0.4, 0.5, 0.55"));
  Simulation sim(file, quietRun(std::string(dir)));
  const Material& mat = materials(sim.model())[0];
  const double G = mat.shearModulus();
  // One step of D = rate diag(1, -1/2, -1/2) over dt: q_trial = 3 G rate dt; these dt put the
  // plastic strain in each segment and past the last point (and one stays elastic).
  const std::vector<double> dts = {5e-6, 3e-5, 1e-4, 4e-4, 1.5e-3, 4e-3};
  const int n = int(dts.size());
  int plastic = 0;
  for (int k = 0; k < n; ++k) {
    MaterialPoints pts;
    pts.count = 1;
    pts.material = IntView("mat", 1), pts.status = IntView("st", 1);
    pts.rho = ScalarView("rho", 1), pts.e = ScalarView("e", 1), pts.p = ScalarView("p", 1);
    pts.c = ScalarView("c", 1), pts.epsp = ScalarView("ep", 1);
    pts.S = SymTensorView("S", 1), pts.D = SymTensorView("D", 1), pts.W = Vec3View("W", 1);
    auto hD = Kokkos::create_mirror_view(pts.D);
    auto hr = Kokkos::create_mirror_view(pts.rho);
    hD(0, 0) = kRate, hD(0, 1) = hD(0, 2) = -0.5 * kRate, hr(0) = mat.density();
    Kokkos::deep_copy(pts.D, hD), Kokkos::deep_copy(pts.rho, hr);
    mat.update(pts, 0, dts[size_t(k)]);
    auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), pts.S);
    auto ep = Kokkos::create_mirror_view_and_copy(HostSpace(), pts.epsp);
    std::array<double, 6> s;
    for (int c = 0; c < 6; ++c) s[size_t(c)] = S(0, c);
    const double q = vonMises(s), qTrial = 3 * G * kRate * dts[size_t(k)];
    std::printf(
        "[ MaterialTabulated ] q_trial = %8.4f GPa: q = %.6f GPa at ep = %.5f, the curve "
        "%.6f\n",
        qTrial, q, ep(0), ep(0) > 0 ? curve(ep(0)) : 0.0);
    if (ep(0) == 0) {
      EXPECT_LT(qTrial, kSy[0]);
      EXPECT_NEAR(q, qTrial, 1e-12);
      continue;
    }
    ++plastic;
    EXPECT_NEAR(q, curve(ep(0)), 1e-9 * kSy[0]) << "dt = " << dts[size_t(k)];
    EXPECT_NEAR(q, qTrial - 3 * G * ep(0), 1e-9 * kSy[0]);
  }
  EXPECT_EQ(plastic, n - 1);
  // The plane-stress return of the shells (theory.md §4.3) with the same law: a uniaxial trial
  // far past yield comes back onto the curve, in each segment.
  TabulatedHardening law;
  law.n = int(kEp.size());
  for (size_t k = 0; k < kEp.size(); ++k) law.ep[k] = kEp[k], law.sy[k] = kSy[k];
  for (double trial : {0.6, 2.0, 8.0, 30.0, 80.0}) {
    double s[3] = {trial, 0, 0};
    const double dep = shell4::planeStressReturn(s, kE, kNu, law, 0.0);
    const double q = std::sqrt(s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3 * s[2] * s[2]);
    std::printf(
        "[ MaterialTabulated ] shell trial %5.1f GPa: q = %.6f GPa at ep = %.5f, the "
        "curve %.6f\n",
        trial, q, dep, curve(dep));
    EXPECT_GT(dep, 0);
    EXPECT_NEAR(q, curve(dep), 1e-9 * kSy[0]) << "trial " << trial;
  }
}

TEST(MaterialTabulated, MalformedCurvesAreRefused) {
  const ScratchDirectory dir("tabulated-bad");
  auto error = [&](const std::string& tag, const std::string& ep, const std::string& sy) {
    return setupError(writeScratchFile(std::string(dir) + "/" + tag, "in.xml", input(ep, sy)),
                      std::string(dir) + "/" + tag);
  };
  std::string e = error("count", "0, 0.1", "0.3, 0.4, 0.5");
  EXPECT_NE(e.find("'Plastic Strains' has 2 values but 'Yield Stresses' 3"), std::string::npos)
      << e;
  e = error("one", "0", "0.3");
  EXPECT_NE(e.find("the hardening curve needs 2 to 64 points, it has 1"), std::string::npos) << e;
  e = error("start", "0.01, 0.1", "0.3, 0.4");
  EXPECT_NE(e.find("must start at plastic strain 0"), std::string::npos) << e;
  e = error("order", "0, 0.1, 0.1", "0.3, 0.4, 0.5");
  EXPECT_NE(e.find("'Plastic Strains' must increase: point 3"), std::string::npos) << e;
  e = error("soft", "0, 0.1, 0.2", "0.3, 0.4, 0.35");
  EXPECT_NE(e.find("'Yield Stresses' must not decrease (softening is not supported): point 3"),
            std::string::npos)
      << e;
  e = error("negative", "0, -0.1", "0.3, 0.4");
  EXPECT_NE(e.find("parameter 'Plastic Strains': component 2 = -0.1 is out of range"),
            std::string::npos)
      << e;
}

namespace {

// A Fluid SPH cube with a Tabulated EOS (theory.md eq. (24b)).
std::string eosInput(const std::string& eps, const std::string& C, const std::string& T) {
  std::string s =
      "<ParameterList name=\"Shrike\"><ParameterList name=\"Materials\">"
      "<ParameterList name=\"gel\">"
      "<Parameter name=\"Type\" type=\"string\" value=\"Fluid\"/>"
      "<Parameter name=\"Density\" type=\"double\" value=\"1e-6\"/>"
      "<ParameterList name=\"EOS\"><Parameter name=\"Type\" type=\"string\" value=\"Tabulated\"/>"
      "<Parameter name=\"Gamma\" type=\"double\" value=\"0.5\"/>"
      "<Parameter name=\"Volumetric Strains\" type=\"Array(double)\" value=\"" +
      list(eps) +
      "\"/>"
      "<Parameter name=\"Cold Pressures\" type=\"Array(double)\" value=\"" +
      list(C) + "\"/>";
  if (!T.empty())
    s += "<Parameter name=\"Thermal Terms\" type=\"Array(double)\" value=\"" + list(T) + "\"/>";
  return s + "</ParameterList></ParameterList></ParameterList>" + cube("gel");
}

}  // namespace

// The tabulated EOS (LS-DYNA *EOS_TABULATED): its pressure and sound speed, computed here from
// the table by hand, between the points, at a point and extrapolated beyond both ends, in
// tension and compression, with and without internal energy. A malformed table is refused.
TEST(MaterialTabulated, EosTable) {
  const ScratchDirectory dir("tabulated-eos");
  const std::vector<double> eps = {0.1, 0, -0.1, -0.3}, C = {-0.2, 0, 0.3, 1.5}, T = {1, 1, 2, 4};
  const double rho0 = 1e-6, gamma = 0.5;
  Simulation sim(
      writeScratchFile(dir, "in.xml",
                       eosInput("0.1, 0, -0.1, -0.3", "-0.2, 0, 0.3, 1.5", "1, 1, 2, 4")),
      quietRun(std::string(dir)));
  const Eos& eos = materials(sim.model())[0].eos();
  for (double r : {0.8, 1.0, 1.05, 1.1, 1.2, 1.6}) {
    for (double e : {0.0, 250.0}) {
      const double rho = r * rho0, x = std::log(rho0 / rho);
      size_t k = 0;  // the segment: the first whose lower end lies below x, else the last
      while (k + 2 < eps.size() && x < eps[k + 1]) ++k;
      const double w = (x - eps[k]) / (eps[k + 1] - eps[k]);
      const double Cx = C[k] + w * (C[k + 1] - C[k]), Tx = T[k] + w * (T[k + 1] - T[k]);
      const double dC = (C[k + 1] - C[k]) / (eps[k + 1] - eps[k]);
      const double dT = (T[k + 1] - T[k]) / (eps[k + 1] - eps[k]);
      const double E = rho0 * e, pRef = Cx + gamma * Tx * E;
      const double c2 = -(dC + gamma * dT * E) / rho + pRef / (rho * rho) * gamma * Tx * rho0;
      double p = 0, c = 0;
      eos.pointValue(rho, e, p, c);
      std::printf(
          "[ MaterialTabulated ] EOS at rho/rho0 = %.2f, e = %5.1f: p = %+.6f GPa "
          "(by hand %+.6f), c = %.2f mm/ms (by hand %.2f)\n",
          r, e, p, pRef, c, std::sqrt(c2));
      EXPECT_NEAR(p, pRef, 1e-12) << "rho/rho0 = " << r << ", e = " << e;
      EXPECT_NEAR(c, std::sqrt(c2), 1e-9 * std::sqrt(c2)) << "rho/rho0 = " << r;
    }
  }
  // At the points themselves: C there (e = 0).
  for (size_t k = 0; k < eps.size(); ++k) {
    double p = 0, c = 0;
    eos.pointValue(rho0 * std::exp(-eps[k]), 0, p, c);
    EXPECT_NEAR(p, C[k], 1e-12) << "point " << k + 1;
  }

  auto error = [&](const std::string& tag, const std::string& e, const std::string& c,
                   const std::string& t) {
    return setupError(writeScratchFile(std::string(dir) + "/" + tag, "in.xml", eosInput(e, c, t)),
                      std::string(dir) + "/" + tag);
  };
  std::string e = error("order", "0, -0.1, -0.1", "0, 0.1, 0.2", "");
  EXPECT_NE(e.find("'Volumetric Strains' must decrease (from tension to compression): point 3"),
            std::string::npos)
      << e;
  e = error("falls", "0, -0.1, -0.2", "0, 0.2, 0.1", "");
  EXPECT_NE(e.find("'Cold Pressures' must not fall with compression: point 3"), std::string::npos)
      << e;
  e = error("flat", "0, -0.1", "0.1, 0.1", "");
  EXPECT_NE(e.find("'Cold Pressures' never rise with compression"), std::string::npos) << e;
  e = error("sizes", "0, -0.1, -0.2", "0, 0.1, 0.2", "1, 1");
  EXPECT_NE(e.find("'Volumetric Strains' has 3 values, 'Cold Pressures' 3 and 'Thermal Terms' 2"),
            std::string::npos)
      << e;
  e = error("one", "0", "0", "");
  EXPECT_NE(e.find("the table needs 2 to 16 points, 'Volumetric Strains' has 1"), std::string::npos)
      << e;
}

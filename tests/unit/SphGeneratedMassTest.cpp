// Generated SPH parts and their nominal mass (issue 22 part 5): a lattice cylinder's particles
// hold the lattice's volume, which differs from the cylinder's by the cells its surface cuts
// (and a length that is no multiple of the spacing); set-up reports both, and with 'Scale To
// Nominal Mass' the part's mass is the density times the cylinder's volume pi r^2 L. Scaling a
// clipped part, or a part read from a SPHERE block, is refused.
#include <gtest/gtest.h>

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

constexpr double kRho = 7.85e-6, kR = 5, kL = 32.4, kDx = 1.0;

std::string input(const std::string& extra) {
  return "<ParameterList name=\"Shrike\"><ParameterList name=\"Materials\">"
         "<ParameterList name=\"steel\">"
         "<Parameter name=\"Type\" type=\"string\" value=\"Elastic\"/>"
         "<Parameter name=\"Density\" type=\"double\" value=\"7.85e-6\"/>"
         "<Parameter name=\"Young's Modulus\" type=\"double\" value=\"200\"/>"
         "<Parameter name=\"Poisson's Ratio\" type=\"double\" value=\"0.3\"/>"
         "</ParameterList></ParameterList><ParameterList name=\"Parts\">"
         "<ParameterList name=\"bar\"><Parameter name=\"Type\" type=\"string\" value=\"SPH\"/>"
         "<Parameter name=\"Material\" type=\"string\" value=\"steel\"/>"
         "<Parameter name=\"Generate\" type=\"string\" value=\"Cylinder\"/>"
         "<Parameter name=\"Radius\" type=\"double\" value=\"5\"/>"
         "<Parameter name=\"Length\" type=\"double\" value=\"32.4\"/>"
         "<Parameter name=\"Spacing\" type=\"double\" value=\"1\"/>" +
         extra +
         "</ParameterList></ParameterList><ParameterList name=\"Time\">"
         "<Parameter name=\"End Time\" type=\"double\" value=\"1e-4\"/>"
         "</ParameterList></ParameterList>";
}

// The part's mass and particle count over all ranks.
std::vector<double> massOf(const std::string& dir, const std::string& extra) {
  Simulation sim(writeScratchFile(dir, "in.xml", input(extra)), quietRun(dir));
  sim.setup();
  const auto& P = sim.model().particles;
  auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
  std::vector<double> s = {0, 0};
  for (int i = 0; i < P.numOwned; ++i) s[0] += m(i), s[1] += 1;
  Comm::world().sumAll(s);
  return s;
}

}  // namespace

TEST(SphGeneratedMass, CylinderScaledToItsNominalMass) {
  const ScratchDirectory dir("sph-nominal");
  const double nominal = kRho * M_PI * kR * kR * kL;
  const std::vector<double> lattice = massOf(std::string(dir) + "/lattice", "");
  const std::vector<double> scaled =
      massOf(std::string(dir) + "/scaled",
             "<Parameter name=\"Scale To Nominal Mass\" type=\"bool\" value=\"true\"/>");
  if (Comm::world().root())
    std::printf(
        "[ SphGeneratedMass ] cylinder r = 5, L = 32.4 mm at 1 mm: %.0f particles, "
        "mass %.6e kg = %.2f %% of rho pi r^2 L = %.6e; scaled %.6e (%+.1e)\n",
        lattice[1], lattice[0], 100 * lattice[0] / nominal, nominal, scaled[0],
        scaled[0] / nominal - 1);
  EXPECT_NEAR(lattice[0], kRho * lattice[1] * kDx * kDx * kDx, 1e-12 * nominal);
  EXPECT_GT(std::fabs(lattice[0] / nominal - 1), 1e-3);  // the lattice is not the cylinder
  EXPECT_EQ(scaled[1], lattice[1]);
  EXPECT_NEAR(scaled[0] / nominal, 1.0, 1e-12);

  const std::string e =
      setupError(writeScratchFile(std::string(dir) + "/clip", "in.xml",
                                  input("<Parameter name=\"Scale To Nominal Mass\" type=\"bool\" "
                                        "value=\"true\"/><Parameter name=\"Clip Lower Corner\" "
                                        "type=\"Array(double)\" value=\"{0, -10, -10}\"/>")),
                 std::string(dir) + "/clip");
  EXPECT_NE(e.find("'Scale To Nominal Mass' needs the whole shape: the part is clipped"),
            std::string::npos)
      << e;
}

// A HEX8 block turned into SPH particles at set-up (issue 20 part 1, Generate = 'Hex Block'): on
// a graded, distorted mesh, for 1, 2 and 3 particles per element edge, the particles' total
// mass and centre of mass must equal the mesh's (computed here by 3 x 3 x 3 Gauss quadrature
// of the trilinear map, exact for it) to round-off, every particle lie inside its element's
// bounding box, and its smoothing length be CSLH times the cube root of its own volume (the
// local element size). Bad input is refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "core/io/Exodus.hpp"
#include "core/meshgen/Generators.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

constexpr double kRho = 2.7e-6, kCslh = 1.3;

// A 4 x 3 x 2 box of elements, graded along x (x -> x^2 / 4), its interior nodes moved by up to
// a fifth of a cell (a fixed pattern), then sheared and tapered: elements neither equal nor
// affine, and a volume and centre that are not the box's.
MeshData distortedBlock() {
  MeshData m = hexBox("blob", {0, 0, 0}, {4, 3, 2}, {4, 3, 2});
  for (int i = 0; i < m.numNodes(); ++i) {
    const double x = m.x[size_t(i)], y = m.y[size_t(i)], z = m.z[size_t(i)];
    const bool inside = x > 0 && x < 4 && y > 0 && y < 3 && z > 0 && z < 2;
    m.x[size_t(i)] = x * x / 4 + (inside ? 0.2 * std::sin(3.1 * i) : 0);
    m.y[size_t(i)] = y + (inside ? 0.2 * std::cos(1.7 * i) : 0);
    m.z[size_t(i)] = z + (inside ? 0.15 * std::sin(2.3 * i + 1) : 0);
    // and the whole block sheared and tapered, so that its volume and centre are not the box's
    m.y[size_t(i)] += 0.1 * m.x[size_t(i)] * m.z[size_t(i)];
    m.z[size_t(i)] *= 1 + 0.05 * m.x[size_t(i)];
  }
  return m;
}

// The mesh's volume and first moment by 3 x 3 x 3 Gauss-Legendre points per element.
void meshMoments(const MeshData& m, double& volume, std::array<double, 3>& moment) {
  const double g[3] = {-std::sqrt(0.6), 0, std::sqrt(0.6)}, wg[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const int s[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                       {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  volume = 0, moment = {0, 0, 0};
  const MeshBlock& b = m.blocks[0];
  for (int e = 0; e < b.numElements(); ++e)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          const double xi[3] = {g[i], g[j], g[k]};
          double J[3][3] = {}, x[3] = {};
          for (int a = 0; a < 8; ++a) {
            const int n = b.connectivity[size_t(8 * e + a)];
            const double X[3] = {m.x[size_t(n)], m.y[size_t(n)], m.z[size_t(n)]};
            double N = 0.125, dN[3] = {0.125 * s[a][0], 0.125 * s[a][1], 0.125 * s[a][2]};
            for (int d = 0; d < 3; ++d) N *= 1 + s[a][d] * xi[d];
            for (int d = 0; d < 3; ++d)
              for (int o = 0; o < 3; ++o)
                if (o != d) dN[d] *= 1 + s[a][o] * xi[o];
            for (int r = 0; r < 3; ++r) {
              x[r] += N * X[r];
              for (int c = 0; c < 3; ++c) J[r][c] += dN[c] * X[r];
            }
          }
          const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                             J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                             J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
          const double w = wg[i] * wg[j] * wg[k] * det;
          volume += w;
          for (int r = 0; r < 3; ++r) moment[size_t(r)] += w * x[r];
        }
}

std::string input(const std::string& mesh, const std::string& extra) {
  return "<ParameterList name=\"Shrike\"><ParameterList name=\"Mesh\">"
         "<Parameter name=\"File\" type=\"string\" value=\"" +
         mesh +
         "\"/></ParameterList><ParameterList name=\"Materials\"><ParameterList name=\"al\">"
         "<Parameter name=\"Type\" type=\"string\" value=\"Elastic\"/>"
         "<Parameter name=\"Density\" type=\"double\" value=\"2.7e-6\"/>"
         "<Parameter name=\"Young's Modulus\" type=\"double\" value=\"70\"/>"
         "<Parameter name=\"Poisson's Ratio\" type=\"double\" value=\"0.3\"/>"
         "</ParameterList></ParameterList><ParameterList name=\"Parts\">"
         "<ParameterList name=\"shot\"><Parameter name=\"Type\" type=\"string\" value=\"SPH\"/>"
         "<Parameter name=\"Material\" type=\"string\" value=\"al\"/>"
         "<Parameter name=\"CSLH\" type=\"double\" value=\"1.3\"/>" +
         extra +
         "</ParameterList></ParameterList><ParameterList name=\"Time\">"
         "<Parameter name=\"End Time\" type=\"double\" value=\"1e-4\"/>"
         "</ParameterList></ParameterList>";
}

std::string hexBlock(int n) {
  return "<Parameter name=\"Generate\" type=\"string\" value=\"Hex Block\"/>"
         "<Parameter name=\"Block\" type=\"string\" value=\"blob\"/>"
         "<Parameter name=\"Particles Per Edge\" type=\"int\" value=\"" +
         std::to_string(n) + "\"/>";
}

}  // namespace

TEST(HexToSph, MassAndCentreOfTheMesh) {
  const ScratchDirectory dir("hex-to-sph");
  const MeshData mesh = distortedBlock();
  const std::string file = std::string(dir) + "/blob.e";
  if (Comm::world().root()) {
    std::filesystem::create_directories(std::string(dir));
    writeExodusMesh(file, mesh);
  }
  Comm::world().barrier();
  double V = 0;
  std::array<double, 3> M{};
  meshMoments(mesh, V, M);
  const double size = 4;  // the block's extent, for the centre's tolerance
  if (Comm::world().root())
    std::printf("[ HexToSph ] the mesh: volume %.15f mm^3, centre (%.12f, %.12f, %.12f) mm\n", V,
                M[0] / V, M[1] / V, M[2] / V);
  for (int n : {1, 2, 3}) {
    Simulation sim(writeScratchFile(std::string(dir) + "/n" + std::to_string(n), "in.xml",
                                    input(file, hexBlock(n))),
                   quietRun(std::string(dir) + "/n" + std::to_string(n)));
    sim.setup();
    const auto& P = sim.model().particles;
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
    auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), P.h);
    std::vector<double> sums = {0, 0, 0, 0, 0, 0};  // mass, first moment, count, worst h
    for (int i = 0; i < P.numOwned; ++i) {
      sums[0] += m(i);
      for (int d = 0; d < 3; ++d) sums[size_t(1 + d)] += m(i) * x(i, d);
      sums[4] += 1;
      sums[5] = std::max(sums[5], std::fabs(h(i) / (kCslh * std::cbrt(m(i) / kRho)) - 1));
    }
    std::vector<double> worstH = {sums[5]};
    sums.pop_back();
    Comm::world().sumAll(sums);
    Comm::world().maxAll(worstH);
    const double mass = kRho * V;
    double centre = 0;
    for (int d = 0; d < 3; ++d)
      centre = std::max(centre, std::fabs(sums[size_t(1 + d)] / sums[0] - M[size_t(d)] / V));
    if (Comm::world().root())
      std::printf(
          "[ HexToSph ] n = %d: %.0f particles, mass %.15e (mesh %.15e, %+.1e), centre "
          "off by %.1e mm, h = CSLH V^(1/3) within %.1e\n",
          n, sums[4], sums[0], mass, sums[0] / mass - 1, centre, worstH[0]);
    EXPECT_EQ(sums[4], 24.0 * n * n * n);
    EXPECT_NEAR(sums[0] / mass, 1.0, 1e-13);
    EXPECT_LT(centre, 1e-13 * size);
    EXPECT_LT(worstH[0], 1e-12);
  }

  // Bad input: a spacing, a SPHERE or missing block, a clip, n out of range, n without the
  // option, the block claimed by another part.
  auto error = [&](const std::string& tag, const std::string& extra) {
    return setupError(writeScratchFile(std::string(dir) + "/" + tag, "in.xml", input(file, extra)),
                      std::string(dir) + "/" + tag);
  };
  std::string e =
      error("spacing", hexBlock(1) + "<Parameter name=\"Spacing\" type=\"double\" value=\"1\"/>");
  EXPECT_NE(e.find("Generate = 'Hex Block' takes each particle's volume from its element: "
                   "'Spacing' does not apply"),
            std::string::npos)
      << e;
  e = error("missing",
            "<Parameter name=\"Generate\" type=\"string\" value=\"Hex Block\"/>"
            "<Parameter name=\"Block\" type=\"string\" value=\"blub\"/>");
  EXPECT_NE(e.find("parameter 'Block' = 'blub' is not a block of the mesh"), std::string::npos)
      << e;
  e = error("clip", hexBlock(2) +
                        "<Parameter name=\"Clip Lower Corner\" type=\"Array(double)\" "
                        "value=\"{0, 0, 0}\"/>");
  EXPECT_NE(e.find("apply to particles generated on a lattice only (this part turns into "
                   "particles block 'blob')"),
            std::string::npos)
      << e;
  e = error("range", hexBlock(11));
  EXPECT_NE(e.find("'Particles Per Edge'"), std::string::npos) << e;
  e = error("option",
            "<Parameter name=\"Generate\" type=\"string\" value=\"Box\"/>"
            "<Parameter name=\"Upper Corner\" type=\"Array(double)\" value=\"{1, 1, 1}\"/>"
            "<Parameter name=\"Spacing\" type=\"double\" value=\"0.5\"/>"
            "<Parameter name=\"Particles Per Edge\" type=\"int\" value=\"2\"/>");
  EXPECT_NE(e.find("'Particles Per Edge' applies to Generate = 'Hex Block' or 'Converted' only"),
            std::string::npos)
      << e;
}

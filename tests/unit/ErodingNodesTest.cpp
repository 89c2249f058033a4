// Eroding "Nodes to Surface" (issue 17 part 3, theory.md §5.5, eqs. (75)-(76)): a free rigid
// hex8 projectile perforating an eroding hex8 aluminium plate
// (input/verification/eroding_rigid_perforation.xml).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/Simulation.hpp"
#include "modules/contact/ContactCommon.hpp"
#include "tests/unit/ErodingUtil.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

// The projectile's nodes (every rank holds the rigid body whole) and the plate's live nodes
// (the nodes of its live elements, every rank's), as x, y, z triples.
void contactPoints(Model& model, std::vector<double>& rigidNodes, std::vector<double>& live) {
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
  auto body = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.body);
  rigidNodes.clear();
  for (int i = 0; i < model.nodes.count; ++i)
    if (body(i) >= 0) rigidNodes.insert(rigidNodes.end(), {x(i, 0), x(i, 1), x(i, 2)});
  std::vector<char> mark(size_t(model.nodes.count), 0);
  for (const auto& E : model.elements) {
    if (E.body >= 0) continue;
    auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
    auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
    for (int e = 0; e < E.numElements(); ++e)
      if (st(e) == 0)
        for (size_t a = 0; a < conn.extent(1); ++a) mark[size_t(conn(e, a))] = 1;
  }
  std::vector<double> mine;
  for (int i = 0; i < model.nodes.count; ++i)
    if (mark[size_t(i)]) mine.insert(mine.end(), {x(i, 0), x(i, 1), x(i, 2)});
  live = model.allGather(mine);
}

struct Perforation {
  double residual = 0;      // the projectile's velocity along z at the end (m/s)
  double worstEnergy = 0;   // the largest |E(t) - E(0)| / E(0)
  double deepestNode = 0;   // a projectile node in a live plate element (deepestInside)
  double deepestPlate = 0;  // a live plate node in the projectile
  double erodedMass = 0, erodedInternal = 0, erodedKinetic = 0;
  double bottom = 1e300;  // the projectile's lowest node at the end (mm)
  double seconds = 0;
};

// Runs the perforation with the plate's cells `cells` ("" : the input's 16 x 16 x 4);
// `eroding` false switches the eroding contact off (the mutation check).
Perforation perforate(const std::string& cells, const std::string& tag, bool eroding = true) {
  const auto t0 = std::chrono::steady_clock::now();
  const ScratchDirectory dir("eroding-nodes-" + tag);
  const std::string src = inputFile("eroding_rigid_perforation.xml");
  std::vector<std::pair<std::string, std::string>> edits;
  if (!cells.empty()) edits.emplace_back("{16, 16, 4}", cells);
  if (!eroding)
    edits.emplace_back("name=\"Eroding\" type=\"bool\" value=\"true\"",
                       "name=\"Eroding\" type=\"bool\" value=\"false\"");
  const std::string input = edits.empty() ? src : editedInput(dir, "perforation.xml", src, edits);
  Simulation sim(input, quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const double e0 = sim.sums().total();
  Perforation r;
  std::vector<double> rigidNodes, live;
  stepToEnd(sim, [&](Model& m) {
    const GlobalSums s = sim.sums();
    r.worstEnergy = std::max(r.worstEnergy, std::fabs(s.total() - e0) / e0);
    contactPoints(m, rigidNodes, live);
    r.deepestNode = std::max(r.deepestNode, deepestInside(m, rigidNodes, false));
    r.deepestPlate = std::max(r.deepestPlate, deepestInside(m, live, true));
    r.erodedMass = historyColumn(s, "eroded_mass");
    r.erodedInternal = historyColumn(s, "eroded_internal_energy");
    r.erodedKinetic = historyColumn(s, "eroded_kinetic_energy");
  });
  // The rigid body's nodes are on every rank: its mean velocity here is the body's.
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.v);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
  auto body = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.body);
  double vz = 0;
  int count = 0;
  for (int i = 0; i < model.nodes.count; ++i)
    if (body(i) >= 0) vz += v(i, 2), ++count, r.bottom = std::min(r.bottom, x(i, 2));
  r.residual = vz / std::max(count, 1);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void print(const char* what, const Perforation& r) {
  if (Comm::world().root())
    std::printf(
        "[ ErodingNodes ] %s: residual velocity %.2f m/s, energy balance %.3f %%, deepest "
        "projectile node in a live plate element %.3f, live plate node in the projectile %.3f "
        "of the allowed depth, eroded mass %.4g kg (kinetic %.4g, internal %.4g J), projectile "
        "bottom z = %.2f mm, %.1f s\n",
        what, r.residual, 100 * r.worstEnergy, r.deepestNode, r.deepestPlate, r.erodedMass,
        r.erodedKinetic, r.erodedInternal, r.bottom, r.seconds);
}

}  // namespace

// The projectile perforates: it ends below the plate (z < -4 mm) still moving down; no
// projectile node is ever inside a live plate element and no live plate node inside the
// projectile deeper than a face takes; the energy balance within 2 % of the projectile's
// kinetic energy; the eroded mass and energies reported.
TEST(ErodingNodes, RigidProjectilePerforatesThroughErodedElementsOnly) {
  const Perforation r = perforate("", "h1");
  print("h = 1 mm", r);
  EXPECT_LT(r.residual, -50.0);
  EXPECT_LT(r.bottom, -4.0);
  EXPECT_LT(r.deepestNode, 1.0);
  EXPECT_LT(r.deepestPlate, 1.0);
  EXPECT_LT(r.worstEnergy, 0.02);
  EXPECT_GT(r.erodedMass, 0.0);
  EXPECT_GT(r.erodedInternal, 0.0);
}

// The mesh study (docs/verification.md), at 1 rank in CI (13 s; at 2 ranks on the shared
// 2-core machine 80 s, and ranks.eroding_rigid_perforation.bits shows the run is the same
// bits at 1-4 ranks): plate h = 1, 0.667, 0.5 mm, the projectile's mesh kept. The residual
// velocity converges at least to first order in h (its second change at most half the first,
// as the steps of h, 1/3 then 1/6 mm: a merely smaller change would also pass an oscillating
// sequence), and each mesh keeps the contact and the energy balance.
TEST(ErodingNodesMeshStudy, ResidualVelocityConvergesWithTheMesh) {
  const Perforation a = perforate("", "m1"), b = perforate("{24, 24, 6}", "m2"),
                    c = perforate("{32, 32, 8}", "m3");
  print("h = 1 mm", a), print("h = 0.667 mm", b), print("h = 0.5 mm", c);
  for (const Perforation* r : {&a, &b, &c}) {
    EXPECT_LT(r->deepestNode, 1.0);
    EXPECT_LT(r->deepestPlate, 1.0);
    EXPECT_LT(r->worstEnergy, 0.02);
  }
  EXPECT_LT(std::fabs(c.residual - b.residual), 0.5 * std::fabs(b.residual - a.residual));
}

// Bad input: the eroding surface cannot follow a side set's faces; the error names the
// contact, 'Eroding' and the side-set parameter.
TEST(ErodingNodes, SideSetsWithErodingAreRefused) {
  for (const char* param : {"Master Side Sets", "Slave Side Sets"}) {
    const ScratchDirectory dir("eroding-nodes-sideset");
    const std::string input =
        editedInput(dir, "bad.xml", inputFile("eroding_rigid_perforation.xml"),
                    {{"<Parameter name=\"Eroding\" type=\"bool\" value=\"true\"/>",
                      std::string("<Parameter name=\"Eroding\" type=\"bool\" value=\"true\"/>\n"
                                  "      <Parameter name=\"") +
                          param + "\" type=\"Array(string)\" value=\"{plate_zmax}\"/>"}});
    std::string message;
    try {
      Simulation sim(input, quietRun(dir));
      sim.setup();
    } catch (const std::exception& e) {
      message = e.what();
    }
    EXPECT_NE(message.find("'Eroding'"), std::string::npos) << message;
    EXPECT_NE(message.find(param), std::string::npos) << message;
    EXPECT_NE(message.find("impact"), std::string::npos) << message;
  }
}

// Eroding contact (issue 17 part 3, theory.md §5.5): an SPH steel sphere perforating a hex8
// aluminium plate whose elements erode (input/verification/eroding_perforation.xml).
#include <gtest/gtest.h>

#include <algorithm>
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

// The deepest any active particle is inside a live hex8 element, as a fraction of the depth
// half the element's thickness, 0.5 V / A (a face takes penetrations up to that depth; deeper,
// the particle has passed through it, theory.md §5.2), over all ranks. 0: none inside.
double deepestInLiveElement(Model& model) {
  const auto& P = model.particles;
  auto px = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  auto pst = Kokkos::create_mirror_view_and_copy(HostSpace(), P.status);
  std::vector<double> mine;
  for (int i = 0; i < P.numOwned; ++i)
    if (pst(i) == 0) mine.insert(mine.end(), {px(i, 0), px(i, 1), px(i, 2)});
  return deepestInside(model, model.allGather(mine), false);
}

struct Perforation {
  double residual = 0;     // the sphere's mean vertical velocity at the end (m/s)
  double worstEnergy = 0;  // the largest |E(t) - E(0)| / E(0)
  double deepest = 0;      // deepestInLiveElement, the largest over the steps
  double erodedMass = 0, plateMass = 0, erodedInternal = 0, erodedKinetic = 0;
  double lowestParticle = 1e300;  // the lowest particle's height at the end
};

// Runs the perforation with the plate's cells `cells` ("" : the input's 16 x 16 x 4).
// `spacing` ("" : the input's 0.5 mm) the sphere's particle spacing.
Perforation perforate(const std::string& cells, const std::string& tag,
                      const std::string& spacing = "") {
  const ScratchDirectory dir("eroding-" + tag);
  const std::string src = inputFile("eroding_perforation.xml");
  std::vector<std::pair<std::string, std::string>> edits;
  if (!cells.empty()) edits.emplace_back("{16, 16, 4}", cells);
  if (!spacing.empty())
    edits.emplace_back("name=\"Spacing\" type=\"double\" value=\"0.5\"",
                       "name=\"Spacing\" type=\"double\" value=\"" + spacing + "\"");
  const std::string input = edits.empty() ? src : editedInput(dir, "perforation.xml", src, edits);
  Simulation sim(input, quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const double e0 = sim.sums().total();
  Perforation r;
  stepToEnd(sim, [&](Model& m) {
    const GlobalSums s = sim.sums();
    r.worstEnergy = std::max(r.worstEnergy, std::fabs(s.total() - e0) / e0);
    r.deepest = std::max(r.deepest, deepestInLiveElement(m));
    r.erodedMass = historyColumn(s, "eroded_mass");
    r.erodedInternal = historyColumn(s, "eroded_internal_energy");
    r.erodedKinetic = historyColumn(s, "eroded_kinetic_energy");
  });
  const auto& P = model.particles;
  auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), P.vs);
  auto px = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
  std::vector<double> s = {0, 0};
  std::vector<double> low = {-1e300};
  for (int i = 0; i < P.numOwned; ++i) {
    s[0] += m(i) * vs(i, 2), s[1] += m(i);
    low[0] = std::max(low[0], -px(i, 2));
  }
  model.sumAll(s);
  model.maxAll(low);
  r.residual = s[0] / s[1];
  r.lowestParticle = -low[0];
  r.plateMass = 2.7e-6 * 16 * 16 * 4;
  return r;
}

void print(const char* what, const Perforation& r) {
  if (Comm::world().root())
    std::printf(
        "[ ErodingContact ] %s: residual velocity %.2f m/s, energy balance %.3f %%, deepest "
        "in a live element %.3f of its allowed depth, eroded mass %.4g of %.4g kg "
        "(kinetic %.4g, internal %.4g J), lowest particle z = %.2f mm\n",
        what, r.residual, 100 * r.worstEnergy, r.deepest, r.erodedMass, r.plateMass,
        r.erodedKinetic, r.erodedInternal, r.lowestParticle);
}

}  // namespace

// The sphere perforates: it leaves below the plate (z < -4 mm) still moving down; no particle
// is ever inside a live element deeper than a face takes (the faces exposed by erosion hold
// them); the energy balance within 2 %; the eroded mass and energies reported.
TEST(ErodingContact, SpherePerforatesThroughErodedElementsOnly) {
  const Perforation r = perforate("", "h1");
  print("h = 1 mm", r);
  EXPECT_LT(r.residual, -50.0);
  EXPECT_LT(r.lowestParticle, -4.0);
  EXPECT_LT(r.deepest, 1.0);
  EXPECT_LT(r.worstEnergy, 0.02);
  EXPECT_GT(r.erodedMass, 0.0);
  EXPECT_LT(r.erodedMass, 0.5 * r.plateMass);
  EXPECT_GT(r.erodedInternal, 0.0);
}

// The mesh study (docs/verification.md): plate h, h/1.5, h/2 (the sphere's spacing kept); the
// residual velocity's changes between successive meshes must decrease. Long: only with
// SHRIKE_LONG_TESTS set. It FAILS today (-281.5, -322.0, -361.2 m/s with the rounded edges of
// theory.md eq. (50a), changes 40.5 then 39.1 m/s; -283.0, -319.4, -361.2 before, 36.3 then
// 41.8 m/s; docs/verification.md). Not the erosion criterion: a rigid projectile converges on
// the same plates (ErodingNodes); the SPH side is not yet separated.
TEST(ErodingContact, ResidualVelocityConvergesWithTheMesh) {
  if (!std::getenv("SHRIKE_LONG_TESTS"))
    GTEST_SKIP() << "set SHRIKE_LONG_TESTS to run the mesh study";
  const Perforation a = perforate("", "m1"), b = perforate("{24, 24, 6}", "m2"),
                    c = perforate("{32, 32, 8}", "m3");
  print("h = 1 mm", a), print("h = 0.667 mm", b), print("h = 0.5 mm", c);
  for (const Perforation* r : {&a, &b, &c}) {
    EXPECT_LT(r->deepest, 1.0);
    EXPECT_LT(r->worstEnergy, 0.02);
  }
  EXPECT_LT(std::fabs(c.residual - b.residual), std::fabs(b.residual - a.residual));
}

// The same study with the sphere refined with the plate (spacing h/2: 0.5, 0.333, 0.25 mm),
// to tell the projectile's resolution from the plate's (docs/verification.md), judged as
// ErodingNodes' study: at least first order in h (the second change at most half the first;
// "smaller" alone passes this oscillating sequence). Long: only with SHRIKE_LONG_TESTS set.
// It FAILS (-283.0, -394.5, -291.0 m/s: changes 111.4 then 103.5 m/s).
TEST(ErodingContact, ResidualVelocityConvergesWithPlateAndSphereRefined) {
  if (!std::getenv("SHRIKE_LONG_TESTS"))
    GTEST_SKIP() << "set SHRIKE_LONG_TESTS to run the mesh study";
  const Perforation a = perforate("", "t1"), b = perforate("{24, 24, 6}", "t2", "0.3333"),
                    c = perforate("{32, 32, 8}", "t3", "0.25");
  print("h = 1 mm, spacing 0.5 mm", a), print("h = 0.667 mm, spacing 0.333 mm", b);
  print("h = 0.5 mm, spacing 0.25 mm", c);
  for (const Perforation* r : {&a, &b, &c}) {
    EXPECT_LT(r->deepest, 1.0);
    EXPECT_LT(r->worstEnergy, 0.02);
  }
  EXPECT_LT(std::fabs(c.residual - b.residual), 0.5 * std::fabs(b.residual - a.residual));
}

// Bad input: the eroding surface cannot follow a side set's faces; the error names 'Eroding'.
TEST(ErodingContact, SideSetsWithErodingAreRefused) {
  const ScratchDirectory dir("eroding-sideset");
  const std::string input =
      editedInput(dir, "bad.xml", inputFile("eroding_perforation.xml"),
                  {{"<Parameter name=\"Eroding\" type=\"bool\" value=\"true\"/>",
                    "<Parameter name=\"Eroding\" type=\"bool\" value=\"true\"/>\n"
                    "      <Parameter name=\"Master Side Sets\" type=\"Array(string)\" "
                    "value=\"{plate_zmax}\"/>"}});
  std::string message;
  try {
    Simulation sim(input, quietRun(dir));
    sim.setup();
  } catch (const std::exception& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("'Eroding'"), std::string::npos) << message;
  EXPECT_NE(message.find("Master Side Sets"), std::string::npos) << message;
}

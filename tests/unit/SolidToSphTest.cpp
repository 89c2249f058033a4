// Solid elements turned into particles during the run (issue 20 part 2, theory.md §4.6): a free
// rigid projectile perforating an aluminium plate whose failed elements become debris particles
// (input/verification/solid_to_sph_perforation.xml). A closed system: mass and momentum are
// conserved to round-off through every conversion, the energy balance closes with the
// conversion's term; bad inputs are refused naming the parameter and the valid choices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/Simulation.hpp"
#include "tests/unit/ErodingUtil.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

struct Debris {
  double worstMass = 0;      // the largest |m(t) - m(0)| / m(0)
  double worstMomentum = 0;  // the largest |P(t) - P(0)| / |P(0)|, each component
  double worstEnergy = 0;    // the largest |E(t) - E(0)| / E(0)
  double converted = 0, convertedMass = 0, conversionEnergy = 0;
  double activeMass = 0;    // the active particles' mass at the end (all ranks)
  long long active = 0;     // ... and their number
  long long particles = 0;  // the particle count (dormant ones included) on every row
  bool countSteady = true;
  double deepest = 0;  // an active particle in a live plate element (deepestInside)
};

Debris run(const std::string& tag, const std::vector<std::pair<std::string, std::string>>& edits,
           const std::string& endTime = "0.012") {
  const ScratchDirectory dir("solid-to-sph-" + tag);
  std::vector<std::pair<std::string, std::string>> all = edits;
  all.emplace_back("<Parameter name=\"End Time\" type=\"double\" value=\"0.03\"/>",
                   "<Parameter name=\"End Time\" type=\"double\" value=\"" + endTime + "\"/>");
  const std::string input =
      editedInput(dir, "debris.xml", inputFile("solid_to_sph_perforation.xml"), all);
  Simulation sim(input, quietRun(dir));
  sim.setup();
  const GlobalSums s0 = sim.sums();
  const double e0 = s0.total(), m0 = s0.mass;
  const double p0 = std::sqrt(s0.momentum[0] * s0.momentum[0] + s0.momentum[1] * s0.momentum[1] +
                              s0.momentum[2] * s0.momentum[2]);
  Debris r;
  r.particles = s0.particles;
  int step = 0;
  stepToEnd(sim, [&](Model& m) {
    const GlobalSums s = sim.sums();
    r.worstMass = std::max(r.worstMass, std::fabs(s.mass - m0) / m0);
    for (int d = 0; d < 3; ++d)
      r.worstMomentum =
          std::max(r.worstMomentum, std::fabs(s.momentum[size_t(d)] - s0.momentum[size_t(d)]) / p0);
    r.worstEnergy = std::max(r.worstEnergy, std::fabs(s.total() - e0) / e0);
    r.countSteady = r.countSteady && s.particles == r.particles;
    r.converted = historyColumn(s, "converted_elements");
    r.convertedMass = historyColumn(s, "converted_mass");
    r.conversionEnergy = historyColumn(s, "conversion_energy");
    if (++step % 20 == 0) {  // active particles inside live plate elements
      auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), m.particles.x);
      auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), m.particles.status);
      std::vector<double> mine;
      for (int i = 0; i < m.particles.numOwned; ++i)
        if (st(i) == kActive) mine.insert(mine.end(), {x(i, 0), x(i, 1), x(i, 2)});
      r.deepest = std::max(r.deepest, deepestInside(m, m.allGather(mine), false));
    }
  });
  Model& model = sim.model();
  auto mass = Kokkos::create_mirror_view_and_copy(HostSpace(), model.particles.m);
  auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), model.particles.status);
  std::vector<double> mine = {0, 0};
  for (int i = 0; i < model.particles.numOwned; ++i)
    if (st(i) == kActive) mine[0] += mass(i), mine[1] += 1;
  model.sumAll(mine);
  r.activeMass = mine[0], r.active = (long long)mine[1];
  if (Comm::world().root())
    std::printf(
        "[ SolidToSph ] %s: %g elements converted (%g kg, %lld active particles of %lld), mass "
        "error %.2e, momentum error %.2e, energy balance %.3f %% (conversion term %.4g J of "
        "%.4g), deepest particle in a live element %.3f of the allowed depth\n",
        tag.c_str(), r.converted, r.convertedMass, r.active, r.particles, r.worstMass,
        r.worstMomentum, 100 * r.worstEnergy, r.conversionEnergy, e0, r.deepest);
  return r;
}

}  // namespace

// Every failed plate element wakes its particle with its mass and momentum: the model's mass
// and momentum stay those of t = 0 to round-off on every step (tolerance 1e-13: a conversion
// that misses a node's share by one part in 8 moves the momentum by 1e-3), the active
// particles hold exactly the converted mass, the particle count never changes, and the energy
// balance closes within 2 % with the conversion's term. No debris particle enters a live plate
// element deeper than a face takes.
TEST(SolidToSph, DebrisConserveMassAndMomentum) {
  const Debris r = run("n1", {});
  EXPECT_GT(r.converted, 50.0);
  EXPECT_LT(r.worstMass, 1e-13);
  EXPECT_LT(r.worstMomentum, 1e-13);
  EXPECT_LT(r.worstEnergy, 0.02);
  EXPECT_GT(r.conversionEnergy, 0.0);
  EXPECT_EQ(double(r.active), r.converted);
  EXPECT_NEAR(r.activeMass, r.convertedMass, 1e-14 * r.convertedMass);
  EXPECT_NEAR(r.convertedMass, r.converted * 2.7e-6, 1e-12 * r.convertedMass);  // 1 mm^3 each
  EXPECT_TRUE(r.countSteady);
  EXPECT_LT(r.deepest, 1.0);
}

// Two particles per edge: eight per element, each with its share of the element's mass.
TEST(SolidToSph, EightParticlesPerElement) {
  const Debris r =
      run("n2",
          {{"<Parameter name=\"Source Part\" type=\"string\" value=\"plate\"/>",
            "<Parameter name=\"Source Part\" type=\"string\" value=\"plate\"/>\n"
            "      <Parameter name=\"Particles Per Edge\" type=\"int\" value=\"2\"/>"}},
          "0.006");
  EXPECT_GT(r.converted, 20.0);
  EXPECT_EQ(r.particles, 8 * 1024);
  EXPECT_EQ(double(r.active), 8 * r.converted);
  EXPECT_NEAR(r.activeMass, r.convertedMass, 1e-14 * r.convertedMass);
  EXPECT_LT(r.worstMass, 1e-13);
  EXPECT_LT(r.worstMomentum, 1e-13);
}

// Bad input: each error names the part, the parameter and what would be valid.
TEST(SolidToSph, BadInputsAreRefused) {
  const ScratchDirectory dir("solid-to-sph-bad");
  const std::string src = inputFile("solid_to_sph_perforation.xml");
  const std::string source = "<Parameter name=\"Source Part\" type=\"string\" value=\"plate\"/>";
  struct Case {
    std::vector<std::pair<std::string, std::string>> edits;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {{{source, ""}}, {"debris", "'Source Part'", "'plate'"}},
      {{{source, "<Parameter name=\"Source Part\" type=\"string\" value=\"plat\"/>"}},
       {"'plat' is not a part", "'plate'"}},
      {{{source, "<Parameter name=\"Source Part\" type=\"string\" value=\"debris\"/>"}},
       {"'debris' is a 'SPH' part", "Solid"}},
      {{{source, "<Parameter name=\"Source Part\" type=\"string\" value=\"projectile\"/>"},
        {"<Parameter name=\"Material\" type=\"string\" value=\"aluminium\"/>\n      "
         "<Parameter name=\"Generate\" type=\"string\" value=\"Converted\"/>",
         "<Parameter name=\"Material\" type=\"string\" value=\"rigid steel\"/>\n      "
         "<Parameter name=\"Generate\" type=\"string\" value=\"Converted\"/>"}},
       {"'projectile'", "Rigid"}},
      {{{"<Parameter name=\"Material\" type=\"string\" value=\"aluminium\"/>\n      "
         "<Parameter name=\"Generate\" type=\"string\" value=\"Converted\"/>",
         "<Parameter name=\"Material\" type=\"string\" value=\"rigid steel\"/>\n      "
         "<Parameter name=\"Generate\" type=\"string\" value=\"Converted\"/>"}},
       {"take its material 'aluminium'", "'Material'"}},
      {{{"<Parameter name=\"Erosion Plastic Strain\" type=\"double\" value=\"0.3\"/>", ""}},
       {"no failure criterion", "'Erosion Plastic Strain'", "D1-D5", "Erosion Time Step"}},
      {{{source, source + "\n      <Parameter name=\"Block\" type=\"string\" value=\"plate\"/>"}},
       {"'Block' does not apply to Generate = 'Converted'"}},
      {{{"<Parameter name=\"Generate\" type=\"string\" value=\"Converted\"/>",
         "<Parameter name=\"Generate\" type=\"string\" value=\"Box\"/>"}},
       {"'Source Part' applies to Generate = 'Converted' only"}},
  };
  for (const auto& c : cases) {
    const std::string msg = setupError(editedInput(dir, "bad.xml", src, c.edits), dir);
    for (const auto& e : c.expected) EXPECT_NE(msg.find(e), std::string::npos) << msg;
    EXPECT_NE(msg.find("Shrike/Parts/debris"), std::string::npos) << msg;
  }
}

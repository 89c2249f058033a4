// Initial material state from fields (issue 19 §3): a part's 'Initial State Fields' name
// element variables of its block in the mesh file (as an earlier run's results hold them); the
// first frame of the results must carry them element by element (particle by particle): the
// particles' density, with their mass that density times their volume, and the internal energy
// and plastic strain of particles, hex8 solids and shells. Bad fields are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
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

std::string p(const std::string& name, const std::string& type, const std::string& value) {
  return "<Parameter name=\"" + name + "\" type=\"" + type + "\" value=\"" + value + "\"/>";
}
std::string list(const std::string& name, const std::string& body) {
  return "<ParameterList name=\"" + name + "\">" + body + "</ParameterList>";
}
std::string input(const std::string& parts, const std::string& mesh) {
  return list("Shrike",
              list("Mesh", p("File", "string", mesh)) +
                  list("Materials", list("steel", p("Type", "string", "Elastic-Plastic") +
                                                      p("Density", "double", "7.85e-6") +
                                                      p("Young's Modulus", "double", "200") +
                                                      p("Poisson's Ratio", "double", "0.3") +
                                                      p("Yield Stress", "double", "0.3")) +
                                        list("wall", p("Type", "string", "Rigid") +
                                                         p("Density", "double", "7.85e-6") +
                                                         p("Young's Modulus", "double", "200") +
                                                         p("Poisson's Ratio", "double", "0.3"))) +
                  list("Parts", parts) + list("Time", p("End Time", "double", "1e-5")) +
                  list("Output", p("Interval", "double", "1e-5")));
}

// The fields the test sets, by block and element id (step 2 of the mesh file; step 1 holds -1).
double density(long long id) {
  return 7.85e-6 * (1 + 0.01 * double(id % 7));
}
double energy(int block, long long id) {
  return 100.0 * block + 3.0 * double(id);
}
double plastic(int block, long long id) {
  return 0.001 * block + 1e-4 * double(id);
}

}  // namespace

TEST(InitialState, FromElementVariablesOfTheMesh) {
  const ScratchDirectory dir("initial-state");
  MeshData m = hexBox("brick", {0, 0, 0}, {2, 2, 1}, {2, 2, 1});
  m.append(shellPlate("plate", {0, 0, 6}, {2, 0, 0}, {0, 2, 0}, 2, 2));
  m.append(particleBox("balls", {0.5, 0.5, 3}, {2.5, 2.5, 4}, 0.5));
  const std::string mesh = std::string(dir) + "/model.e";
  const std::vector<std::string> names = {"DENSITY", "INTERNAL_ENERGY", "PLASTIC_STRAIN",
                                          "PRESSURE"};
  if (Comm::world().root()) {
    std::filesystem::create_directories(std::string(dir));
    ExodusLayout layout;
    layout.element = names;
    layout.truth = {{0, 1, 1, 0}, {0, 1, 1, 0}, {1, 1, 1, 1}};  // DENSITY, PRESSURE: particles
    ExodusWriter w(mesh, m, layout);
    for (int step = 1; step <= 2; ++step) {
      std::vector<std::vector<std::vector<double>>> element(m.blocks.size());
      for (size_t b = 0; b < m.blocks.size(); ++b) {
        const MeshBlock& blk = m.blocks[b];
        element[b].assign(4, std::vector<double>(size_t(blk.numElements()), -1.0));
        if (step == 1) continue;
        for (int e = 0; e < blk.numElements(); ++e) {
          const long long id = blk.elementIds.empty() ? e + 1 : blk.elementIds[size_t(e)];
          element[b][0][size_t(e)] = density(id);
          element[b][1][size_t(e)] = energy(int(b), id);
          element[b][2][size_t(e)] = plastic(int(b), id);
        }
        if (b < 2) element[b][0].clear(), element[b][3].clear();
      }
      w.writeStep(0.1 * step, {}, element, {});
    }
  }
  Comm::world().barrier();
  auto fields = [](bool rho) {
    return list("Initial State Fields", (rho ? p("Density", "string", "DENSITY") : std::string()) +
                                            p("Specific Energy", "string", "INTERNAL_ENERGY") +
                                            p("Plastic Strain", "string", "PLASTIC_STRAIN") +
                                            p("Step", "int", "2"));
  };
  const std::string parts =
      list("base", p("Type", "string", "Solid") + p("Material", "string", "steel") +
                       p("Block", "string", "brick") + fields(false)) +
      list("skin", p("Type", "string", "Shell") + p("Material", "string", "steel") +
                       p("Block", "string", "plate") + p("Thickness", "double", "0.2") +
                       fields(false)) +
      list("shot", p("Type", "string", "SPH") + p("Material", "string", "steel") +
                       p("Block", "string", "balls") + fields(true));
  const std::string file = writeScratchFile(dir, "in.xml", input(parts, mesh));
  std::string results;
  {
    Simulation sim(file, quietRun(std::string(dir)));
    sim.setup();
    sim.run();
    results = sim.resultsFile();
  }
  Comm::world().barrier();
  const MeshData out = readExodus(results);
  ASSERT_EQ(out.blocks.size(), 3u);
  double worst = 0;
  int checked = 0;
  for (size_t b = 0; b < out.blocks.size(); ++b) {
    const MeshBlock& blk = out.blocks[b];
    const bool sph = blk.type == ElementType::Sphere;
    const auto v = readExodusElementVariables(
        results, blk.id, {"DENSITY", "INTERNAL_ENERGY", "PLASTIC_STRAIN", "MASS"}, 1);
    for (int e = 0; e < blk.numElements(); ++e) {
      const long long id = blk.elementIds[size_t(e)];
      const size_t k = size_t(e);
      EXPECT_DOUBLE_EQ(v[1][k], energy(int(b), id)) << blk.name << " element " << id;
      EXPECT_DOUBLE_EQ(v[2][k], plastic(int(b), id)) << blk.name << " element " << id;
      worst = std::max({worst, std::fabs(v[1][k] / energy(int(b), id) - 1),
                        std::fabs(v[2][k] / plastic(int(b), id) - 1)});
      if (sph) {  // the density, and the mass: density x volume (0.5^3 mm^3)
        EXPECT_DOUBLE_EQ(v[0][k], density(id)) << "particle " << id;
        EXPECT_DOUBLE_EQ(v[3][k], density(id) * 0.125) << "particle " << id;
        worst = std::max({worst, std::fabs(v[0][k] / density(id) - 1),
                          std::fabs(v[3][k] / (density(id) * 0.125) - 1)});
      }
      ++checked;
    }
  }
  if (Comm::world().root())
    std::printf(
        "[ InitialState ] %d elements and particles read back from the first frame: "
        "largest relative difference %.2e\n",
        checked, worst);
  EXPECT_EQ(checked, 4 + 4 + 32);

  // Bad fields, each named: a variable the file lacks (those it has listed), a block without
  // values of it, a negative plastic strain, a generated part, a rigid part, two energies, a
  // step without a variable, a density for a solid.
  auto error = [&](const std::string& tag, const std::string& part) {
    return setupError(writeScratchFile(std::string(dir) + "/" + tag, "in.xml", input(part, mesh)),
                      std::string(dir) + "/" + tag);
  };
  auto solid = [&](const std::string& body, const std::string& mat = "steel",
                   const std::string& extra = "") {
    return list("base", p("Type", "string", "Solid") + p("Material", "string", mat) +
                            p("Block", "string", "brick") + extra +
                            list("Initial State Fields", body));
  };
  std::string e = error("name", solid(p("Specific Energy", "string", "ENERGY")));
  EXPECT_NE(e.find("Shrike/Parts/base/Initial State Fields: Exodus file '" + mesh +
                   "': has no element variable 'ENERGY'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("Element variables: 'DENSITY', 'INTERNAL_ENERGY', 'PLASTIC_STRAIN', "
                   "'PRESSURE'"),
            std::string::npos)
      << e;
  e = error("truth", solid(p("Specific Energy", "string", "PRESSURE")));
  EXPECT_NE(e.find("element block 1 has no values of element variable 'PRESSURE' (its truth "
                   "table)"),
            std::string::npos)
      << e;
  e = error("negative", solid(p("Plastic Strain", "string", "PLASTIC_STRAIN")));  // step 1: -1
  EXPECT_NE(e.find("element variable 'PLASTIC_STRAIN' is -1 at element 1 of block 'brick': a "
                   "plastic strain must not be negative"),
            std::string::npos)
      << e;
  e = error(
      "generated",
      list("gen",
           p("Type", "string", "Solid") + p("Material", "string", "steel") +
               p("Generate", "string", "Box") + p("Upper Corner", "Array(double)", "{1, 1, 1}") +
               p("Cells", "Array(double)", "{1, 1, 1}") +
               list("Initial State Fields", p("Specific Energy", "string", "INTERNAL_ENERGY"))));
  EXPECT_NE(e.find("the part must be read from a block of the mesh ('Block'), not generated"),
            std::string::npos)
      << e;
  e = error("rigid", solid(p("Specific Energy", "string", "INTERNAL_ENERGY"), "wall"));
  EXPECT_NE(e.find("the part is rigid: it has no material state to start from"), std::string::npos)
      << e;
  e = error("both", list("shot", p("Type", "string", "SPH") + p("Material", "string", "steel") +
                                     p("Block", "string", "balls") +
                                     p("Initial Specific Energy", "double", "5") +
                                     list("Initial State Fields",
                                          p("Specific Energy", "string", "INTERNAL_ENERGY") +
                                              p("Step", "int", "2"))));
  EXPECT_NE(e.find("both 'Initial Specific Energy' and 'Initial State Fields'/'Specific Energy'"),
            std::string::npos)
      << e;
  e = error("step", solid(p("Step", "int", "2")));
  EXPECT_NE(e.find("names no variable: give 'Specific Energy', 'Plastic Strain'"),
            std::string::npos)
      << e;
  e = error("solid-density", solid(p("Density", "string", "DENSITY")));
  EXPECT_NE(e.find("Shrike/Parts/base/Initial State Fields: unknown parameter 'Density'. Valid "
                   "names here: 'Specific Energy', 'Plastic Strain', 'Step'"),
            std::string::npos)
      << e;
}

// Exodus meshes as other tools (Cubit, SEACAS) write them (issue 19 §2): block ids that are not
// 1, 2, 3; node and element ids with gaps; attributes without names (a SPHERE block's radius and
// volume, a SHELL4 block's thickness); node sets and side sets. The run reads them and its
// results keep the input's numbering, so that a user selects the same blocks and sets in
// ParaView as in the pre-processor.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/Simulation.hpp"
#include "core/io/Exodus.hpp"
#include "core/meshgen/Generators.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

constexpr double kVolume = 0.9;      // the SPHERE block's volume attribute (mm^3), not 1 mm cubed
constexpr double kThickness = 0.25;  // the SHELL4 block's thickness attribute (mm)

// A hex8 brick (block 10), a shell skin above it (block 20) and a box of particles above that
// (block 30), numbered as a pre-processor might: node ids 1000 + 3k, element ids 500 + 2k,
// attributes without names. The brick's node sets and side sets come with it.
MeshData foreignMesh() {
  MeshData m = hexBox("brick", {0, 0, 0}, {4, 4, 2}, {2, 2, 1});
  m.append(shellPlate("skin", {0, 0, 3}, {4, 0, 0}, {0, 4, 0}, 2, 2));
  m.append(particleBox("balls", {0.5, 0.5, 5}, {3.5, 3.5, 6}, 1.0));
  const int ids[3] = {10, 20, 30};
  for (size_t b = 0; b < m.blocks.size(); ++b) m.blocks[b].id = ids[b];
  for (size_t i = 0; i < m.nodeIds.size(); ++i) m.nodeIds[i] = 1000 + 3 * (long long)i;
  long long e = 0;
  for (auto& b : m.blocks)
    for (auto& id : b.elementIds) id = 500 + 2 * e++;
  MeshBlock& skin = m.blocks[1];
  skin.attributeNames = {""};
  skin.attributes.assign(size_t(skin.numElements()), kThickness);
  MeshBlock& balls = m.blocks[2];
  EXPECT_EQ(balls.attributeNames, (std::vector<std::string>{"radius", "volume"}));
  balls.attributeNames = {"", ""};
  for (int k = 0; k < balls.numElements(); ++k) balls.attributes[size_t(2 * k + 1)] = kVolume;
  return m;
}

std::string input(const std::string& mesh, const std::string& shellExtra = "",
                  const std::string& sphExtra = "") {
  auto part = [](const std::string& name, const std::string& type, const std::string& block,
                 const std::string& extra) {
    return "<ParameterList name=\"" + name +
           "\"><Parameter name=\"Type\" type=\"string\" value=\"" + type +
           "\"/><Parameter name=\"Material\" type=\"string\" value=\"aluminium\"/>" +
           "<Parameter name=\"Block\" type=\"string\" value=\"" + block + "\"/>" + extra +
           "</ParameterList>";
  };
  return "<ParameterList name=\"Shrike\">"
         "<ParameterList name=\"Mesh\"><Parameter name=\"File\" type=\"string\" value=\"" +
         mesh +
         "\"/></ParameterList>"
         "<ParameterList name=\"Materials\"><ParameterList name=\"aluminium\">"
         "<Parameter name=\"Type\" type=\"string\" value=\"Elastic\"/>"
         "<Parameter name=\"Density\" type=\"double\" value=\"2.7e-6\"/>"
         "<Parameter name=\"Young's Modulus\" type=\"double\" value=\"70\"/>"
         "<Parameter name=\"Poisson's Ratio\" type=\"double\" value=\"0.3\"/>"
         "</ParameterList></ParameterList>"
         "<ParameterList name=\"Parts\">" +
         part("base", "Solid", "brick", "") + part("cover", "Shell", "skin", shellExtra) +
         part("shot", "SPH", "balls", sphExtra) +
         "</ParameterList>"
         "<ParameterList name=\"Time\"><Parameter name=\"End Time\" type=\"double\" "
         "value=\"0.002\"/></ParameterList>"
         "<ParameterList name=\"Output\"><Parameter name=\"Interval\" type=\"double\" "
         "value=\"0.001\"/></ParameterList>"
         "</ParameterList>";
}

// The message of the InputError that setting up `mesh` with the parts' extras gives ("" none).
std::string setupError(const std::string& tag, const MeshData& mesh,
                       const std::string& shellExtra = "", const std::string& sphExtra = "") {
  const ScratchDirectory dir("foreign-" + tag);
  writeScratchMesh(dir, "model.e", mesh);
  const std::string file =
      writeScratchFile(dir, "in.xml", input(std::string(dir) + "/model.e", shellExtra, sphExtra));
  return verification::setupError(file, dir);
}

const MeshBlock* blockWithId(const MeshData& m, int id) {
  for (const auto& b : m.blocks)
    if (b.id == id) return &b;
  return nullptr;
}

// The input element id of element k of the concatenated blocks.
long long elementId(const MeshData& m, int k) {
  for (const auto& b : m.blocks) {
    if (k < b.numElements()) return b.elementIds[size_t(k)];
    k -= b.numElements();
  }
  return -1;
}

}  // namespace

// The run reads the unnamed attributes by position (the volume 0.9 mm^3, the thickness 0.25 mm)
// and its results carry the input's block ids and names, node and element ids (each node at its
// input position), node sets and side sets (the same members, by id).
TEST(ForeignMesh, ResultsKeepTheInputNumbering) {
  const ScratchDirectory dir("foreign-numbering");
  const MeshData in = foreignMesh();
  writeScratchMesh(dir, "model.e", in);
  const std::string file = writeScratchFile(dir, "in.xml", input(std::string(dir) + "/model.e"));
  std::string results;
  {
    Simulation sim(file, quietRun(dir));
    sim.setup();
    Model& model = sim.model();
    // The attributes taken: the particles' mass is density x the volume attribute, the shells'
    // thickness is the thickness attribute.
    {
      auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), model.particles.m);
      std::vector<double> s = {0, 0};
      for (int i = 0; i < model.particles.numOwned; ++i) s[0] += m(i), s[1] += 1;
      model.sumAll(s);
      EXPECT_EQ(s[1], double(in.blocks[2].numElements()));
      EXPECT_NEAR(s[0], 2.7e-6 * kVolume * s[1], 1e-15 * s[0]);
      bool found = false;
      for (const auto& E : model.elements)
        if (E.name == "skin") {
          found = true;
          EXPECT_EQ(E.thickness, kThickness);
        }
      EXPECT_TRUE(found);
    }
    sim.run();
    results = sim.resultsFile();
  }
  Comm::world().barrier();
  const MeshData out = readExodus(results);
  ASSERT_EQ(out.blocks.size(), 3u);
  std::map<long long, std::array<double, 3>> at;  // input node id -> position
  for (int i = 0; i < in.numNodes(); ++i)
    at[in.nodeIds[size_t(i)]] = {in.x[size_t(i)], in.y[size_t(i)], in.z[size_t(i)]};
  for (const auto& b : in.blocks) {
    const MeshBlock* o = blockWithId(out, b.id);
    ASSERT_NE(o, nullptr) << "block id " << b.id << " is not in the results";
    EXPECT_EQ(o->name, b.name);
    EXPECT_EQ(o->type, b.type);
    EXPECT_EQ(o->elementIds, b.elementIds) << b.name;
    // The element's nodes, by id, as in the input.
    const int npe = nodesPerElement(b.type);
    ASSERT_EQ(o->connectivity.size(), b.connectivity.size());
    for (size_t k = 0; k < b.connectivity.size(); ++k)
      EXPECT_EQ(out.nodeIds[size_t(o->connectivity[k])], in.nodeIds[size_t(b.connectivity[k])])
          << b.name << " element " << k / size_t(npe) << " node " << k % size_t(npe);
  }
  ASSERT_EQ(out.nodeIds.size(), in.nodeIds.size());
  for (int i = 0; i < out.numNodes(); ++i) {
    const auto it = at.find(out.nodeIds[size_t(i)]);
    ASSERT_NE(it, at.end()) << "node id " << out.nodeIds[size_t(i)] << " is not an input node";
    EXPECT_EQ(out.x[size_t(i)], it->second[0]);
    EXPECT_EQ(out.y[size_t(i)], it->second[1]);
    EXPECT_EQ(out.z[size_t(i)], it->second[2]);
  }
  auto nodeIdSet = [](const MeshData& m, const NodeSetData& s) {
    std::set<long long> ids;
    for (int n : s.nodes) ids.insert(m.nodeIds[size_t(n)]);
    return ids;
  };
  auto sideSet = [](const MeshData& m, const SideSetData& s) {
    std::set<std::pair<long long, int>> sides;
    for (size_t k = 0; k < s.elements.size(); ++k)
      sides.emplace(elementId(m, s.elements[k]), s.sides[k]);
    return sides;
  };
  ASSERT_FALSE(in.nodeSets.empty());
  ASSERT_FALSE(in.sideSets.empty());
  ASSERT_EQ(out.nodeSets.size(), in.nodeSets.size());
  for (size_t k = 0; k < in.nodeSets.size(); ++k) {
    EXPECT_EQ(out.nodeSets[k].id, in.nodeSets[k].id);
    EXPECT_EQ(out.nodeSets[k].name, in.nodeSets[k].name);
    EXPECT_EQ(nodeIdSet(out, out.nodeSets[k]), nodeIdSet(in, in.nodeSets[k]))
        << in.nodeSets[k].name;
  }
  ASSERT_EQ(out.sideSets.size(), in.sideSets.size());
  for (size_t k = 0; k < in.sideSets.size(); ++k) {
    EXPECT_EQ(out.sideSets[k].id, in.sideSets[k].id);
    EXPECT_EQ(out.sideSets[k].name, in.sideSets[k].name);
    EXPECT_EQ(sideSet(out, out.sideSets[k]), sideSet(in, in.sideSets[k])) << in.sideSets[k].name;
  }
}

// An SPH part on an empty SPHERE block is told the block is empty (not its element type).
TEST(ForeignMesh, EmptySphereBlockIsReportedEmpty) {
  MeshData m = foreignMesh();
  MeshBlock& balls = m.blocks[2];
  balls.connectivity.clear(), balls.attributes.clear(), balls.elementIds.clear();
  const std::string e = setupError("empty", m);
  EXPECT_NE(e.find("Shrike/Parts/shot: block 'balls' (id 30) is empty"), std::string::npos) << e;
  EXPECT_EQ(e.find("HEX8"), std::string::npos) << e;
}

// One unnamed SPHERE attribute is the radius by position: no volume, so 'Spacing' is asked for.
TEST(ForeignMesh, OneUnnamedSphereAttributeIsTheRadius) {
  MeshData m = foreignMesh();
  MeshBlock& balls = m.blocks[2];
  std::vector<double> r;
  for (int k = 0; k < balls.numElements(); ++k) r.push_back(balls.attributes[size_t(2 * k)]);
  balls.attributeNames = {""}, balls.attributes = r;
  const std::string e = setupError("radius-only", m);
  EXPECT_NE(e.find("one unnamed attribute, which by position is the radius"), std::string::npos)
      << e;
  EXPECT_NE(e.find("give 'Spacing'"), std::string::npos) << e;
}

// Shell thickness from the file: a varying, a zero or a missing thickness attribute is refused,
// naming the block (and the element); 'Thickness' in the input takes precedence.
TEST(ForeignMesh, BadShellThicknessAttributesAreRefused) {
  {
    MeshData m = foreignMesh();
    m.blocks[1].attributes[1] = 0.3;
    const std::string e = setupError("thickness-varies", m);
    EXPECT_NE(e.find("the thickness attribute of SHELL4 block 'skin' (id 20) varies from 0.25 to "
                     "0.3 mm"),
              std::string::npos)
        << e;
    EXPECT_EQ(setupError("thickness-given", m,
                         "<Parameter name=\"Thickness\" type=\"double\" value=\"0.5\"/>"),
              "");
  }
  {
    MeshData m = foreignMesh();
    m.blocks[1].attributes[2] = 0;
    const std::string e = setupError("thickness-zero", m);
    EXPECT_NE(e.find("element " + std::to_string(m.blocks[1].elementIds[2]) +
                     " of SHELL4 block 'skin' (id 20) has the thickness 0"),
              std::string::npos)
        << e;
  }
  {
    MeshData m = foreignMesh();
    m.blocks[1].attributes[0] = -0.25;
    const std::string e = setupError("thickness-negative", m);
    EXPECT_NE(e.find("has the thickness -0.25"), std::string::npos) << e;
  }
  {
    MeshData m = foreignMesh();
    m.blocks[1].attributeNames.clear(), m.blocks[1].attributes.clear();
    const std::string e = setupError("thickness-missing", m);
    EXPECT_NE(e.find("no 'Thickness' given and SHELL4 block 'skin' (id 20) has no attributes: "
                     "give 'Thickness' (mm)"),
              std::string::npos)
        << e;
  }
}

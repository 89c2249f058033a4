// Contact surfaces from Exodus side sets and node sets (theory.md §5.1, §5.4): a contact
// restricted to a side set that covers the touched faces gives the whole part's result, faces
// left out of the side set are not felt, and bad sets are reported naming the file, the
// parameter and the choices.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/Simulation.hpp"
#include "core/meshgen/Generators.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

const char* kMaterials = R"XML(
  <ParameterList name="Materials">
    <ParameterList name="aluminium">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="2.7e-6"/>
      <Parameter name="Young's Modulus" type="double" value="70"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
    <ParameterList name="steel">
      <Parameter name="Type" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="7.85e-6"/>
      <Parameter name="Young's Modulus" type="double" value="210"/>
      <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>)XML";

std::string strings(const std::string& name, const std::string& value) {
  return "<Parameter name=\"" + name + "\" type=\"Array(string)\" value=\"{" + value + "}\"/>";
}

// The input: the mesh file, the materials, `parts`, one contact 'impact' of `type` with the
// parameters `contact`, End Time `end`.
std::string input(const std::string& mesh, const std::string& parts, const std::string& type,
                  const std::string& contact, double end) {
  return R"XML(<ParameterList name="Shrike">
  <ParameterList name="Mesh"><Parameter name="File" type="string" value=")XML" +
         mesh + "\"/></ParameterList>" + kMaterials + "\n  <ParameterList name=\"Parts\">" + parts +
         R"XML(</ParameterList>
  <ParameterList name="Contacts"><ParameterList name="impact">
    <Parameter name="Type" type="string" value=")XML" +
         type + "\"/>\n    " + contact + R"XML(
  </ParameterList></ParameterList>
  <ParameterList name="Time"><Parameter name="End Time" type="double" value=")XML" +
         std::to_string(end) + R"XML("/></ParameterList>
  <ParameterList name="Output"><Parameter name="Interval" type="double" value="0.01"/></ParameterList>
</ParameterList>
)XML";
}

// An SPH sphere of radius 5 mm (1 mm spacing) at 20 m/s down onto the plate's top z = 0.
std::string sphere(double x) {
  return R"XML(
    <ParameterList name="sphere">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Sphere"/>
      <Parameter name="Center" type="Array(double)" value="{)XML" +
         std::to_string(x) + R"XML(, 0, 5.1}"/>
      <Parameter name="Radius" type="double" value="5"/>
      <Parameter name="Spacing" type="double" value="1"/>
      <Parameter name="Initial Velocity" type="Array(double)" value="{0, 0, -20}"/>
    </ParameterList>)XML";
}

std::string solid(const std::string& name, const std::string& material,
                  const std::string& velocity = "0") {
  return "\n    <ParameterList name=\"" + name +
         "\">\n      <Parameter name=\"Type\" type=\"string\" value=\"Solid\"/>\n      <Parameter "
         "name=\"Material\" type=\"string\" value=\"" +
         material + "\"/>\n      <Parameter name=\"Block\" type=\"string\" value=\"" + name +
         "\"/>\n      <Parameter name=\"Initial Velocity\" type=\"Array(double)\" value=\"{0, 0, "
         "-" +
         velocity + "}\"/>\n    </ParameterList>";
}

// The 30 x 30 x 4 mm steel plate of VERIFICATION.md case 10 (10 x 10 x 2 hex8), top at z = 0,
// with hexBox's side sets (plate_zmax: the top) and `extra` side sets.
MeshData plateMesh(const std::vector<SideSetData>& extra = {}) {
  MeshData m = hexBox("plate", {-15, -15, -4}, {15, 15, 0}, {10, 10, 2});
  int id = 100;
  for (auto s : extra) {
    s.id = id++;
    m.sideSets.push_back(s);
  }
  return m;
}

// The top faces of plateMesh's elements with centre x < 0 (the plate's west half).
SideSetData westTop() {
  SideSetData s;
  s.name = "west_top";
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 5; ++i) s.elements.push_back((1 * 10 + j) * 10 + i), s.sides.push_back(6);
  return s;
}

struct History {
  std::vector<double> force, energy, total;
  double maxActive = 0, peakForce = 0, finalVz = 0, lowest = 1e300;
};

// Runs `xml` to its end, recording the interface's force (z), contact energy and total energy
// each step, and at the end the sphere's (or the FE part `fePart`'s) mean vertical velocity.
History run(const std::string& dir, const std::string& name, const std::string& xml,
            const std::string& fePart = "") {
  Simulation sim(writeScratchFile(dir, name, xml), quietRun(dir + "/" + name + ".out"));
  sim.setup();
  Model& model = sim.model();
  const double end = model.input.sublist("Time").real("End Time");
  History h;
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    const GlobalSums s = sim.sums();
    h.force.push_back(historyColumn(s, "contact_impact_force_z"));
    h.energy.push_back(historyColumn(s, "contact_impact_energy"));
    h.total.push_back(s.total());
    h.maxActive = std::max(h.maxActive, historyColumn(s, "contact_impact_active"));
    h.peakForce = std::max(h.peakForce, std::fabs(h.force.back()));
  }
  std::vector<double> v = {0, 0, -1e300};  // momentum z, mass, minus the lowest particle z
  if (fePart.empty()) {
    const auto& P = model.particles;
    auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), P.vs);
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
    for (int i = 0; i < P.numOwned; ++i)
      v[0] += m(i) * vs(i, 2), v[1] += m(i), v[2] = std::max(v[2], -x(i, 2));
  } else {
    const auto& N = model.nodes;
    const int fe = model.partId(fePart);
    auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), N.vs);
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), N.m);
    auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
    auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), N.part);
    for (int i = 0; i < N.count; ++i)
      if (counted(i) && part(i) == fe) v[0] += m(i) * vs(i, 2), v[1] += m(i);
  }
  std::vector<double> sums = {v[0], v[1]}, mx = {v[2]};
  Comm::world().sumAll(sums);
  Comm::world().maxAll(mx);
  h.finalVz = sums[0] / sums[1];
  h.lowest = -mx[0];
  return h;
}

// The largest difference of two histories, relative to `scale`.
double worst(const std::vector<double>& a, const std::vector<double>& b, double scale) {
  EXPECT_EQ(a.size(), b.size());
  double w = 0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) w = std::max(w, std::fabs(a[k] - b[k]));
  return w / scale;
}

// The message of the InputError that setting up `xml` gives ("" when none).
std::string setupError(const std::string& dir, const std::string& name, const std::string& xml) {
  try {
    Simulation sim(writeScratchFile(dir, name, xml), quietRun(dir + "/" + name + ".out"));
    sim.setup();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// VERIFICATION.md case 10's sphere on the free elastic plate, with the plate's top as a side
// set instead of the whole part: the same faces are touched, so the same forces (to round-off:
// here the same bits, the candidates being the same faces in the same order).
TEST(ContactSurfaces, SideSetOfTheTouchedFacesGivesTheWholePartResult) {
  const ScratchDirectory dir("contact-sideset");
  writeScratchMesh(dir, "plate.e", plateMesh());
  const std::string mesh = std::string(dir) + "/plate.e";
  const std::string parts = sphere(0) + solid("plate", "steel");
  const History whole =
      run(dir, "whole.xml",
          input(mesh, parts, "Particles to Surface",
                strings("Slave Parts", "sphere") + strings("Master Parts", "plate"), 0.03));
  const History top = run(
      dir, "top.xml",
      input(mesh, parts, "Particles to Surface",
            strings("Slave Parts", "sphere") + strings("Master Side Sets", "plate_zmax"), 0.03));
  const double dF = worst(whole.force, top.force, whole.peakForce);
  const double dE = worst(whole.total, top.total, std::fabs(whole.total.front()));
  if (Comm::world().root())
    std::printf(
        "[ ContactSurfaces ] sphere on plate, whole part vs side set plate_zmax: up to %.0f "
        "contacts, peak force %.4g kN, largest force difference %.1e of the peak, total "
        "energy %.1e\n",
        whole.maxActive, whole.peakForce, dF, dE);
  EXPECT_GT(whole.maxActive, 0) << "the sphere never touched the plate";
  EXPECT_EQ(whole.maxActive, top.maxActive);
  EXPECT_LT(dF, 1e-12);
  EXPECT_LT(dE, 1e-12);
  EXPECT_LT(worst(whole.energy, top.energy, std::fabs(whole.total.front())), 1e-12);
}

// The sphere over the plate's east half with only the west half's top faces as masters: no
// contact, the particles go into the plate at their initial speed; with the whole top (the
// control) the same sphere is stopped.
TEST(ContactSurfaces, ParticlesDoNotFeelFacesOutsideTheSideSet) {
  const ScratchDirectory dir("contact-sideset-west");
  writeScratchMesh(dir, "plate.e", plateMesh({westTop()}));
  const std::string mesh = std::string(dir) + "/plate.e";
  const std::string parts = sphere(7.5) + solid("plate", "steel");
  const History west =
      run(dir, "west.xml",
          input(mesh, parts, "Particles to Surface",
                strings("Slave Parts", "sphere") + strings("Master Side Sets", "west_top"), 0.05));
  const History top = run(
      dir, "top.xml",
      input(mesh, parts, "Particles to Surface",
            strings("Slave Parts", "sphere") + strings("Master Side Sets", "plate_zmax"), 0.05));
  if (Comm::world().root())
    std::printf(
        "[ ContactSurfaces ] sphere over the east half: west half only: %.0f contacts, "
        "sphere vz %.6f mm/ms, lowest particle z = %.3f mm; whole top: %.0f contacts, vz %.3f, "
        "lowest %.3f\n",
        west.maxActive, west.finalVz, west.lowest, top.maxActive, top.finalVz, top.lowest);
  EXPECT_EQ(west.maxActive, 0) << "a particle felt a face outside the side set";
  EXPECT_NEAR(west.finalVz, -20.0, 1e-9) << "the sphere was slowed without a contact";
  EXPECT_LT(west.lowest, -0.3) << "the sphere did not go into the plate";
  EXPECT_GT(top.maxActive, 0);
  EXPECT_GT(top.finalVz, -0.9 * 20.0) << "the control sphere was not slowed";
  EXPECT_GT(top.lowest, -0.5);
}

// FE-FE contact of a hex8 block onto the plate (Nodes to Surface, one pass): the slaves as the
// block's part, as its bottom side set and as its bottom node set, the masters as the plate's
// top side set: the same forces and energy to round-off (the slave nodes that touch are the
// same; only the order of the sums on the shared nodes differs).
TEST(ContactSurfaces, NodesToSurfaceFromSideSetsAndNodeSets) {
  const ScratchDirectory dir("contact-sideset-nodes");
  MeshData m = hexBox("block", {-4.7, -4.8, 0.5}, {5.3, 5.2, 6.5}, {5, 5, 3});
  m.append(hexBox("plate", {-15, -15, -4}, {15, 15, 0}, {15, 15, 2}));
  writeScratchMesh(dir, "fe.e", m);
  const std::string mesh = std::string(dir) + "/fe.e";
  const std::string parts = solid("block", "aluminium", "20") + solid("plate", "steel");
  const std::string penalty =
      "<Parameter name=\"Penalty Scale\" type=\"double\" value=\"0.02\"/>"
      "<Parameter name=\"Soft Scale\" type=\"double\" value=\"0.02\"/>";
  auto go = [&](const std::string& name, const std::string& c) {
    return run(dir, name, input(mesh, parts, "Nodes to Surface", c + penalty, 0.05), "block");
  };
  const History parts_ =
      go("parts.xml", strings("Slave Parts", "block") + strings("Master Parts", "plate"));
  const History sides = go("sides.xml", strings("Slave Side Sets", "block_zmin") +
                                            strings("Master Side Sets", "plate_zmax"));
  const History nodes = go("nodes.xml", strings("Slave Node Sets", "block_zmin") +
                                            strings("Master Side Sets", "plate_zmax"));
  const double e0 = std::fabs(parts_.total.front());
  const double dS = worst(parts_.force, sides.force, parts_.peakForce);
  const double dN = worst(parts_.force, nodes.force, parts_.peakForce);
  if (Comm::world().root())
    std::printf(
        "[ ContactSurfaces ] block on plate (Nodes to Surface): up to %.0f contacts, peak "
        "force %.4g kN, block vz at the end %.3f mm/ms; force vs the parts' contact: side "
        "sets %.1e, node set %.1e of the peak\n",
        parts_.maxActive, parts_.peakForce, parts_.finalVz, dS, dN);
  EXPECT_GT(parts_.maxActive, 0) << "the block never touched the plate";
  EXPECT_GT(parts_.finalVz, -0.9 * 20.0) << "the block was not slowed";
  EXPECT_LT(dS, 1e-9);
  EXPECT_LT(dN, 1e-9);
  EXPECT_LT(worst(parts_.total, sides.total, e0), 1e-9);
  EXPECT_LT(worst(parts_.total, nodes.total, e0), 1e-9);
  EXPECT_LT(worst(parts_.energy, sides.energy, e0), 1e-9);
}

// Side sets that are not contact surfaces: an interior face, a face of an SPH block, a shell
// edge, a name the mesh does not have; a node set with an interior node.
TEST(ContactSurfaces, BadSetsAreReported) {
  const ScratchDirectory dir("contact-sideset-bad");
  SideSetData interior;  // the top of a bottom-layer element: between two elements
  interior.name = "inside", interior.elements = {0}, interior.sides = {6};
  MeshData m = plateMesh({interior});
  MeshData ball = particleBox("ball", {-2, -2, 1}, {2, 2, 5}, 1);
  SideSetData onBall;
  onBall.id = 1, onBall.name = "ball_side", onBall.elements = {0}, onBall.sides = {1};
  ball.sideSets.push_back(onBall);
  m.append(ball);
  MeshData skin = shellPlate("skin", {-15, -15, 10}, {30, 0, 0}, {0, 30, 0}, 3, 3);
  SideSetData edge;
  edge.id = 1, edge.name = "skin_edge", edge.elements = {0}, edge.sides = {3};
  skin.sideSets.push_back(edge);
  NodeSetData all;  // every plate node (the middle layer is inside)
  m.append(skin);
  all.id = 50, all.name = "plate_all";
  for (int n = 0; n < 11 * 11 * 3; ++n) all.nodes.push_back(n);
  m.nodeSets.push_back(all);
  writeScratchMesh(dir, "bad.e", m);
  const std::string mesh = std::string(dir) + "/bad.e";
  const std::string parts = solid("plate", "steel") + R"XML(
    <ParameterList name="ball">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Block" type="string" value="ball"/>
    </ParameterList>
    <ParameterList name="skin">
      <Parameter name="Type" type="string" value="Shell"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Block" type="string" value="skin"/>
      <Parameter name="Thickness" type="double" value="1"/>
    </ParameterList>)XML";
  auto particles = [&](const std::string& name, const std::string& set) {
    return setupError(
        dir, name,
        input(mesh, parts, "Particles to Surface",
              strings("Slave Parts", "ball") + strings("Master Side Sets", set), 0.01));
  };
  const std::string where = "Shrike/Contacts/impact: 'Master Side Sets': ";
  std::string e = particles("interior.xml", "inside");
  EXPECT_NE(e.find("interior.xml: " + where +
                   "side set 'inside' (id 100) holds element 1 side 6 of block "
                   "'plate', which is not an exterior face of the block"),
            std::string::npos)
      << e;
  e = particles("sph.xml", "ball_side");
  EXPECT_NE(e.find(where + "side set 'ball_side'"), std::string::npos) << e;
  EXPECT_NE(e.find("of block 'ball', which is not the block of an FE part"), std::string::npos)
      << e;
  e = particles("edge.xml", "skin_edge");
  EXPECT_NE(e.find(where + "side set 'skin_edge'"), std::string::npos) << e;
  EXPECT_NE(e.find("an edge of a shell"), std::string::npos) << e;
  e = particles("unknown.xml", "plate_zmx");
  EXPECT_NE(
      e.find("unknown.xml: Shrike/Contacts/impact: parameter 'Master Side Sets' names 'plate_zmx', "
             "which is not a side set of the mesh (by name or id). Did you mean 'plate_zmax'?"),
      std::string::npos)
      << e;
  EXPECT_NE(e.find("'plate_surface' (id 1)"), std::string::npos) << e;
  EXPECT_NE(e.find("'skin_edge' (id "), std::string::npos) << e;
  e = setupError(
      dir, "nodes.xml",
      input(mesh, parts, "Nodes to Surface",
            strings("Slave Node Sets", "plate_all") + strings("Master Parts", "skin"), 0.01));
  EXPECT_NE(
      e.find("nodes.xml: Shrike/Contacts/impact: 'Slave Node Sets': node set 'plate_all' (id 50) "
             "holds node 134, which is not a node of an exterior face"),
      std::string::npos)
      << e;
  e = setupError(
      dir, "ok.xml",
      input(mesh, parts, "Particles to Surface",
            strings("Slave Parts", "ball") + strings("Master Side Sets", "7,plate_zmax"), 0.01));
  EXPECT_EQ(e, "") << "side set id 7 (plate_zmax, named twice) is a valid surface";
}

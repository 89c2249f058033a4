// Initial conditions from fields (issue 19 §3): a part's 'Initial Velocity Field' (radial,
// linear, rotation, or nodal variables of the mesh file) read back from the first frame of the
// results, where every node and particle must carry the field's velocity at its position.
#include <gtest/gtest.h>

#include <exodusII.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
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

using V3 = std::array<double, 3>;

// The reference positions, ids and velocities of every node of the results' first frame.
struct Frame {
  std::vector<V3> x, v;
  std::vector<long long> ids;
};

Frame firstFrame(const std::string& file) {
  Frame f;
  int cpu = 8, io = 0;
  float version = 0;
  const int id = ex_open(file.c_str(), EX_READ, &cpu, &io, &version);
  EXPECT_GE(id, 0) << file;
  if (id < 0) return f;
  const int n = int(ex_inquire_int(id, EX_INQ_NODES));
  std::vector<double> x(static_cast<size_t>(n)), y(static_cast<size_t>(n)),
      z(static_cast<size_t>(n));
  EXPECT_EQ(ex_get_coord(id, x.data(), y.data(), z.data()), 0);
  std::vector<int> ids(static_cast<size_t>(n));
  EXPECT_EQ(ex_get_id_map(id, EX_NODE_MAP, ids.data()), 0);
  int nv = 0;
  EXPECT_EQ(ex_get_variable_param(id, EX_NODAL, &nv), 0);
  std::vector<std::vector<char>> buf(static_cast<size_t>(nv),
                                     std::vector<char>(MAX_NAME_LENGTH + 1, '\0'));
  std::vector<char*> p;
  for (auto& b : buf) p.push_back(b.data());
  if (nv > 0) {
    EXPECT_EQ(ex_get_variable_names(id, EX_NODAL, nv, p.data()), 0);
  }
  std::vector<std::vector<double>> vel(3, std::vector<double>(static_cast<size_t>(n)));
  const char* want[3] = {"VELX", "VELY", "VELZ"};
  for (int d = 0; d < 3; ++d) {
    int k = -1;
    for (int j = 0; j < nv; ++j)
      if (std::string(p[size_t(j)]) == want[d]) k = j;
    EXPECT_GE(k, 0) << want[d];
    if (k >= 0) {
      EXPECT_EQ(ex_get_var(id, 1, EX_NODAL, k + 1, 1, n, vel[size_t(d)].data()), 0);
    }
  }
  ex_close(id);
  for (int i = 0; i < n; ++i) {
    f.x.push_back({x[size_t(i)], y[size_t(i)], z[size_t(i)]});
    f.v.push_back({vel[0][size_t(i)], vel[1][size_t(i)], vel[2][size_t(i)]});
    f.ids.push_back(ids[size_t(i)]);
  }
  return f;
}

std::string p(const std::string& name, const std::string& type, const std::string& value) {
  return "<Parameter name=\"" + name + "\" type=\"" + type + "\" value=\"" + value + "\"/>";
}
std::string list(const std::string& name, const std::string& body) {
  return "<ParameterList name=\"" + name + "\">" + body + "</ParameterList>";
}
std::string field(const std::string& body) {
  return list("Initial Velocity Field", body);
}

std::string input(const std::string& parts, const std::string& mesh = "") {
  return list("Shrike",
              (mesh.empty() ? "" : list("Mesh", p("File", "string", mesh))) +
                  list("Materials", list("aluminium", p("Type", "string", "Elastic") +
                                                          p("Density", "double", "2.7e-6") +
                                                          p("Young's Modulus", "double", "70") +
                                                          p("Poisson's Ratio", "double", "0.3"))) +
                  list("Parts", parts) + list("Time", p("End Time", "double", "1e-5")) +
                  list("Output", p("Interval", "double", "1e-5")));
}

// Runs `text` in dir and returns the first frame of its results; `afterSetup` sees the model
// before the first step.
Frame run(const std::string& dir, const std::string& text,
          const std::function<void(Model&)>& afterSetup = {}) {
  const std::string file = writeScratchFile(dir, "in.xml", text);
  std::string results;
  {
    Simulation sim(file, quietRun(dir));
    sim.setup();
    if (afterSetup) afterSetup(sim.model());
    sim.run();
    results = sim.resultsFile();
  }
  Comm::world().barrier();
  return firstFrame(results);
}

std::string errorOf(const std::string& dir, const std::string& text) {
  return verification::setupError(writeScratchFile(dir, "in.xml", text), dir);
}

double worst(const Frame& f, const std::function<V3(const V3&, long long)>& expected) {
  double w = 0;
  for (size_t i = 0; i < f.x.size(); ++i) {
    const V3 e = expected(f.x[i], f.ids[i]);
    for (int d = 0; d < 3; ++d) w = std::max(w, std::fabs(f.v[i][size_t(d)] - e[size_t(d)]));
  }
  return w;
}

}  // namespace

// A radial inflow on a generated SPH sphere: every particle moves at 5 m/s towards the centre
// (plus the part's uniform 'Initial Velocity' of 1 m/s along z), read back from the first frame.
TEST(InitialVelocity, RadialInflowOnParticles) {
  const ScratchDirectory dir("initial-velocity-radial");
  const V3 c = {0.3, -0.2, 0.1};
  const std::string sphere = list(
      "ball",
      p("Type", "string", "SPH") + p("Material", "string", "aluminium") +
          p("Generate", "string", "Sphere") + p("Center", "Array(double)", "{0, 0, 0}") +
          p("Radius", "double", "3") + p("Spacing", "double", "1") +
          p("Initial Velocity", "Array(double)", "{0, 0, 1}") +
          field(p("Type", "string", "Radial") + p("Center", "Array(double)", "{0.3, -0.2, 0.1}") +
                p("Speed", "double", "-5")));
  const Frame f = run(dir, input(sphere));
  ASSERT_GT(f.x.size(), 50u);
  const double w = worst(f, [&](const V3& x, long long) {
    const V3 r = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
    const double l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    return V3{-5 * r[0] / l, -5 * r[1] / l, 1 - 5 * r[2] / l};
  });
  if (Comm::world().root())
    std::printf("[ InitialVelocity ] radial inflow on %zu particles: largest error %.2e mm/ms\n",
                f.x.size(), w);
  EXPECT_LT(w, 1e-12);
}

// A linear field on a generated hex8 box and a rotation on a shell plate (both added to the
// parts' uniform velocity); the shells' nodes turn with the rotation.
TEST(InitialVelocity, LinearAndRotationOnElements) {
  const ScratchDirectory dir("initial-velocity-fe");
  const std::string box = list(
      "box", p("Type", "string", "Solid") + p("Material", "string", "aluminium") +
                 p("Generate", "string", "Box") + p("Lower Corner", "Array(double)", "{0, 0, 0}") +
                 p("Upper Corner", "Array(double)", "{4, 2, 2}") +
                 p("Cells", "Array(double)", "{4, 2, 2}") +
                 field(p("Type", "string", "Linear") + p("Center", "Array(double)", "{1, 1, 1}") +
                       p("Gradient X", "Array(double)", "{0.5, 0, 0}") +
                       p("Gradient Y", "Array(double)", "{0, -0.25, 2}") +
                       p("Gradient Z", "Array(double)", "{0, 0, 0.125}")));
  const std::string plate = list(
      "skin",
      p("Type", "string", "Shell") + p("Material", "string", "aluminium") +
          p("Thickness", "double", "0.5") + p("Generate", "string", "Plate") +
          p("Origin", "Array(double)", "{0, 0, 5}") + p("Edge U", "Array(double)", "{4, 0, 0}") +
          p("Edge V", "Array(double)", "{0, 4, 0}") + p("Cells U", "int", "4") +
          p("Cells V", "int", "4") + p("Initial Velocity", "Array(double)", "{2, 0, 0}") +
          field(p("Type", "string", "Rotation") + p("Center", "Array(double)", "{2, 2, 5}") +
                p("Angular Velocity", "Array(double)", "{0, 0, 3}")));
  // The shell nodes' angular velocity: the rotation's omega (the hex8 nodes have none).
  double spinError = 0;
  int shellNodes = 0;
  const Frame f = run(dir, input(box + plate), [&](Model& model) {
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
    auto w = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.w);
    for (int i = 0; i < model.nodes.count; ++i) {
      if (x(i, 2) < 4) continue;
      ++shellNodes;
      spinError =
          std::max({spinError, std::fabs(w(i, 0)), std::fabs(w(i, 1)), std::fabs(w(i, 2) - 3)});
    }
  });
  EXPECT_GT(shellNodes, 0);
  EXPECT_LT(spinError, 1e-15);
  ASSERT_EQ(f.x.size(), size_t(5 * 3 * 3 + 5 * 5));
  const double w = worst(f, [](const V3& x, long long) {
    if (x[2] > 4) return V3{2 - 3 * (x[1] - 2), 3 * (x[0] - 2), 0};  // the plate at z = 5
    const V3 r = {x[0] - 1, x[1] - 1, x[2] - 1};
    return V3{0.5 * r[0], -0.25 * r[1] + 2 * r[2], 0.125 * r[2]};
  });
  if (Comm::world().root())
    std::printf(
        "[ InitialVelocity ] linear field on %d hex8 nodes, rotation on %d shell nodes: "
        "largest error %.2e mm/ms\n",
        45, 25, w);
  EXPECT_LT(w, 1e-12);
}

// Nodal variables of the mesh file (as a pre-processor or an earlier run writes them), for a
// hex8 block and a SPHERE block, matched by node id in the results.
TEST(InitialVelocity, FromNodalVariablesOfTheMesh) {
  const ScratchDirectory dir("initial-velocity-variables");
  MeshData m = hexBox("brick", {0, 0, 0}, {2, 2, 1}, {2, 2, 1});
  m.append(particleBox("balls", {0.5, 0.5, 3}, {2.5, 2.5, 4}, 1.0));
  for (size_t i = 0; i < m.nodeIds.size(); ++i) m.nodeIds[i] = 100 + 7 * (long long)i;
  auto velocity = [](long long id) { return V3{0.01 * id, -0.5, 1e-3 * id * id}; };
  const std::string mesh = std::string(dir) + "/model.e";
  if (Comm::world().root()) {
    std::filesystem::create_directories(std::string(dir));
    ExodusLayout layout;
    layout.nodal = {"VX", "VY", "VZ", "OTHER"};
    ExodusWriter w(mesh, m, layout);
    std::vector<std::vector<double>> nodal(4, std::vector<double>(size_t(m.numNodes())));
    for (int step = 1; step <= 2; ++step) {
      for (int i = 0; i < m.numNodes(); ++i) {
        const V3 v = velocity(m.nodeIds[size_t(i)]);
        for (int d = 0; d < 3; ++d) nodal[size_t(d)][size_t(i)] = step == 2 ? v[size_t(d)] : -1.0;
        nodal[3][size_t(i)] = 0;
      }
      w.writeStep(0.1 * step, nodal, {}, {});
    }
  }
  Comm::world().barrier();
  const std::string vars =
      field(p("Type", "string", "Variables") + p("Variables", "Array(string)", "{VX, VY, VZ}") +
            p("Step", "int", "2"));
  const std::string parts =
      list("base", p("Type", "string", "Solid") + p("Material", "string", "aluminium") +
                       p("Block", "string", "brick") + vars) +
      list("shot", p("Type", "string", "SPH") + p("Material", "string", "aluminium") +
                       p("Block", "string", "balls") + vars);
  const Frame f = run(dir, input(parts, mesh));
  ASSERT_EQ(f.x.size(), size_t(m.numNodes()));
  const double w = worst(f, [&](const V3&, long long id) { return velocity(id); });
  if (Comm::world().root())
    std::printf(
        "[ InitialVelocity ] from nodal variables (step 2) on %zu nodes and particles: "
        "largest error %.2e mm/ms\n",
        f.x.size(), w);
  EXPECT_LT(w, 1e-15);

  // Bad input: a variable the file does not have (the error lists those it has), a step it
  // does not have, two names, a generated part.
  auto error = [&](const std::string& tag, const std::string& body) {
    return errorOf(
        std::string(dir) + "/" + tag,
        input(list("base", p("Type", "string", "Solid") + p("Material", "string", "aluminium") +
                               p("Block", "string", "brick") + field(body)),
              mesh));
  };
  std::string e = error(
      "name", p("Type", "string", "Variables") + p("Variables", "Array(string)", "{VX, VY, VW}"));
  EXPECT_NE(e.find("Shrike/Parts/base/Initial Velocity Field: Exodus file '" + mesh +
                   "': has no nodal variable 'VW'. Did you mean 'VX'?"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("Nodal variables: 'VX', 'VY', 'VZ', 'OTHER'"), std::string::npos) << e;
  e = error("step", p("Type", "string", "Variables") +
                        p("Variables", "Array(string)", "{VX, VY, VZ}") + p("Step", "int", "3"));
  EXPECT_NE(e.find("time step 3 of nodal variable 'VX' does not exist: the file has 2 time "
                   "step(s) (1..2)"),
            std::string::npos)
      << e;
  e = error("count",
            p("Type", "string", "Variables") + p("Variables", "Array(string)", "{VX, VY}"));
  EXPECT_NE(e.find("parameter 'Variables' must name 3 nodal variables (v_x, v_y, v_z), it names 2"),
            std::string::npos)
      << e;
}

// Bad input: a parameter of another Type, a Type without its parameter, 'Variables' on a
// generated part, a field on a rigid part.
TEST(InitialVelocity, BadFieldsAreRefused) {
  const ScratchDirectory dir("initial-velocity-bad");
  auto box = [](const std::string& material, const std::string& body) {
    return list("box", p("Type", "string", "Solid") + p("Material", "string", material) +
                           p("Generate", "string", "Box") +
                           p("Lower Corner", "Array(double)", "{0, 0, 0}") +
                           p("Upper Corner", "Array(double)", "{1, 1, 1}") +
                           p("Cells", "Array(double)", "{1, 1, 1}") + field(body));
  };
  std::string e = errorOf(std::string(dir) + "/other",
                          input(box("aluminium", p("Type", "string", "Linear") +
                                                     p("Gradient X", "Array(double)", "{1, 0, 0}") +
                                                     p("Speed", "double", "2"))));
  EXPECT_NE(e.find("Shrike/Parts/box/Initial Velocity Field: parameter 'Speed' does not apply to "
                   "Type = 'Linear' (it is used by 'Radial')"),
            std::string::npos)
      << e;
  e = errorOf(std::string(dir) + "/missing",
              input(box("aluminium", p("Type", "string", "Radial"))));
  EXPECT_NE(e.find("Type = 'Radial' needs 'Speed' (mm/ms)"), std::string::npos) << e;
  e = errorOf(std::string(dir) + "/generated",
              input(box("aluminium", p("Type", "string", "Variables") +
                                         p("Variables", "Array(string)", "{A, B, C}"))));
  EXPECT_NE(e.find("the part must be read from a block of the mesh ('Block'), not generated"),
            std::string::npos)
      << e;
  const std::string rigid = list(
      "Shrike",
      list("Materials",
           list("steel", p("Type", "string", "Rigid") + p("Density", "double", "7.85e-6") +
                             p("Young's Modulus", "double", "210") +
                             p("Poisson's Ratio", "double", "0.3"))) +
          list("Parts", box("steel", p("Type", "string", "Rotation") +
                                         p("Angular Velocity", "Array(double)", "{0, 0, 1}"))) +
          list("Time", p("End Time", "double", "1e-5")));
  e = errorOf(std::string(dir) + "/rigid", rigid);
  EXPECT_NE(e.find("Shrike/Parts/box/Initial Velocity Field: a rigid part moves as one body"),
            std::string::npos)
      << e;
}

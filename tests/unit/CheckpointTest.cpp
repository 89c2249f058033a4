// Checkpoint and restart (docs/architecture.md, "Checkpoint and restart"): a run of N steps
// against N/2 steps, a checkpoint, and a restart for the other N/2, on the same number of ranks
// (the suite runs at 1 and 2 ranks), for an SPH case, an FE case with contact, FE-FE contact, a
// free rigid body, a run with forced re-balances and one with symmetry planes: bitwise equal
// (the particles go back to their ranks and indices, the halo and neighbour lists are rebuilt
// from the positions of the last rebuild); and the clear errors for a missing, damaged (also a
// flipped bit in the data) or foreign checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/comm/MpiExchange.hpp"
#include "core/Simulation.hpp"
#include "core/io/Checkpoint.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

std::string readText(const std::string& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The input with a step limit and a checkpoint every `every` steps (0: none).
std::string withSteps(std::string xml, int maxSteps, int every) {
  const std::string block =
      "  <ParameterList name=\"Checkpoint\">\n"
      "    <Parameter name=\"Interval Steps\" type=\"int\" value=\"" +
      std::to_string(every) + "\"/>\n  </ParameterList>\n";
  const std::string time = "<ParameterList name=\"Time\">";
  const size_t at = xml.find(time);
  EXPECT_NE(at, std::string::npos);
  xml.insert(at + time.size(), "\n    <Parameter name=\"Max Steps\" type=\"int\" value=\"" +
                                   std::to_string(maxSteps) + "\"/>");
  xml.insert(at, block);
  return xml;
}

// The state by global id, gathered on every rank: per particle x, v, rho, e, p, S; per FE node
// x, v, w; per element point p, S, e; and the global sums.
struct State {
  long long step = 0;
  double time = 0;
  std::map<std::string, std::map<long long, std::vector<double>>> items;
  std::vector<double> sums;
};

template <class V>
void addRows(std::map<long long, std::vector<double>>& out, const GidView& gid, const V& view,
             int n, int per = 1, const std::vector<char>* use = nullptr) {
  auto g = Kokkos::create_mirror_view_and_copy(HostSpace(), gid);
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), view);
  std::vector<long long> keys;
  std::vector<double> vals;
  const int nc = V::rank == 1 ? 1 : int(h.extent(1));
  for (int i = 0; i < n; ++i) {
    if (use && !(*use)[size_t(i)]) continue;
    for (int j = 0; j < per; ++j) {
      keys.push_back(g(i) * per + j);
      for (int c = 0; c < nc; ++c) {
        if constexpr (V::rank == 1)
          vals.push_back(h(i * per + j));
        else
          vals.push_back(h(i * per + j, c));
      }
    }
  }
  const auto allKeys = Comm::world().allGather(keys);
  const auto allVals = Comm::world().allGather(vals);
  for (size_t k = 0; k < allKeys.size(); ++k) {
    auto& row = out[allKeys[k]];
    row.insert(row.end(), allVals.begin() + long(k) * nc, allVals.begin() + long(k + 1) * nc);
  }
}

State capture(Simulation& sim) {
  State s;
  Model& m = sim.model();
  s.step = m.t.step, s.time = m.t.time;
  const auto& P = m.particles;
  for (auto* v : {&P.x, &P.v}) addRows(s.items["particle x, v"], P.gid, *v, P.numOwned);
  for (auto* v : {&P.rho, &P.e, &P.p})
    addRows(s.items["particle rho, e, p"], P.gid, *v, P.numOwned);
  addRows(s.items["particle S"], P.gid, P.S, P.numOwned);
  const auto& N = m.nodes;
  if (N.count > 0) {
    auto c = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
    std::vector<char> use(size_t(N.count));
    for (int i = 0; i < N.count; ++i) use[size_t(i)] = char(c(i));
    for (auto* v : {&N.x, &N.v, &N.w})
      addRows(s.items["node x, v, w"], N.gid, *v, N.count, 1, &use);
  }
  for (const auto& E : m.elements) {
    if (E.body >= 0) continue;
    const int per = E.pointsPerElement();
    addRows(s.items[E.name + " p, e"], E.gid, E.p, E.numElements(), per);
    addRows(s.items[E.name + " p, e"], E.gid, E.e, E.numElements(), per);
    addRows(s.items[E.name + " S"], E.gid, E.S, E.numElements(), per);
  }
  const GlobalSums g = sim.sums();
  s.sums = {g.kinetic, g.internal, g.hourglass, g.contact, g.external};
  for (const auto& [n, v] : g.extra) s.sums.push_back(v);
  return s;
}

// The largest difference of each group relative to the group's largest magnitude.
double compare(const State& a, const State& b, const std::string& what) {
  EXPECT_EQ(a.step, b.step) << what;
  EXPECT_EQ(a.time, b.time) << what;
  double worst = 0;
  for (const auto& [group, rows] : a.items) {
    auto it = b.items.find(group);
    if (it == b.items.end() || it->second.size() != rows.size()) {
      ADD_FAILURE() << what << ": " << group << " differ in count";
      continue;
    }
    double scale = 0, diff = 0;
    for (const auto& [k, r] : rows) {
      const auto& q = it->second.at(k);
      for (size_t c = 0; c < r.size(); ++c) {
        scale = std::max(scale, std::fabs(r[c]));
        diff = std::max(diff, std::fabs(r[c] - q[c]));
      }
    }
    const double rel = scale > 0 ? diff / scale : diff;
    if (Comm::world().root())
      std::printf("  %s, %s: largest difference %.3e of the largest magnitude\n", what.c_str(),
                  group.c_str(), rel);
    worst = std::max(worst, rel);
  }
  EXPECT_EQ(a.sums.size(), b.sums.size());
  double scale = 0, diff = 0;
  for (size_t k = 0; k < std::min(a.sums.size(), b.sums.size()); ++k)
    scale = std::max(scale, std::fabs(a.sums[k])),
    diff = std::max(diff, std::fabs(a.sums[k] - b.sums[k]));
  if (Comm::world().root())
    std::printf("  %s, energies and history sums: %.3e\n", what.c_str(),
                scale > 0 ? diff / scale : diff);
  return std::max(worst, scale > 0 ? diff / scale : diff);
}

size_t countLines(const std::string& file) {
  std::ifstream in(file);
  size_t n = 0;
  std::string l;
  while (std::getline(in, l)) ++n;
  return n;
}

// A check on the run that wrote the checkpoint (that it is in the state the test is about).
using HalfRunCheck = std::function<void(Simulation&)>;

// The input with every `from` replaced by `to` (each must occur).
std::string replaced(std::string text,
                     const std::vector<std::pair<std::string, std::string>>& edits) {
  for (const auto& [from, to] : edits) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

// N steps in one go against N/2 + checkpoint + restart + N/2; returns the largest difference.
double continuedAgainstUninterrupted(
    const std::string& input, int steps, const std::string& tag,
    const std::vector<std::pair<std::string, std::string>>& edits = {},
    const HalfRunCheck& check = {}) {
  const ScratchDirectory dir("checkpoint-" + tag);
  const std::string text = replaced(readText(inputFile(input)), edits);
  const std::string full = writeScratchFile(dir, "full.xml", withSteps(text, steps, 0));
  const std::string half = writeScratchFile(dir, "half.xml", withSteps(text, steps / 2, steps / 2));
  Simulation a(full, quietRun(dir));
  a.setup();
  a.run();
  const State A = capture(a);
  std::string ckpt;
  {
    Simulation b(half, quietRun(dir));
    b.setup();
    b.run();
    if (check) check(b);
    ckpt = checkpointName(b.checkpointDirectory(), "half", steps / 2);
  }
  EXPECT_TRUE(std::filesystem::exists(ckpt)) << ckpt;
  RunOptions o = quietRun(dir);
  o.restartFile = ckpt;
  Simulation c(half, o);
  c.setup();
  EXPECT_EQ(c.model().t.step, steps / 2);
  c.run();
  const State C = capture(c);
  EXPECT_EQ(C.step, steps);
  // The continued outputs have the uninterrupted run's rows and frames.
  Comm::world().barrier();
  EXPECT_EQ(countLines(c.historyFile()), countLines(a.historyFile()));
  return compare(A, C, tag);
}

}  // namespace

// theory.md §2 (SPH only): two blocks colliding.
TEST(Checkpoint, SphCollisionContinuesAsUninterrupted) {
  EXPECT_EQ(continuedAgainstUninterrupted("collision.xml", 240, "sph"), 0.0);
}

// An SPH sphere on a free elastic hex8 plate with penalty contact (VERIFICATION.md case 10):
// particles, nodes, element points, contact energy, hourglass energy; the checkpoint is taken
// while the sphere is in contact.
TEST(Checkpoint, ContactSphereContinuesAsUninterrupted) {
  EXPECT_EQ(continuedAgainstUninterrupted("contact_sphere.xml", 500, "contact"), 0.0);
}

// A free rigid body tumbling (its state: centre, momentum, angular momentum, rotation).
TEST(Checkpoint, RigidSpinContinuesAsUninterrupted) {
  EXPECT_EQ(continuedAgainstUninterrupted("rigid_spin.xml", 200, "rigid"), 0.0);
}

// FE-FE node-to-face contact (`Nodes to Surface`, symmetric): a hex8 block on a free hex8 plate
// (input/verification/contact_fe_block.xml with the block 0.05 mm above the plate instead of
// 0.5, so that it lands within the first steps). The checkpoint is taken while the block is in
// contact, so the per-slave force history of the contact energy is in it.
double sumNamed(Simulation& s, const std::string& name) {
  for (const auto& [n, v] : s.sums().extra)
    if (n == name) return v;
  ADD_FAILURE() << "no sum '" << name << "'";
  return 0;
}
const std::vector<std::pair<std::string, std::string>> kCloseBlock = {
    {"{-4.7, -4.8, 0.5}", "{-4.7, -4.8, 0.05}"}, {"{5.3, 5.2, 6.5}", "{5.3, 5.2, 6.05}"}};

TEST(Checkpoint, FeContactContinuesAsUninterrupted) {
  EXPECT_EQ(continuedAgainstUninterrupted(
                "contact_fe_block.xml", 120, "fe-contact", kCloseBlock,
                [](Simulation& b) {
                  EXPECT_GT(sumNamed(b, "contact_impact_active"), 0);
                  EXPECT_GT(std::fabs(sumNamed(b, "contact_impact_force_z")), 0);
                }),
            0.0);
}

// A run that re-balanced (forced, every 8th or 7th rebuild; a rebuild at every step) before the
// checkpoint at step 15 and again after it: the regions of the last re-partition and the
// rebuild count come back, so the continued run migrates and re-partitions as the uninterrupted
// one. Every 8th: the last re-partition is at the checkpoint's step itself (rebuilds 8, 16, 24
// at steps 7, 15, 23); every 7th: at step 13, and the particles migrated by the regions since.
TEST(Checkpoint, RebalancedRunContinuesAsUninterrupted) {
  for (const auto& [every, lastBefore] : {std::pair{8, 15LL}, std::pair{7, 13LL}}) {
    const std::vector<std::pair<std::string, std::string>> edit = {
        {"name=\"Force Rebalance Every\" type=\"int\" value=\"25\"",
         "name=\"Force Rebalance Every\" type=\"int\" value=\"" + std::to_string(every) + "\""}};
    const long long expected = lastBefore;
    EXPECT_EQ(continuedAgainstUninterrupted(
                  "parallel_balance.xml", 30, "rebalanced-" + std::to_string(every), edit,
                  [expected](Simulation& b) {
                    if (Comm::world().size() == 1) return;
                    auto* x = dynamic_cast<MpiExchange*>(b.scheduler().exchange());
                    ASSERT_NE(x, nullptr);
                    long long last = -1, moved = 0;
                    for (const auto& r : x->rebalances())
                      if (r.step > 0) last = r.step, moved += r.moved;
                    EXPECT_EQ(last, expected) << "the last re-balance before the checkpoint";
                    EXPECT_GT(moved, 0) << "the re-balances moved nothing";
                  }),
              0.0)
        << "every " << every;
  }
}

// Symmetry (mirror) planes: the Sod tube (four planes, particles mirrored near each; shortened
// to 0.2 long), the checkpoint between two rebuilds, so the mirror images must be those of the
// last rebuild.
const std::vector<std::pair<std::string, std::string>> kShortTube = {
    {"{-0.6, 0, 0}", "{-0.1, 0, 0}"}, {"{1.0, 0.04, 0.04}", "{0.1, 0.04, 0.04}"}};

TEST(Checkpoint, MirrorPlanesContinueAsUninterrupted) {
  EXPECT_EQ(continuedAgainstUninterrupted("sod.xml", 36, "mirror", kShortTube,
                                          [](Simulation& b) {
                                            EXPECT_GT(b.model().particles.numGhost, 0)
                                                << "no mirror or halo ghosts";
                                            EXPECT_FALSE(b.model().rebuild)
                                                << "the checkpoint is at a rebuild";
                                          }),
            0.0);
}

// The rename protocol and the series: no temporary file left, only the newest K kept. A
// temporary of the series left by a run killed while writing is removed by the next complete
// checkpoint; one of another series stays.
TEST(Checkpoint, KeepsTheNewestAndNoTemporary) {
  const ScratchDirectory dir("checkpoint-keep");
  std::string text = withSteps(readText(inputFile("rigid_spin.xml")), 50, 10);
  text = std::regex_replace(text, std::regex("<ParameterList name=\"Checkpoint\">"),
                            "<ParameterList name=\"Checkpoint\">\n    <Parameter name=\"Keep\" "
                            "type=\"int\" value=\"3\"/>");
  const std::string in = writeScratchFile(dir, "keep.xml", text);
  Simulation s(in, quietRun(dir));
  s.setup();
  const std::filesystem::path ck(s.checkpointDirectory());
  if (Comm::world().root()) {
    std::ofstream(ck / "keep.ckpt.000000999.h5.tmp") << "half a checkpoint";
    std::ofstream(ck / "other.ckpt.000000001.h5.tmp") << "another series";
  }
  Comm::world().barrier();
  s.run();
  Comm::world().barrier();
  const auto series = checkpointSeries(s.checkpointDirectory(), "keep");
  std::vector<long long> steps;
  for (const auto& [k, p] : series) steps.push_back(k);
  EXPECT_EQ(steps, (std::vector<long long>{30, 40, 50}));
  for (const auto& e : std::filesystem::directory_iterator(std::string(dir))) {
    if (e.path().filename() != "other.ckpt.000000001.h5.tmp") {
      EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    }
  }
  EXPECT_TRUE(std::filesystem::exists(ck / "other.ckpt.000000001.h5.tmp"));
}

// Missing, damaged and foreign checkpoints: InputError naming the file and the problem.
TEST(Checkpoint, BadCheckpointsAreClearErrors) {
  const ScratchDirectory dir("checkpoint-bad");
  const std::string rigid =
      writeScratchFile(dir, "r.xml", withSteps(readText(inputFile("rigid_spin.xml")), 10, 10));
  std::string ckpt;
  double nodeX = 0;  // a value of the bulk data: node 0's x at the checkpoint
  {
    Simulation s(rigid, quietRun(dir));
    s.setup();
    s.run();
    ckpt = checkpointName(s.checkpointDirectory(), "r", 10);
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), s.model().nodes.x);
    nodeX = x(0, 0);
  }
  auto expectError = [&](const std::string& input, const std::string& file,
                         const std::string& what) {
    RunOptions o = quietRun(dir);
    o.restartFile = file;
    try {
      Simulation s(input, o);
      s.setup();
      ADD_FAILURE() << "no error for " << file;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(file), std::string::npos) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  };
  expectError(rigid, std::string(dir) + "/none.h5", "no such file");
  const std::string garbage = writeScratchFile(dir, "garbage.h5", "this is not HDF5\n");
  expectError(rigid, garbage, "not an HDF5 file");
  // Truncated to half its size (a crash while copying it).
  if (Comm::world().root()) {
    const auto n = std::filesystem::file_size(ckpt);
    std::filesystem::copy_file(ckpt, std::string(dir) + "/cut.h5");
    std::filesystem::resize_file(std::string(dir) + "/cut.h5", n / 2);
  }
  Comm::world().barrier();
  expectError(rigid, std::string(dir) + "/cut.h5", "checkpoint '");
  // One bit of the bulk data flipped (the lowest bit of node 0's x, wherever it is stored): the
  // HDF5 metadata checksums do not see it, the datasets' checksums do.
  const std::string flipped = std::string(dir) + "/flipped.h5";
  if (Comm::world().root()) {
    std::string bytes = readText(ckpt);
    char pattern[8];
    std::memcpy(pattern, &nodeX, 8);
    const size_t at = bytes.find(std::string(pattern, 8));
    EXPECT_NE(at, std::string::npos) << "node 0's x is not in the checkpoint";
    if (at != std::string::npos) bytes[at] = char(bytes[at] ^ 1);
    std::ofstream(flipped, std::ios::binary) << bytes;
  }
  Comm::world().barrier();
  expectError(rigid, flipped, "does not match its checksum");
  expectError(rigid, flipped, "dataset 'model/nodes/field");
  // Another model: the SPH collision's input with the rigid body's checkpoint.
  const std::string sph =
      writeScratchFile(dir, "c.xml", withSteps(readText(inputFile("collision.xml")), 10, 0));
  expectError(sph, ckpt, "another model");
}

// A restart into another output directory: new outputs (a history with its header, a results
// file) rather than an error, with the checkpoint from the first directory.
TEST(Checkpoint, RestartIntoAnotherDirectoryStartsNewOutputs) {
  const ScratchDirectory dir("checkpoint-newdir");
  const std::string in =
      writeScratchFile(dir, "n.xml", withSteps(readText(inputFile("rigid_spin.xml")), 20, 10));
  std::string ckpt;
  {
    Simulation s(in, quietRun(dir));
    s.setup();
    s.run();
    ckpt = checkpointName(s.checkpointDirectory(), "n", 10);
  }
  RunOptions o = quietRun(std::string(dir) + "/other");
  o.restartFile = ckpt;
  Simulation c(in, o);
  c.setup();
  c.run();
  EXPECT_EQ(c.model().t.step, 30);  // 'Max Steps' counts the steps of this invocation
  Comm::world().barrier();
  EXPECT_EQ(readText(c.historyFile()).rfind("time,dt,step,", 0), 0u) << c.historyFile();
  EXPECT_TRUE(std::filesystem::exists(c.resultsFile()));
}

// Faults (issue 8): a non-finite value in any field, an item leaving the bounding box, a time
// step below the floor and a failed write stop the run on every rank at once with a message
// naming the item, after a last output frame and history row. Run at 1 and 2 ranks: the ranks
// agree through a reduction (RunError::allRanks), so nothing hangs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "SphVerificationUtil.hpp"
#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/Simulation.hpp"

namespace shrike {
namespace {

using verification::quietRun;
using verification::ScratchDirectory;
using verification::writeScratchFile;

// A 3 x 3 x 3 particle box (gids 1..27) above a 2 x 2 x 1 hex8 plate (elements 1..4), no
// contact; `limits` and `time` go into their lists.
std::string input(const std::string& dir, const std::string& time, const std::string& extra = "",
                  const std::string& velocity = "{0, 0, 0}") {
  return writeScratchFile(dir, "faults.xml",
                          R"X(<ParameterList name="Shrike">
  <ParameterList name="Materials"><ParameterList name="aluminium">
    <Parameter name="Type" type="string" value="Elastic"/>
    <Parameter name="Density" type="double" value="2.7e-6"/>
    <Parameter name="Young's Modulus" type="double" value="70"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
  </ParameterList></ParameterList>
  <ParameterList name="Parts">
    <ParameterList name="block">
      <Parameter name="Type" type="string" value="SPH"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3, 3, 3}"/>
      <Parameter name="Spacing" type="double" value="1"/>
      <Parameter name="Initial Velocity" type="Array(double)" value=")X" +
                              velocity + R"X("/>
    </ParameterList>
    <ParameterList name="plate">
      <Parameter name="Type" type="string" value="Solid"/>
      <Parameter name="Material" type="string" value="aluminium"/>
      <Parameter name="Generate" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-2, -2, -3}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{3, 5, -1}"/>
      <Parameter name="Cells" type="Array(double)" value="{2, 2, 1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">)X" +
                              time + R"X(</ParameterList>)X" + extra + R"X(
</ParameterList>)X");
}

const char* kTime = R"(<Parameter name="End Time" type="double" value="0.01"/>
    <Parameter name="Max Steps" type="int" value="20"/>)";

// Sets `view(i, 0)` (or view(i)) to `value` on the rank holding item i = the first item whose
// gid is `gid`.
template <class V, class G>
void poison(V view, G gids, int count, long long gid, double value) {
  auto hg = Kokkos::create_mirror_view_and_copy(HostSpace(), gids);
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), view);
  for (int i = 0; i < count; ++i)
    if ((long long)hg(i) == gid) {
      if constexpr (int(V::rank) == 1)
        hv(i) = value;
      else
        hv(i, 0) = value;
      break;
    }
  Kokkos::deep_copy(view, hv);
}

// Sets item 0's `view(0, 0)` on rank 0 only.
template <class V>
void poisonFirst(V view, double value) {
  if (!Comm::world().root() || view.extent(0) == 0) return;
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), view);
  if constexpr (int(V::rank) == 1)
    hv(0) = value;
  else
    hv(0, 0) = value;
  Kokkos::deep_copy(view, hv);
}

// Runs and returns the RunError's message; fails the test when there was none or it was not
// agreed on by every rank.
std::string runToFault(Simulation& sim) {
  try {
    sim.run();
  } catch (const RunError& e) {
    EXPECT_TRUE(e.allRanks()) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "the run did not stop";
  return "";
}

// The last data row of the history: its step column.
long long lastHistoryStep(const std::string& file) {
  long long step = -1;
  if (Comm::world().root()) {
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    const auto a = last.find(','), b = last.find(',', a + 1);
    step = std::stoll(last.substr(b + 1, last.find(',', b + 1) - b - 1));
  }
  return std::stoll(Comm::world().broadcast(std::to_string(step)));
}

TEST(Faults, NonFiniteParticleFieldStopsNamingTheParticle) {
  ScratchDirectory dir("faults-particle");
  Simulation sim(input(dir, kTime), quietRun(dir));
  sim.setup();
  auto& P = sim.model().particles;
  poison(P.x0, P.gid, P.numOwned, 14, std::numeric_limits<double>::quiet_NaN());
  const std::string msg = runToFault(sim);
  EXPECT_NE(msg.find("non-finite value (nan in component 0) in field 'x0' of particle 14 of part "
                     "'block' at x = ("),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("at step 1, time"), std::string::npos) << msg;
  EXPECT_NE(msg.find("last output frame and history row written at step 1"), std::string::npos)
      << msg;
  EXPECT_EQ(lastHistoryStep(sim.historyFile()), 1);
}

TEST(Faults, NonFiniteNodeFieldStopsNamingTheNode) {
  ScratchDirectory dir("faults-node");
  Simulation sim(input(dir, kTime), quietRun(dir));
  sim.setup();
  auto& N = sim.model().nodes;
  poisonFirst(N.x0, std::numeric_limits<double>::infinity());
  const std::string msg = runToFault(sim);
  EXPECT_NE(msg.find("non-finite value (inf in component 0) in field 'x0' of node "),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("of part 'plate'"), std::string::npos) << msg;
}

TEST(Faults, NonFiniteElementStressStopsNamingTheElement) {
  ScratchDirectory dir("faults-element");
  Simulation sim(input(dir, kTime), quietRun(dir));
  sim.setup();
  auto& E = sim.model().elements.at(0);
  // The plastic strain of an elastic material is carried, never recomputed: the NaN stays put.
  poisonFirst(E.epsp, std::numeric_limits<double>::quiet_NaN());
  const std::string msg = runToFault(sim);
  EXPECT_NE(msg.find("non-finite value (nan) in field 'epsp' of element "), std::string::npos)
      << msg;
  EXPECT_NE(msg.find(" of part 'plate' (block 'plate') at centroid ("), std::string::npos) << msg;
}

TEST(Faults, LeavingTheBoundingBoxStops) {
  ScratchDirectory dir("faults-box");
  const std::string limits = R"X(
  <ParameterList name="Limits">
    <Parameter name="Bounding Box Lower Corner" type="Array(double)" value="{-10, -10, -10}"/>
    <Parameter name="Bounding Box Upper Corner" type="Array(double)" value="{3.2, 10, 10}"/>
  </ParameterList>)X";
  // The plate's elements limit the step to 2.5e-5 ms: the box's front (x = 2.5) reaches 3.2
  // after 28 steps.
  Simulation sim(input(dir, R"(<Parameter name="End Time" type="double" value="0.01"/>
    <Parameter name="Max Steps" type="int" value="100"/>)",
                       limits, "{1000, 0, 0}"),
                 quietRun(dir));
  sim.setup();
  const std::string msg = runToFault(sim);
  EXPECT_NE(msg.find("of part 'block' left the bounding box (-10, -10, -10) - (3.2, 10, 10) "
                     "(Shrike/Limits/Bounding Box Lower Corner, Upper Corner): x = ("),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("v = (1000, 0, 0)"), std::string::npos) << msg;
}

TEST(Faults, TimeStepBelowTheFloorNamesTheLimitingItem) {
  ScratchDirectory dir("faults-dt");
  Simulation sim(input(dir, R"(<Parameter name="End Time" type="double" value="0.01"/>
    <Parameter name="Min Time Step" type="double" value="1e-3"/>)"),
                 quietRun(dir));
  try {
    sim.setup();
    ADD_FAILURE() << "no time step error";
  } catch (const RunError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(e.allRanks());
    EXPECT_NE(msg.find("time step collapsed to "), std::string::npos) << msg;
    EXPECT_NE(msg.find("(below Shrike/Time/Min Time Step = 0.001) at step 0"), std::string::npos)
        << msg;
    // The particles (h = 1.2, c = 6.2 mm/us) limit the step, not the plate's 3.5 x 3.5 x 2
    // elements.
    EXPECT_NE(msg.find("the step is limited by SPH at particle "), std::string::npos) << msg;
    EXPECT_NE(msg.find("of part 'block' at x = ("), std::string::npos) << msg;
  }
}

// Without particles the elements limit the step: a hex8 plate, then a shell plate.
TEST(Faults, TimeStepBelowTheFloorNamesTheLimitingElement) {
  const std::string parts[2][2] = {
      {"Solid", R"X(<Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{4, 4, 1}"/>
      <Parameter name="Cells" type="Array(double)" value="{2, 2, 1}"/>)X"},
      {"Shell", R"X(<Parameter name="Thickness" type="double" value="0.5"/>
      <Parameter name="Generate" type="string" value="Plate"/>
      <Parameter name="Edge U" type="Array(double)" value="{4, 0, 0}"/>
      <Parameter name="Edge V" type="Array(double)" value="{0, 4, 0}"/>
      <Parameter name="Cells U" type="int" value="2"/>
      <Parameter name="Cells V" type="int" value="2"/>)X"}};
  for (const auto& [type, geometry] : parts) {
    ScratchDirectory dir("faults-dt-" + type);
    const std::string file = writeScratchFile(
        dir, "dt.xml",
        R"X(<ParameterList name="Shrike">
  <ParameterList name="Materials"><ParameterList name="aluminium">
    <Parameter name="Type" type="string" value="Elastic"/>
    <Parameter name="Density" type="double" value="2.7e-6"/>
    <Parameter name="Young's Modulus" type="double" value="70"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
  </ParameterList></ParameterList>
  <ParameterList name="Parts"><ParameterList name="plate">
    <Parameter name="Type" type="string" value=")X" +
            type + R"X("/>
    <Parameter name="Material" type="string" value="aluminium"/>
    )X" +
            (type == "Solid"
                 ? std::string(R"X(<Parameter name="Generate" type="string" value="Box"/>)X")
                 : std::string()) +
            geometry + R"X(
  </ParameterList></ParameterList>
  <ParameterList name="Time"><Parameter name="End Time" type="double" value="0.01"/>
    <Parameter name="Min Time Step" type="double" value="1e-3"/></ParameterList>
</ParameterList>)X");
    Simulation sim(file, quietRun(dir));
    try {
      sim.setup();
      ADD_FAILURE() << type << ": no time step error";
    } catch (const RunError& e) {
      const std::string msg = e.what();
      EXPECT_TRUE(e.allRanks());
      EXPECT_NE(msg.find(std::string("the step is limited by FE ") +
                         (type == "Solid" ? "solids" : "shells") + " at element "),
                std::string::npos)
          << msg;
      EXPECT_NE(msg.find("of part 'plate' (block 'plate') at centroid ("), std::string::npos)
          << msg;
    }
  }
}

TEST(Faults, FullDiskForTheHistoryStopsBeforeTheRun) {
  ScratchDirectory dir("faults-full");
  const std::string file = input(dir, kTime);
  if (Comm::world().root())
    std::filesystem::create_symlink("/dev/full", std::string(dir) + "/faults.csv");
  Simulation sim(file, quietRun(dir));
  try {
    sim.setup();
    ADD_FAILURE() << "no write error";
  } catch (const RunError& e) {
    EXPECT_TRUE(e.allRanks());
    EXPECT_NE(std::string(e.what()).find("writing the time history '" + std::string(dir) +
                                         "/faults.csv' failed: No space left on device"),
              std::string::npos)
        << e.what();
  }
}

TEST(Faults, FullDiskForTheResultsStopsAtTheFailingWrite) {
  ScratchDirectory dir("faults-fsize");
  Simulation sim(
      input(
          dir, R"(<Parameter name="End Time" type="double" value="0.01"/>
    <Parameter name="Max Steps" type="int" value="40"/>)",
          R"(<ParameterList name="Output"><Parameter name="Interval" type="double" value="1e-9"/></ParameterList>)"),
      quietRun(dir));
  sim.setup();
  // A file-size limit just above the results file's size: the disk is "full" a few frames on.
  const auto size = Comm::world().root() ? std::filesystem::file_size(sim.resultsFile()) : 0;
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  auto* previous = signal(SIGXFSZ, SIG_IGN);  // a write beyond the limit fails with EFBIG
  rlimit small = old;
  small.rlim_cur = rlim_t(size + 20000);
  if (Comm::world().root()) setrlimit(RLIMIT_FSIZE, &small);
  const std::string msg = runToFault(sim);
  if (Comm::world().root()) setrlimit(RLIMIT_FSIZE, &old);
  signal(SIGXFSZ, previous);
  EXPECT_NE(msg.find("Exodus file '" + sim.resultsFile() + "': step "), std::string::npos) << msg;
  EXPECT_NE(msg.find("failed: "), std::string::npos) << msg;
}

}  // namespace
}  // namespace shrike

// shrike-bench [--particles N[,N...]] [--steps S] [--weak] : the SPH throughput benchmark.
// A cube of elastic-plastic particles on a lattice (h = 1.2 x spacing, ~57 neighbours) striking
// a rigid wall; reports particle-steps per second, neighbour interactions per second per core
// (particle-steps/s x mean neighbours / cores), time per phase and memory per particle.
// With --weak, N is per rank and the run holds one cube per rank side by side (weak scaling:
// each rank's share is the 1-rank problem, plus the halo between the copies). With --paired K,
// the weak-scaling efficiency against 1-rank runs of the same cube interleaved with it in K
// rounds (pairedBench). --by-time: the parallel run balances by measured time (Balance By).
// --unordered: the pair sums in memory order (Parallel/Reproducible = false), for its cost.
//
// shrike-bench --fe [--elements N[,N...]] [--steps S] : the FE throughput benchmark. A hex8
// cantilever block (elastic, then J2) and a shell plate (elastic, then J2 with 5 layers),
// clamped on one end and started with a transverse velocity of 50 m/s so that the J2 cases
// yield near the clamp; reports element-updates per second per core (elements x steps / wall
// time / ranks, the whole step: elements, node integration, conditions) and the phase times.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/Progress.hpp"
#include "core/Simulation.hpp"
#include "modules/sph/SphSolver.hpp"

namespace {

// --unordered: Parallel/Reproducible = false (the pair sums in memory order), to measure what
// the rank-independent order costs (theory.md §6.4).
bool gUnordered = false;

// `copies` cubes of perSide^3 particles side by side along y (one per rank for weak scaling: the
// RCB cut then falls between copies, which see the same impact).
std::string input(int perSide, int steps, int copies, bool byTime = false) {
  const double dx = 1.0;
  const double L = perSide * dx;
  std::ostringstream s;
  s << R"X(<ParameterList name="Shrike">
  <ParameterList name="Materials"><ParameterList name="steel">
    <Parameter name="Type" type="string" value="Elastic-Plastic"/>
    <Parameter name="Density" type="double" value="7.85e-6"/>
    <Parameter name="Young's Modulus" type="double" value="210"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.3"/>
    <Parameter name="Yield Stress" type="double" value="0.4"/>
    <Parameter name="Tangent Modulus" type="double" value="1.0"/>
  </ParameterList></ParameterList>
  <ParameterList name="Parts"><ParameterList name="cube">
    <Parameter name="Type" type="string" value="SPH"/>
    <Parameter name="Material" type="string" value="steel"/>
    <Parameter name="Generate" type="string" value="Box"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{)X"
    << -L - 0.5 << R"X(, 0, 0}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{-0.5, )X"
    << copies * L << ", " << L << R"X(}"/>
    <Parameter name="Spacing" type="double" value=")X"
    << dx << R"X("/>
    <Parameter name="Initial Velocity" type="Array(double)" value="{200, 0, 0}"/>
  </ParameterList></ParameterList>
  <ParameterList name="Boundary Conditions"><ParameterList name="wall">
    <Parameter name="Type" type="string" value="Rigid Wall"/>
    <Parameter name="Point" type="Array(double)" value="{0, 0, 0}"/>
    <Parameter name="Normal" type="Array(double)" value="{-1, 0, 0}"/>
  </ParameterList></ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="1.0"/>
    <Parameter name="Max Steps" type="int" value=")X"
    << steps << R"X("/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="10.0"/>
    <Parameter name="History Interval" type="double" value="10.0"/>
    <Parameter name="Progress Interval" type="double" value="1e6"/>
  </ParameterList>)X";
  if (byTime || gUnordered) {
    s << R"X(
  <ParameterList name="Parallel">)X";
    if (byTime)
      s << R"X(
    <Parameter name="Balance By" type="string" value="Time"/>)X";
    if (gUnordered)
      s << R"X(
    <Parameter name="Reproducible" type="bool" value="false"/>)X";
    s << R"X(
  </ParameterList>)X";
  }
  s << R"X(
</ParameterList>
)X";
  return s.str();
}

// FE cases: kind "hex" or "shell", J2 or elastic, about n elements.
std::string feInput(const std::string& kind, bool j2, long n, int steps) {
  std::ostringstream s;
  s << R"X(<ParameterList name="Shrike">
  <ParameterList name="Materials"><ParameterList name="steel">
    <Parameter name="Type" type="string" value=")X"
    << (j2 ? "Elastic-Plastic" : "Elastic") << R"X("/>
    <Parameter name="Density" type="double" value="7.85e-6"/>
    <Parameter name="Young's Modulus" type="double" value="210"/>
    <Parameter name="Poisson's Ratio" type="double" value="0.3"/>)X";
  if (j2)
    s << R"X(
    <Parameter name="Yield Stress" type="double" value="0.4"/>
    <Parameter name="Tangent Modulus" type="double" value="1.0"/>)X";
  s << R"X(
  </ParameterList></ParameterList>
  <ParameterList name="Parts"><ParameterList name="body">)X";
  std::string clamp;
  if (kind == "hex") {
    // nx = 4 ny = 4 nz: a block 4:1:1.
    const int m = std::max(1, int(std::lround(std::cbrt(double(n) / 4))));
    s << R"X(
    <Parameter name="Type" type="string" value="Solid"/>
    <Parameter name="Material" type="string" value="steel"/>
    <Parameter name="Generate" type="string" value="Box"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{)X"
      << 4 * m << ", " << m << ", " << m << R"X(}"/>
    <Parameter name="Cells" type="Array(double)" value="{)X"
      << 4 * m << ", " << m << ", " << m << R"X(}"/>)X";
    clamp = "body_xmin";
  } else {
    const int m = std::max(1, int(std::lround(std::sqrt(double(n) / 4))));
    s << R"X(
    <Parameter name="Type" type="string" value="Shell"/>
    <Parameter name="Material" type="string" value="steel"/>
    <Parameter name="Thickness" type="double" value="0.2"/>
    <Parameter name="Generate" type="string" value="Plate"/>
    <Parameter name="Edge U" type="Array(double)" value="{)X"
      << 4 * m << R"X(, 0, 0}"/>
    <Parameter name="Edge V" type="Array(double)" value="{0, )X"
      << m << R"X(, 0}"/>
    <Parameter name="Cells U" type="int" value=")X"
      << 4 * m << R"X("/>
    <Parameter name="Cells V" type="int" value=")X"
      << m << R"X("/>)X";
    clamp = "body_u0";
  }
  s << R"X(
    <Parameter name="Initial Velocity" type="Array(double)" value="{0, 0, 50}"/>
  </ParameterList></ParameterList>
  <ParameterList name="Boundary Conditions"><ParameterList name="clamp">
    <Parameter name="Type" type="string" value="Velocity"/>
    <Parameter name="Set" type="string" value=")X"
    << clamp << R"X("/>)X";
  if (kind == "shell")
    s << R"X(
    <Parameter name="RX" type="bool" value="true"/>
    <Parameter name="RY" type="bool" value="true"/>
    <Parameter name="RZ" type="bool" value="true"/>)X";
  s << R"X(
  </ParameterList></ParameterList>
  <ParameterList name="Time">
    <Parameter name="End Time" type="double" value="1.0"/>
    <Parameter name="Max Steps" type="int" value=")X"
    << steps << R"X("/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="10.0"/>
    <Parameter name="History Interval" type="double" value="10.0"/>
    <Parameter name="Progress Interval" type="double" value="1e6"/>
  </ParameterList>
</ParameterList>
)X";
  return s.str();
}

// A quiet run writing into `out`.
shrike::RunOptions benchRun(const std::filesystem::path& out) {
  shrike::RunOptions o;
  o.quiet = true;
  o.outputDirectory = out.string();
  return o;
}

// Prints every rank's phase times (the range over ranks where there are several).
void printTimers(const char* label, shrike::Simulation& sim) {
  const shrike::Comm& comm = shrike::Comm::world();
  std::vector<double> tmin, tmax;
  sim.scheduler().timerRange(tmin, tmax);
  if (!comm.root()) return;
  std::printf("           %s%s:", label, comm.size() > 1 ? " (min-max over ranks)" : "");
  size_t k = 0;
  for (const auto& t : sim.scheduler().timers()) {
    if (tmax[k] > 0.005) {
      if (comm.size() > 1)
        std::printf(" %s %.2f-%.2f", t.name.c_str(), tmin[k], tmax[k]);
      else
        std::printf(" %s %.2f", t.name.c_str(), t.seconds);
    }
    ++k;
  }
  for (const auto& t : sim.scheduler().timers())
    if (t.name == "migrate") std::printf(" (%lld rebuilds)", t.calls);
  std::printf("\n");
  std::fflush(stdout);
}

int feBench(const std::vector<long>& sizes, int steps, const std::filesystem::path& dir) {
  const shrike::Comm& comm = shrike::Comm::world();
  if (comm.root())
    std::printf("%-12s %10s %6s %7s %14s %16s %10s\n", "case", "elements", "ranks", "steps",
                "elem-steps/s", "elem-upd/s/core", "yielded");
  for (long n : sizes)
    for (const char* kind : {"hex", "shell"})
      for (bool j2 : {false, true}) {
        const std::string name = std::string(kind) + (j2 ? "-j2" : "-elastic");
        const std::string file = (dir / (name + std::to_string(n) + ".xml")).string();
        if (comm.root()) std::ofstream(file) << feInput(kind, j2, n, steps);
        comm.barrier();
        try {
          shrike::Simulation sim(file, benchRun(dir / "out"));
          sim.setup();
          long long ne = 0, points = 0, yielded = 0;
          for (const auto& E : sim.model().elements) ne += E.numElements();
          ne = comm.sumAll(ne);
          comm.barrier();
          shrike::Progress clock(1, 1e9);
          const long long taken = sim.run();
          const double wall = comm.maxAll(clock.elapsed());
          for (const auto& E : sim.model().elements) {
            auto ep = Kokkos::create_mirror_view_and_copy(shrike::HostSpace(), E.epsp);
            points += (long long)ep.extent(0);
            for (size_t k = 0; k < ep.extent(0); ++k) yielded += ep(k) > 0;
          }
          points = comm.sumAll(points), yielded = comm.sumAll(yielded);
          const double rate = double(ne) * double(taken) / wall;
          if (comm.root())
            std::printf("%-12s %10lld %6d %7lld %14.4g %16.4g %9.1f%%\n", name.c_str(), ne,
                        comm.size(), taken, rate, rate / comm.size(), 100.0 * yielded / points);
          printTimers("phase seconds", sim);
        } catch (const std::exception& e) {
          if (comm.root()) std::fprintf(stderr, "shrike-bench: %s\n", e.what());
          return 2;
        }
      }
  return 0;
}

// --paired K: the weak-scaling efficiency, measured so that this VM's cores (whose speed changes
// within seconds) are the same for the baseline and the parallel run. Every rank builds the
// 1-rank problem of n particles alone (SoloScope: no collective) and all ranks together the
// problem of n per rank (`--weak`'s layout); the two are stepped alternately, K rounds of S/K
// steps each, in the same processes. Reported: the parallel rate per rank against the slower
// rank's 1-rank rate in the same rounds (a parallel job moves at its slowest rank's pace: the
// loss that remains is Shrike's) and against the ranks' mean 1-rank rate (the machine's
// capacity: this also counts cores of unequal speed).
int pairedBench(const std::vector<long>& sizes, int steps, int rounds, bool byTime,
                const std::filesystem::path& dir) {
  const shrike::Comm& comm = shrike::Comm::world();
  if (comm.root())
    std::printf("%10s %6s %7s %14s %14s %14s %11s %11s\n", "per rank", "ranks", "steps",
                "1 rank, slower", "1 rank, mean", "n ranks/rank", "eff. slower", "eff. mean");
  for (long n : sizes) {
    const int side = std::max(2, int(std::lround(std::cbrt(double(n)))));
    const int chunk = std::max(1, steps / rounds);
    const std::string file =
        (dir / ("paired" + std::to_string(side) + "x" + std::to_string(comm.size()) + ".xml"))
            .string();
    const std::filesystem::path mine = dir / ("solo-rank" + std::to_string(comm.rank()));
    std::filesystem::create_directories(mine);
    const std::string soloFile = (mine / ("cube" + std::to_string(side) + ".xml")).string();
    std::ofstream(soloFile) << input(side, steps, 1);
    if (comm.root()) std::ofstream(file) << input(side, steps, comm.size(), byTime);
    comm.barrier();
    try {
      shrike::Simulation sim(file, benchRun(dir / "out"));
      sim.setup();
      std::unique_ptr<shrike::Simulation> solo;
      {
        const shrike::SoloScope alone;
        solo = std::make_unique<shrike::Simulation>(soloFile, benchRun(mine / "out"));
        solo->setup();
      }
      const long long total = comm.sumAll((long long)sim.model().particles.numOwned);
      double tSlow = 0, tMean = 0, tPar = 0;
      for (int k = 0; k < rounds; ++k) {
        comm.barrier();
        double t = 0;
        {
          const shrike::SoloScope alone;
          shrike::Progress clock(1, 1e9);
          for (int j = 0; j < chunk; ++j) solo->scheduler().step(solo->model());
          t = clock.elapsed();
        }
        tSlow += comm.maxAll(t), tMean += comm.sumAll(t) / comm.size();
        comm.barrier();
        shrike::Progress clock(1, 1e9);
        for (int j = 0; j < chunk; ++j) sim.scheduler().step(sim.model());
        tPar += comm.maxAll(clock.elapsed());
      }
      const double done = double(chunk) * rounds;
      const double one = double(side) * side * side;
      const double rSlow = one * done / tSlow, rMean = one * done / tMean;
      const double rPar = double(total) / comm.size() * done / tPar;
      if (comm.root()) {
        std::printf("%10.0f %6d %7.0f %14.4g %14.4g %14.4g %10.1f%% %10.1f%%\n", one, comm.size(),
                    done, rSlow, rMean, rPar, 100 * rPar / rSlow, 100 * rPar / rMean);
        std::fflush(stdout);
      }
      // The 1-rank runs' timers, over the ranks that ran them side by side, then the parallel's.
      printTimers("1-rank phase seconds", *solo);
      printTimers("phase seconds", sim);
      const shrike::SoloScope alone;  // the 1-rank model ends on its own communicator
      solo.reset();
    } catch (const std::exception& e) {
      if (comm.root()) std::fprintf(stderr, "shrike-bench: %s\n", e.what());
      return 2;
    }
  }
  return 0;
}

template <class V>
double bytesOf(const V& v) {
  return double(v.span()) * sizeof(typename V::value_type);
}

}  // namespace

int main(int argc, char** argv) {
  shrike::Session session(argc, argv);
  const shrike::Comm& comm = shrike::Comm::world();
  std::vector<long> sizes = {30000, 100000, 300000};
  int steps = 100;
  bool fe = false, weak = false, byTime = false;
  int paired = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--fe") {
      fe = true;
      sizes = {100000};
    } else if ((a == "--particles" || a == "--elements") && i + 1 < argc) {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      std::string item;
      while (std::getline(ss, item, ',')) sizes.push_back(std::stol(item));
    } else if (a == "--weak") {
      weak = true;
    } else if (a == "--by-time") {
      byTime = true;
    } else if (a == "--unordered") {
      gUnordered = true;
    } else if (a == "--paired" && i + 1 < argc) {
      paired = std::max(1, std::stoi(argv[++i]));
    } else if (a == "--steps" && i + 1 < argc) {
      steps = std::stoi(argv[++i]);
    } else {
      if (comm.root())
        std::fprintf(stderr,
                     "usage: shrike-bench [--particles N,...] [--steps S] [--weak | --paired K] "
                     "[--by-time] [--unordered]\n"
                     "       shrike-bench --fe [--elements N,...] [--steps S]\n");
      return 64;
    }
  }
  const auto dir = std::filesystem::temp_directory_path() / "shrike-bench";
  if (comm.root()) std::filesystem::create_directories(dir);
  comm.barrier();
  if (fe) return feBench(sizes, steps, dir);
  if (paired > 0) return pairedBench(sizes, steps, paired, byTime, dir);
  if (comm.root())
    std::printf("%10s %8s %7s %12s %14s %14s %9s\n", "particles", "ranks", "steps", "p-steps/s",
                "interact/s/core", "mean neighb.", "B/particle");
  for (long n : sizes) {
    const int side = std::max(2, int(std::lround(std::cbrt(double(n)))));
    const int copies = weak ? comm.size() : 1;
    const std::string file =
        (dir / ("cube" + std::to_string(side) + "x" + std::to_string(copies) + ".xml")).string();
    if (comm.root()) std::ofstream(file) << input(side, steps, copies, byTime);
    comm.barrier();
    try {
      shrike::Simulation sim(file, benchRun(dir / "out"));
      sim.setup();
      auto& P = sim.model().particles;
      const long long total = comm.sumAll((long long)P.numOwned);
      comm.barrier();
      shrike::Progress clock(1, 1e9);
      const long long taken = sim.run();
      const double wall = comm.maxAll(clock.elapsed());
      double nb = 0;
      auto h = Kokkos::create_mirror_view_and_copy(shrike::HostSpace(), P.neighbours);
      for (int i = 0; i < P.numOwned; ++i) nb += h(i);
      const double meanNb = comm.sumAll(nb) / double(total);
      double bytes = 0;
      P.forEachField([&](auto& v) { bytes += bytesOf(v); });
      const auto& sph = shrike::sphSolver(sim.model());
      const auto& nl = sph.neighbours();
      bytes += bytesOf(nl.list) + bytesOf(nl.offsets) + sph.scratchBytes();
      bytes = comm.sumAll(bytes) / double(total);
      const double rate = double(total) * double(taken) / wall;
      if (comm.root())
        std::printf("%10lld %8d %7lld %12.4g %14.4g %14.1f %9.0f\n", total, comm.size(), taken,
                    rate, rate * meanNb / comm.size(), meanNb, bytes);
      // The spread between the fastest and slowest rank is where the parallel loss shows (a
      // rank waiting for another spends it in the next collective).
      printTimers("phase seconds", sim);
    } catch (const std::exception& e) {
      if (comm.root()) std::fprintf(stderr, "shrike-bench: %s\n", e.what());
      return 2;
    }
  }
  return 0;
}

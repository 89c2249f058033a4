// Helpers shared by the SPH verification tests (VERIFICATION.md cases 1-6): where the inputs
// are, a scratch output directory, and reductions over the particles of every rank.
#pragma once

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <utility>
#include <vector>
#include <string>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/Particles.hpp"
#include "core/Simulation.hpp"
#include "core/io/Exodus.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace shrike::verification {

// A column of the time history's global sums by name; a test failure (and NaN) if absent.
inline double historyColumn(const GlobalSums& s, const std::string& name) {
  for (const auto& [k, v] : s.extra)
    if (k == name) return v;
  ADD_FAILURE() << "no history column " << name;
  return std::nan("");
}

// input/verification/<name> in the source tree.
inline std::string inputFile(const std::string& name) {
  return (std::filesystem::path(SHRIKE_SOURCE_DIR) / "input" / "verification" / name).string();
}

// A fresh scratch directory for a run's outputs, the same on every rank (rank 0's pid),
// removed when the object goes out of scope (also when an assertion ends the test early).
class ScratchDirectory {
 public:
  explicit ScratchDirectory(const std::string& test) {
    if (Comm::world().root())
      path_ = (std::filesystem::temp_directory_path() /
               ("shrike-" + test + "-" + std::to_string(::getpid())))
                  .string();
    path_ = Comm::world().broadcast(path_);
    remove();
    Comm::world().barrier();
  }
  ~ScratchDirectory() {
    Comm::world().barrier();
    remove();
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  operator const std::string&() const { return path_; }

 private:
  void remove() const {
    if (!Comm::world().root()) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string path_;
};

// Where a test writes the measurements behind a verification plot: scripts/verification_plots.py
// runs the test with SHRIKE_PLOT_DATA set to a directory. Empty (write nothing) otherwise, and
// on every rank but 0.
inline std::string plotDataFile(const std::string& name) {
  const char* d = std::getenv("SHRIKE_PLOT_DATA");
  if (!d || !*d || !Comm::world().root()) return "";
  std::filesystem::create_directories(d);
  return (std::filesystem::path(d) / name).string();
}

// Writes `text` to dir/name on rank 0 (every rank waits) and returns the path.
inline std::string writeScratchFile(const std::string& dir, const std::string& name,
                                    const std::string& text) {
  const std::string path = dir + "/" + name;
  if (Comm::world().root()) {
    std::filesystem::create_directories(dir);
    std::ofstream(path) << text;
  }
  Comm::world().barrier();
  return path;
}

// The input file `source` with each (from, to) replacement made once (each `from` must be in
// it), written to dir/name on rank 0; returns the path.
inline std::string editedInput(const std::string& dir, const std::string& name,
                               const std::string& source,
                               const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text;
  {
    std::ifstream in(source);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << source << " has no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return writeScratchFile(dir, name, text);
}

// Steps `sim` to its input's End Time (the last step shortened to land on it), calling
// afterStep(model) after each step.
template <class F>
void stepToEnd(Simulation& sim, F&& afterStep) {
  Model& model = sim.model();
  const double end = model.input.sublist("Time").real("End Time");
  while (model.t.time < end * (1 - 1e-12)) {
    if (model.t.time + model.t.dt > end) model.t.dt = end - model.t.time;
    sim.scheduler().step(model);
    afterStep(model);
  }
}

// Writes `mesh` as the Exodus file dir/name on rank 0 (every rank waits).
inline void writeScratchMesh(const std::string& dir, const std::string& name,
                             const MeshData& mesh) {
  if (Comm::world().root()) {
    std::filesystem::create_directories(dir);
    writeExodusMesh(dir + "/" + name, mesh);
  }
  Comm::world().barrier();
}

inline RunOptions quietRun(const std::string& dir) {
  RunOptions o;
  o.outputDirectory = dir;
  o.quiet = true;
  return o;
}

// The message of the InputError that setting up the input `file` (outputs in dir) gives; ""
// when it sets up.
inline std::string setupError(const std::string& file, const std::string& dir) {
  try {
    Simulation sim(file, quietRun(dir));
    sim.setup();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Rotation matrix about the unit axis n by angle t (Rodrigues).
inline std::array<std::array<double, 3>, 3> rotation(const std::array<double, 3>& n, double t) {
  const double c = std::cos(t), s = std::sin(t), C = 1 - c;
  return {{{c + n[0] * n[0] * C, n[0] * n[1] * C - n[2] * s, n[0] * n[2] * C + n[1] * s},
           {n[1] * n[0] * C + n[2] * s, c + n[1] * n[1] * C, n[1] * n[2] * C - n[0] * s},
           {n[2] * n[0] * C - n[1] * s, n[2] * n[1] * C + n[0] * s, c + n[2] * n[2] * C}}};
}

// Q S Q^T for a Voigt deviator (xx yy zz xy yz zx).
inline std::array<double, 6> rotateVoigt(const std::array<std::array<double, 3>, 3>& Q,
                                         const std::array<double, 6>& s) {
  const double S[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
  double U[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      U[i][j] = 0;
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l)
          U[i][j] += Q[size_t(i)][size_t(k)] * S[k][l] * Q[size_t(j)][size_t(l)];
    }
  return {U[0][0], U[1][1], U[2][2], U[0][1], U[1][2], U[2][0]};
}

inline double vonMises(const std::array<double, 6>& s) {
  return std::sqrt(1.5 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2] +
                          2 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5])));
}

}  // namespace shrike::verification

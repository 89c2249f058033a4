// The results series for ParaView: one Exodus file holding the FE blocks and one SPHERE block
// per particle part, nodal DISPL/VEL, per-particle fields as element variables, and the global
// sums. Data are gathered to rank 0 and ordered by global id, so the file does not depend on
// the number of ranks.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "core/Model.hpp"

namespace shrike {

class ExodusWriter;

class Results {
 public:
  // Collective. `globals` are the names of the global variables written at every step.
  Results(const std::string& file, const Model& model, const std::vector<std::string>& globals);
  // A restart (collective): continues the series in `file` after the frames up to time
  // `keepUpTo` (later frames, of the run that was interrupted, are dropped); a new series when
  // `file` does not exist.
  Results(const std::string& file, const Model& model, const std::vector<std::string>& globals,
          double keepUpTo);
  ~Results();
  // Collective: gathers and writes one time step.
  void write(const Model& model, const std::vector<double>& globals);
  const std::string& file() const { return file_; }
  int stepsWritten() const;

  static std::vector<std::string> particleFields();

 private:
  void open(const Model& model, const std::vector<std::string>& globals, const double* keepUpTo);
  std::string file_;
  std::unique_ptr<ExodusWriter> writer_;  // rank 0 only
  long long numParticles_ = 0;
  std::vector<int> blockOfPart_;          // part id -> output block index (-1: none)
  std::vector<long long> blockFirstGid_;  // first global id of each output block
  std::vector<int> blockSize_;
  std::vector<double> x0_;  // reference positions by gid-1 (rank 0)
  // FE part of the output (rank 0): node ids in output order, their reference positions, the
  // element ids of each FE block in output order.
  std::vector<long long> feNodeOrder_;
  std::vector<double> feX0_;
  std::vector<std::vector<long long>> feElementIds_;
  int feBlocks_ = 0;
  size_t feIndex(long long gid) const {
    return size_t(std::lower_bound(feNodeOrder_.begin(), feNodeOrder_.end(), gid) -
                  feNodeOrder_.begin());
  }
};

}  // namespace shrike

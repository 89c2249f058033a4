// Errors that reach the user. Every message names the input (file, parameter list path,
// parameter, value) and what would have been valid; main() maps them to a non-zero exit.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace shrike {

// Bad user input: XML, parameters, meshes. Never a program bug.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that cannot go on (NaN, collapsed time step, lost particle, failed write).
// `allRanks`: every rank throws it at the same point (the ranks agreed on it with a reduction,
// core/Fault.hpp), so the run can write a last frame and exit cleanly without MPI_Abort.
class RunError : public std::runtime_error {
 public:
  explicit RunError(const std::string& what, bool allRanks = false)
      : std::runtime_error(what), allRanks_(allRanks) {}
  bool allRanks() const { return allRanks_; }

 private:
  bool allRanks_ = false;
};

// Edit distance, used to suggest the closest valid name for a misspelled one.
int editDistance(const std::string& a, const std::string& b);

// The closest of `choices` to `name` (case-insensitive), or "" when nothing is close.
std::string closestMatch(const std::string& name, const std::vector<std::string>& choices);

// "'a', 'b', 'c'"
std::string joinQuoted(const std::vector<std::string>& items);

}  // namespace shrike

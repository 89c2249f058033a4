#include "modules/fem/FeSolver.hpp"

#include "core/io/Checkpoint.hpp"

namespace shrike {

void FeSolver::saveState(StateWriter& w, const Model&) const {
  w.rankValues("hourglass", hourglass_.words());
}
void FeSolver::loadState(const StateReader& r, Model&) {
  hourglass_ = ExactSum::fromWords(r.rankValues("hourglass"));
}

}  // namespace shrike

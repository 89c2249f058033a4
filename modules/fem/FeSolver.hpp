// What the hex8 and shell solvers share (theory.md §4.2, §4.3): the element step of the
// current state and this rank's accumulated hourglass work, which a checkpoint carries.
#pragma once

#include "core/Component.hpp"
#include "core/ExactSum.hpp"

namespace shrike {

class FeSolver : public Component {
 public:
  // Restart: this rank's share of the accumulated hourglass work.
  void saveState(StateWriter& w, const Model& model) const override;
  void loadState(const StateReader& r, Model& model) override;
  double hourglassEnergy() const { return hourglass_.value(); }  // this rank's

 protected:
  double dt_ = 1e30;    // element step of the current state (before the CFL factor)
  ExactSum hourglass_;  // this rank's accumulated hourglass work
};

}  // namespace shrike

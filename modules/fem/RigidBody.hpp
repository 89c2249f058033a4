// Rigid bodies (theory.md §4.4): a set of FE blocks moving as one body, either with a prescribed
// motion (translation, and rotation about an axis at a given rpm with an optional linear ramp)
// or free in 6 degrees of freedom (mass and inertia from the elements, Euler's equations).
// The forces on the body's nodes (contact) sum to its resultant force and moment, written to
// the time history. Every rank holds every rigid body whole and advances it identically.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/Component.hpp"

namespace shrike {

using Mat3 = std::array<std::array<double, 3>, 3>;

struct RigidBodyState {
  std::string name;
  bool prescribed = true;
  // Prescribed motion.
  std::array<double, 3> velocity{0, 0, 0};  // translation (mm/ms)
  std::array<double, 3> axis{1, 0, 0};      // unit rotation axis
  std::array<double, 3> center{0, 0, 0};    // a point of the axis at t = 0
  double omega = 0;                         // rad/ms after the ramp
  double ramp = 0;                          // ms
  // Free bodies: global directions in which the centre does not move, and global axes about
  // which the body does not turn (theory.md eq. (48b); LS-DYNA *MAT_RIGID CON1, CON2).
  std::array<bool, 3> fixedTranslation{false, false, false}, fixedRotation{false, false, false};
  // Mass properties (from the elements, at t = 0).
  double mass = 0;
  std::array<double, 3> com0{0, 0, 0};
  Mat3 inertia0{};  // about the centre of mass, in the initial frame
  // Free-body state: centre and its velocity at n-1/2, rotation R (body -> space), angular
  // momentum L at n-1/2.
  std::array<double, 3> com{0, 0, 0}, vcom{0, 0, 0}, L{0, 0, 0};
  Mat3 R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  // Resultant of the node forces at t^n (summed over ranks), about the centre of mass.
  std::array<double, 3> force{0, 0, 0}, moment{0, 0, 0};
  double externalWork = 0;  // prescribed bodies: work done by the drive
  double kinetic = 0;       // free bodies: at t^n
  // Free bodies: the momentum at t^n, from the extrapolated velocity (as the kinetic energy and
  // the nodes' momentum; v^{n-1/2} lags it by half a step's impulse while forces act).
  std::array<double, 3> momentum{0, 0, 0};
};

// Where a body is at time t: a point X of the reference (t = 0) placement is at c + R (X - c0).
// Prescribed bodies at any t; a free body at its latest state (t^n after a step).
struct RigidPose {
  Mat3 R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<double, 3> c{0, 0, 0}, c0{0, 0, 0};
};
RigidPose rigidPose(const RigidBodyState& b, double t);

class RigidBodies : public Component {
 public:
  std::string name() const override { return "rigid bodies"; }
  std::vector<Phase> phases() const override { return {Phase::Constraints}; }
  bool runStage(Phase phase, int stage, Model& model, Collective& c) override;
  void addSums(const Model& model, LocalSums& s) const override;
  void saveState(StateWriter& w, const Model& model) const override;
  void loadState(const StateReader& r, Model& model) override;

  // Adds a body; returns its index (nodes and element blocks refer to it by this index).
  int add(const RigidBodyState& b);
  // Mass properties of body b from its element blocks (call after they are built).
  void computeMassProperties(Model& model, int b);
  RigidBodyState& body(int b) { return bodies_[size_t(b)]; }
  const std::vector<RigidBodyState>& bodies() const { return bodies_; }

  // The stages' work (public: CUDA takes no device lambda in a private member).
  std::vector<ExactSum> resultantTerms(Model& model);
  std::vector<ExactSum> advance(Model& model, const std::vector<ExactSum>& sums);

 private:
  std::vector<RigidBodyState> bodies_;
};

RigidBodies& rigidBodies(Model& model);

}  // namespace shrike

// The shell solver: one component for every deformable SHELL4 block (Belytschko-Lin-Tsay,
// theory.md §4.3). In the forces phase, per element at x^n with v^{n-1/2}, w^{n-1/2}: the
// co-rotational frame, the membrane, curvature and transverse-shear rates, the plane-stress
// update at each through-thickness point (stresses kept in the co-rotational frame), the
// resultants, the nodal forces and moments, the Belytschko-Tsay viscous hourglass forces
// (membrane, out-of-plane and rotational modes), the internal energy and the element time step.
#pragma once

#include <vector>

#include "modules/fem/FeSolver.hpp"
#include "modules/fem/Shell4.hpp"

namespace shrike {

struct ShellOptions {
  double cfl = 0.9;
  double shearFactor = 5.0 / 6.0;  // transverse shear correction
};

class ShellSolver : public FeSolver {
 public:
  explicit ShellSolver(const ShellOptions& o) : opt_(o) {}
  std::string name() const override { return "FE shells"; }
  std::vector<Phase> phases() const override { return {Phase::Forces}; }
  void run(Phase phase, Model& model) override;
  double stableTimeStep(const Model& model) const override;
  std::string timeStepItem(const Model& model) const override;
  void addSums(const Model& model, LocalSums& s) const override;
  bool preload() const override { return true; }
  void afterPreload(Model& model) override;

  void computeForces(Model& model);
  void addErodedSums(const Model& model, LocalSums& s) const;  // public: a kernel (STYLE.md)

 private:
  ShellOptions opt_;
};

ShellSolver& shellSolver(Model& model);

}  // namespace shrike

// The hex8 solver: one component for every deformable hex8 block (theory.md §4.2). Phases:
//   rates     - strain rate and spin at the mid-step geometry, density from the new volume,
//               first half of the energy increment
//   materials - bulk viscosity, the material update (shared library), second half of the energy
//   forces    - nodal forces from the stress, Flanagan-Belytschko viscous hourglass forces
// and the element time step (characteristic length V / A_max, with the bulk viscosity).
#pragma once

#include <vector>

#include "modules/fem/FeSolver.hpp"

namespace shrike {

struct SolidOptions {
  double linearQ = 0.06;    // bulk viscosity, linear coefficient (LS-DYNA Q2)
  double quadraticQ = 1.5;  // quadratic coefficient (LS-DYNA Q1)
  double cfl = 0.9;
  double erosionStep = 0;  // erode elements whose step falls below this (ms); 0: never
};

class SolidSolver : public FeSolver {
 public:
  explicit SolidSolver(const SolidOptions& o) : opt_(o) {}
  std::string name() const override { return "FE solids"; }
  std::vector<Phase> phases() const override {
    return {Phase::Rates, Phase::Materials, Phase::Forces};
  }
  void run(Phase phase, Model& model) override;
  double stableTimeStep(const Model& model) const override;
  std::string timeStepItem(const Model& model) const override;
  void addSums(const Model& model, LocalSums& s) const override;
  bool preload() const override { return true; }
  void afterPreload(Model& model) override;

  void computeRates(Model& model);
  void updateMaterials(Model& model);
  void computeForces(Model& model);

 private:
  SolidOptions opt_;
  // Per block: the volume gradient B_a at x^n (24 values per element), computed in the rates
  // phase and reused by the forces phase of the same step (the geometry does not change).
  std::vector<Hex8GradientView> gradient_;
};

SolidSolver& solidSolver(Model& model);

}  // namespace shrike

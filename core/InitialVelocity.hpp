// A part's initial velocity field (issue 19 §3, as LS-DYNA's *INITIAL_VELOCITY_GENERATION and
// *INITIAL_VELOCITY_NODE): the optional sublist 'Initial Velocity Field' of the SPH, solid and
// shell parts adds to the part's uniform 'Initial Velocity' (and, for FE parts, its rotation)
//   Radial:    s (x - c) / |x - c|          (s > 0 away from c, < 0 towards it; 0 at c)
//   Linear:    L (x - c)                    (the rows of L are 'Gradient X', 'Gradient Y', ...)
//   Rotation:  omega x (x - c)
//   Variables: three nodal variables of the mesh file at one of its time steps.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/Parameters.hpp"

namespace shrike {

struct Model;

// Declares the sublist 'Initial Velocity Field' in a part's spec.
void addInitialVelocityFieldSpec(Spec& s);

class InitialVelocityField {
 public:
  // The field of the part `part` (its Params); `fromMesh`: its items are nodes of the model's
  // mesh (a part read from a block), which 'Variables' needs. InputError naming the parameter
  // for a parameter of another Type, a missing variable or step, a generated part with
  // 'Variables'.
  InitialVelocityField(const Params& part, const Model& model, bool fromMesh);
  bool active() const { return type_ != Type::None; }
  // The field's velocity (mm/ms) at x (mm), for node `node` of the model's mesh (-1: generated).
  std::array<double, 3> at(const std::array<double, 3>& x, int node) const;
  // The field's uniform spin (rad/ms): omega for 'Rotation', the axial vector of the gradient's
  // antisymmetric part for 'Linear', 0 otherwise (shell nodes turn with it).
  std::array<double, 3> spin() const;

 private:
  enum class Type { None, Radial, Linear, Rotation, Variables };
  Type type_ = Type::None;
  std::array<double, 3> c_{}, w_{};
  std::array<std::array<double, 3>, 3> L_{};
  double speed_ = 0;
  std::vector<std::vector<double>> values_;  // Variables: [component][mesh node]
};

}  // namespace shrike

// A part's initial material state from element variables of the mesh file (issue 19 §3): the
// optional sublist 'Initial State Fields' of the SPH, solid and shell parts names variables of
// the part's block that hold, element by element (particle by particle), the density (SPH
// parts), the specific internal energy and the equivalent plastic strain at the start. A
// previous run's results (DENSITY, INTERNAL_ENERGY, PLASTIC_STRAIN) are such a file.
#pragma once

#include <string>
#include <vector>

#include "core/Parameters.hpp"

namespace shrike {

struct Model;

// Declares the sublist 'Initial State Fields' in a part's spec; `density`: the part takes a
// density field (SPH parts: a particle's mass is then that density times its volume).
void addInitialStateFieldsSpec(Spec& s, bool density);

class InitialStateFields {
 public:
  // The fields of part `part` read from block `meshBlock` of the model's mesh (an index into
  // model.mesh.blocks; -1 for a generated part, which the fields refuse). InputError naming the
  // parameter for a missing variable, block or step, a generated or rigid part, or a value out
  // of range (naming the element by its id).
  InitialStateFields(const Params& part, const Model& model, int meshBlock, bool rigid);
  bool active() const { return !rho_.empty() || !e_.empty() || !epsp_.empty(); }
  bool hasDensity() const { return !rho_.empty(); }
  bool hasEnergy() const { return !e_.empty(); }
  bool hasPlasticStrain() const { return !epsp_.empty(); }
  // The values of element `e` of the block (its position in the block).
  double density(int e) const { return rho_[size_t(e)]; }
  double energy(int e) const { return e_[size_t(e)]; }
  double plasticStrain(int e) const { return epsp_[size_t(e)]; }

 private:
  std::vector<double> rho_, e_, epsp_;
};

}  // namespace shrike

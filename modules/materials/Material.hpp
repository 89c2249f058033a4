// A material: density, an equation of state and a strength model, shared by SPH particles
// and FE integration points (theory.md §3).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/Registry.hpp"
#include "modules/materials/Eos.hpp"
#include "modules/materials/MaterialPoints.hpp"
#include "modules/materials/YieldLaws.hpp"

namespace shrike {

// The constants of the plane-stress update of shell layers (theory.md §4.3): elastic E, nu
// and, for plastic models, linear isotropic hardening sigma_y = sy0 + H epsp or (johnsonCook)
// the Johnson-Cook law `law`, with its damage `damage` (theory.md eqs. (58)-(62)).
struct PlaneStressConstants {
  double E = 0, nu = 0;
  bool plastic = false;
  double sy0 = 0, H = 0;
  bool tabulated = false;  // piecewise-linear hardening `table` instead of sy0, H
  TabulatedHardening table;
  bool johnsonCook = false;
  JohnsonCookLaw law;
  JohnsonCookDamage damage;
};

class Material {
 public:
  static constexpr const char* kKind = "Material";
  explicit Material(const Params& p);
  virtual ~Material() = default;

  // Declares what every material has (density, EOS, erosion); models add their own.
  static Spec baseSpec(bool eosRequired, bool strength);

  // Advances the deviatoric stress and plastic state over dt (Jaumann rate, return mapping),
  // then pressure and sound speed from the EOS, then erosion (theory.md §3), at the points of
  // `pts` (all of this material, `id`: MaterialLibrary::update selects them).
  void update(const MaterialPoints& pts, int id, double dt) const;

  const std::string& name() const { return name_; }
  double density() const { return rho0_; }
  double shearModulus() const { return G_; }
  double bulkModulus() const;
  const Eos& eos() const { return *eos_; }
  bool rigid() const { return rigid_; }
  bool hasStrength() const { return G_ > 0; }
  // Longitudinal wave speed at the reference state (time step, contact stiffness).
  double referenceWaveSpeed() const;
  double erosionStrain() const { return erosionStrain_; }
  // True when points fail by accumulated damage (Johnson-Cook with D1..D5, theory.md §3.3).
  bool hasDamage() const { return damage_; }
  // Takes the failure criteria away (erosion strain, failure at damage 1; the damage still
  // accumulates): the material of particles converted from failed elements, which do not fail
  // again (theory.md §4.6).
  void disableFailure(const std::string& name) {
    erosionStrain_ = 0, damage_ = false, name_ = name;
  }
  // The plane-stress form of this model for shells; false when it has none (fluids, rigid).
  virtual bool planeStress(PlaneStressConstants&) const { return false; }
  // The temperature its points start at (K; theory.md eq. (26b)): the room temperature of the
  // models that track one (Johnson-Cook), 0 for the others (no temperature).
  virtual double initialTemperature() const { return 0; }

 protected:
  // The deviatoric update of this model at the points of material `id`.
  virtual void updateDeviator(const MaterialPoints& pts, int id, double dt) const {}
  // E and nu from the shear and bulk moduli (models with Young's modulus and Poisson's ratio).
  void elasticConstants(PlaneStressConstants& c) const {
    c.E = 9 * K_ * G_ / (3 * K_ + G_);
    c.nu = (3 * K_ - 2 * G_) / (2 * (3 * K_ + G_));
  }

  std::string name_;
  double rho0_ = 0;
  double G_ = 0;  // shear modulus (0: fluid)
  double K_ = 0;  // bulk modulus of the default linear EOS (solids without an EOS)
  double erosionStrain_ = 0;
  double pressureCutoff_ = -1e30;  // GPa; below -1e29: none
  bool rigid_ = false;
  bool damage_ = false;  // points fail at damage 1 (the model accumulates pts.damage)
  std::unique_ptr<Eos> eos_;
};

// Every material of the input, by name and by id (the index used in item views).
class MaterialLibrary {
 public:
  explicit MaterialLibrary(const Params& materials);
  int id(const std::string& name, const Params& where) const;  // InputError when unknown
  const Material& operator[](int id) const { return *materials_[size_t(id)]; }
  int size() const { return int(materials_.size()); }
  // Material `id` without its failure criteria (Material::disableFailure), added on first use.
  int withoutFailure(int id);
  // Every point of `pts` advanced by its own material: each material runs over its own points
  // only (a selection built by a scan when the points have several materials).
  void update(const MaterialPoints& pts, double dt) const;

 private:
  mutable IntView selection_;  // the points of one material (update), kept
  std::vector<std::unique_ptr<Material>> materials_;
  std::vector<Params> params_;               // each material's input
  std::vector<std::pair<int, int>> noFail_;  // (material, its copy without failure)
};

// The library of the model's input, built on first use.
struct Model;
MaterialLibrary& materials(Model& model);

}  // namespace shrike

// Equations of state p(rho, e) and their sound speed (theory.md §3.1).
#pragma once

#include "core/Registry.hpp"
#include "modules/materials/MaterialPoints.hpp"

namespace shrike {

class Eos {
 public:
  static constexpr const char* kKind = "EOS";
  virtual ~Eos() = default;
  // Reference density rho0 is the material's; it is handed over before any evaluation.
  void setReferenceDensity(double rho0) { rho0_ = rho0; }
  double referenceDensity() const { return rho0_; }
  // p and the bulk sound speed c at the points of material `id`.
  virtual void evaluate(const MaterialPoints& pts, int id) const = 0;
  // Pressure and sound speed at one state, on the host (tests, the Hugoniot check).
  virtual void pointValue(double rho, double e, double& p, double& c) const = 0;
  // The specific internal energy items of this material start with.
  virtual double initialEnergy() const { return 0; }
  // The sound speed at the reference state (time-step estimates, contact stiffness).
  double referenceSoundSpeed() const {
    double p, c;
    pointValue(rho0_, 0, p, c);
    return c;
  }

 protected:
  double rho0_ = 0;
};

}  // namespace shrike

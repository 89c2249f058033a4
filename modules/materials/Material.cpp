#include "modules/materials/Material.hpp"

#include <cmath>
#include <cstdio>

#include "core/Error.hpp"
#include "core/Model.hpp"
#include "modules/materials/Tensor.hpp"

namespace shrike {

namespace {

// The pressure of solids given without an EOS: p = K (rho/rho0 - 1) (theory.md eq. 22, C1 = K).
class LinearBulk : public Eos {
 public:
  explicit LinearBulk(double K) : K_(K) {}
  void evaluate(const MaterialPoints& pts, int id) const override {
    const double K = K_, rho0 = rho0_;
    auto idx = pts.index;
    auto rho = pts.rho;
    auto p = pts.p;
    auto c = pts.c;
    Kokkos::parallel_for(
        "shrike::eos_linear_bulk", RangePolicy(0, pts.count), KOKKOS_LAMBDA(int sel) {
          const int i = selectedPoint(idx, sel);
          p(i) = K * (rho(i) / rho0 - 1);
          c(i) = kmath::sqrt(K / rho(i));
        });
  }
  void pointValue(double rho, double, double& p, double& c) const override {
    p = K_ * (rho / rho0_ - 1);
    c = std::sqrt(K_ / rho);
  }

 private:
  double K_;
};

}  // namespace

Spec Material::baseSpec(bool eosRequired, bool strength) {
  Spec s;
  s.realRequired("Density", "kg/mm^3", "reference (initial) density rho0").positive();
  s.real("Pressure Cutoff", -1e30, "GPa",
         "the pressure never falls below this (LS-DYNA *MAT_NULL PC): 0 lets a fluid cavitate "
         "instead of carrying tension; the default keeps the EOS's tension branch")
      .max(0);
  s.component("EOS", "EOS",
              eosRequired ? "the equation of state p(rho, e)"
                          : "the equation of state p(rho, e); without one, p = K (rho/rho0 - 1) "
                            "with K from the elastic constants",
              eosRequired);
  if (strength)
    s.real("Erosion Plastic Strain", 0, "",
           "items whose plastic strain reaches this fail and are eroded (0: never)")
        .nonNegative();
  return s;
}

namespace {
Spec elasticSpec(bool eosRequired) {
  Spec s = Material::baseSpec(eosRequired, true);
  s.realRequired("Young's Modulus", "GPa", "Young's modulus E").positive();
  s.realRequired("Poisson's Ratio", "", "Poisson's ratio nu").min(-1, true).max(0.5, true);
  return s;
}
}  // namespace

Material::Material(const Params& p) : name_(p.name()), rho0_(p.real("Density")) {
  if (p.has("Young's Modulus")) {
    const double E = p.real("Young's Modulus"), nu = p.real("Poisson's Ratio");
    G_ = E / (2 * (1 + nu));
    K_ = E / (3 * (1 - 2 * nu));
  }
  if (p.has("Erosion Plastic Strain")) erosionStrain_ = p.real("Erosion Plastic Strain");
  if (p.has("Pressure Cutoff")) pressureCutoff_ = p.real("Pressure Cutoff");
  if (p.hasSublist("EOS"))
    eos_ = Factory<Eos>::create(p.sublist("EOS"));
  else if (K_ > 0)
    eos_ = std::make_unique<LinearBulk>(K_);
  else
    p.fail("this material needs an 'EOS' sublist");
  eos_->setReferenceDensity(rho0_);
}

double Material::bulkModulus() const {
  if (K_ > 0) return K_;
  const double c = eos_->referenceSoundSpeed();
  return rho0_ * c * c;
}

double Material::referenceWaveSpeed() const {
  const double c = eos_->referenceSoundSpeed();
  return std::sqrt(c * c + 4 * G_ / (3 * rho0_));
}

void Material::update(const MaterialPoints& pts, int id, double dt) const {
  // The pressure first: it depends on rho and e only, and the damage of the deviator update
  // reads it (the triaxiality at the end of the step, theory.md eq. (58)).
  eos_->evaluate(pts, id);
  if (pressureCutoff_ > -1e29) {
    const double pc = pressureCutoff_;
    auto idx = pts.index;
    auto p = pts.p;
    Kokkos::parallel_for(
        "shrike::material_pressure_cutoff", RangePolicy(0, pts.count), KOKKOS_LAMBDA(int sel) {
          const int i = selectedPoint(idx, sel);
          if (p(i) < pc) p(i) = pc;
        });
  }
  if (G_ > 0 && dt > 0) updateDeviator(pts, id, dt);
  // The sound speed of a solid is the longitudinal one: the bulk c plus the shear stiffness.
  if (G_ > 0) {
    const double G = G_;
    auto idx = pts.index;
    auto rho = pts.rho;
    auto c = pts.c;
    Kokkos::parallel_for(
        "shrike::material_wave_speed", RangePolicy(0, pts.count), KOKKOS_LAMBDA(int sel) {
          const int i = selectedPoint(idx, sel);
          c(i) = kmath::sqrt(c(i) * c(i) + 4 * G / (3 * rho(i)));
        });
  }
  // Failure (theory.md §3.3): at the erosion strain, or at damage 1 (eq. (61)).
  if (erosionStrain_ > 0 || damage_) {
    const double lim = erosionStrain_ > 0 ? erosionStrain_ : 1e300;
    const bool byDamage = damage_;
    auto idx = pts.index;
    auto st = pts.status;
    auto ep = pts.epsp;
    auto dmg = pts.damage;
    auto S = pts.S;
    Kokkos::parallel_for(
        "shrike::material_erosion", RangePolicy(0, pts.count), KOKKOS_LAMBDA(int sel) {
          const int i = selectedPoint(idx, sel);
          if (st(i) != 0) return;
          if (ep(i) < lim && !(byDamage && dmg(i) >= 1)) return;
          st(i) = 1;
          for (int k = 0; k < 6; ++k) S(i, k) = 0;
        });
  }
}

// --------------------------------------------------------------------- strength models ---

namespace {

class Fluid : public Material {
 public:
  static Spec spec() { return baseSpec(true, false); }
  explicit Fluid(const Params& p) : Material(p) {}
};
SHRIKE_REGISTER(Material, Fluid, "Fluid",
                "No shear strength (the paper's gas-dynamic model): sigma = -p I, p from the EOS.")

struct NoDamage {
  bool on = false;
  template <class Yield>
  KOKKOS_INLINE_FUNCTION double increment(const Yield&, double, double, double, double,
                                          double) const {
    return 0;
  }
};

// Deviator update of a model with yield function sy(epsp, rate): trial by the Jaumann rate,
// then radial return to the yield surface (theory.md eqs. 27, 25); with damage, the damage
// increment of the plastic increment at the returned stress (theory.md eq. (58)).
template <class Yield, class Damage>
void returnMapping(const MaterialPoints& pts, int id, double dt, double G, const Yield& yield,
                   const Damage& damage, const char* label) {
  auto idx = pts.index;
  auto st = pts.status;
  auto S = pts.S;
  auto D = pts.D;
  auto W = pts.W;
  auto ep = pts.epsp;
  auto p = pts.p;
  auto dmg = pts.damage;
  auto rho = pts.rho;
  auto T = pts.T;
  const bool withT = T.extent(0) > 0;
  Kokkos::parallel_for(
      label, RangePolicy(0, pts.count), KOKKOS_LAMBDA(int sel) {
        const int i = selectedPoint(idx, sel);
        if (st(i) != 0) return;
        // Thermal softening (1 for laws without it), at the temperature of time n.
        const double Tn = withT ? T(i) : 0.0;
        const double th = yield.thermal(Tn);
        double s[6], d[6], w[3];
        for (int k = 0; k < 6; ++k) s[k] = S(i, k), d[k] = D(i, k);
        for (int k = 0; k < 3; ++k) w[k] = W(i, k);
        elasticTrial(s, d, w, G, dt);
        const double q = vonMises(s);
        const double tr = (d[0] + d[1] + d[2]) / 3;
        double dd[6] = {d[0] - tr, d[1] - tr, d[2] - tr, d[3], d[4], d[5]};
        const double rate = kmath::sqrt(2.0 / 3.0 * ddotSym(dd, dd));
        double dep = 0;
        if (yield.plastic && q > th * yield(ep(i), rate)) {
          // Solve q - 3 G dep = sy(ep + dep) by Newton (one step is exact for linear hardening).
          for (int it = 0; it < 20; ++it) {
            const double f = q - 3 * G * dep - th * yield(ep(i) + dep, rate);
            const double df = -3 * G - th * yield.slope(ep(i) + dep, rate);
            const double step = -f / df;
            dep += step;
            if (dep < 0) dep = 0;
            if (kmath::fabs(step) <= 1e-12 * (1 + dep)) break;
          }
          const double left = q - 3 * G * dep;
          // 0 at and above the melt (th = 0), exactly: there q - 3 G dep is only the rounding
          // of the Newton step (a fused multiply-add leaves 1e-16 q).
          const double scale = (left > 0 && th > 0) ? left / q : 0.0;
          for (int k = 0; k < 6; ++k) s[k] *= scale;
          ep(i) += dep;
          // theory.md eq. (58), with the pressure of this step (the EOS ran first); held at 1,
          // failure (one step past ε_f can add orders of magnitude at the EFMIN floor).
          if (damage.on) {
            const double dn = dmg(i) + damage.increment(yield, dep, scale * q, p(i), rate, Tn);
            dmg(i) = dn < 1 ? dn : 1.0;
          }
          // theory.md eq. (26b): the share chi of the plastic work at the returned flow stress.
          if (withT) T(i) += yield.heating(scale * q, dep, rho(i));
        }
        for (int k = 0; k < 6; ++k) S(i, k) = s[k];
      });
}

struct NoYield {
  bool plastic = false;
  KOKKOS_INLINE_FUNCTION double thermal(double) const { return 1; }
  KOKKOS_INLINE_FUNCTION double heating(double, double, double) const { return 0; }
  KOKKOS_INLINE_FUNCTION double operator()(double, double) const { return 1e300; }
  KOKKOS_INLINE_FUNCTION double slope(double, double) const { return 0; }
};

class Elastic : public Material {
 public:
  static Spec spec() { return elasticSpec(false); }
  explicit Elastic(const Params& p) : Material(p) {}
  bool planeStress(PlaneStressConstants& c) const override {
    elasticConstants(c);
    return true;
  }

 protected:
  void updateDeviator(const MaterialPoints& pts, int id, double dt) const override {
    returnMapping(pts, id, dt, G_, NoYield{}, NoDamage{}, "shrike::material_elastic");
  }
};
SHRIKE_REGISTER(Material, Elastic, "Elastic",
                "Linear elastic (hypoelastic, Jaumann rate); pressure from the EOS or from the "
                "bulk modulus.")

struct LinearHardening {
  bool plastic = true;
  double sy0, H;
  KOKKOS_INLINE_FUNCTION double thermal(double) const { return 1; }
  KOKKOS_INLINE_FUNCTION double heating(double, double, double) const { return 0; }
  KOKKOS_INLINE_FUNCTION double operator()(double ep, double) const { return sy0 + H * ep; }
  KOKKOS_INLINE_FUNCTION double slope(double, double) const { return H; }
};

class ElasticPlastic : public Material {
 public:
  static Spec spec() {
    Spec s = elasticSpec(false);
    s.realRequired("Yield Stress", "GPa", "initial yield stress sigma_y0").positive();
    s.real("Tangent Modulus", 0, "GPa", "slope Et of the uniaxial stress-strain curve after yield")
        .nonNegative();
    return s;
  }
  explicit ElasticPlastic(const Params& p) : Material(p) {
    const double E = p.real("Young's Modulus"), Et = p.real("Tangent Modulus");
    if (Et >= E)
      p.fail("'Tangent Modulus' (" + std::to_string(Et) +
             ") must be smaller than 'Young's Modulus' (" + std::to_string(E) + ")");
    law_ = {true, p.real("Yield Stress"), E * Et / (E - Et)};
  }
  bool planeStress(PlaneStressConstants& c) const override {
    elasticConstants(c);
    c.plastic = true, c.sy0 = law_.sy0, c.H = law_.H;
    return true;
  }

 protected:
  void updateDeviator(const MaterialPoints& pts, int id, double dt) const override {
    returnMapping(pts, id, dt, G_, law_, NoDamage{}, "shrike::material_elastic_plastic");
  }

 private:
  LinearHardening law_;
};
SHRIKE_REGISTER(Material, ElasticPlastic, "Elastic-Plastic",
                "Von Mises plasticity with linear isotropic hardening, radial return (LS-DYNA "
                "*MAT_PLASTIC_KINEMATIC with beta = 1; theory.md eq. 25).")

class PiecewiseLinearPlastic : public Material {
 public:
  static Spec spec() {
    Spec s = elasticSpec(false);
    s.reals("Plastic Strains", {}, "",
            "effective plastic strains ep_k of the hardening curve's points: the first 0, then "
            "increasing (at most 64 points)")
        .nonNegative();
    s.reals("Yield Stresses", {}, "GPa",
            "the yield stresses sy_k at those strains, not decreasing (the curve is "
            "extrapolated past its last point along its last segment)")
        .positive();
    return s;
  }
  explicit PiecewiseLinearPlastic(const Params& p) : Material(p) {
    const auto ep = p.reals("Plastic Strains"), sy = p.reals("Yield Stresses");
    if (ep.size() != sy.size())
      p.fail("'Plastic Strains' has " + std::to_string(ep.size()) +
             " values but 'Yield Stresses' " + std::to_string(sy.size()) +
             ": one stress for each strain");
    if (ep.size() < 2 || ep.size() > size_t(TabulatedHardening::kMaxPoints))
      p.fail("the hardening curve needs 2 to " + std::to_string(TabulatedHardening::kMaxPoints) +
             " points, it has " + std::to_string(ep.size()));
    if (ep[0] != 0)
      p.fail("the hardening curve must start at plastic strain 0 (its first point is at " +
             std::to_string(ep[0]) + ")");
    law_.n = int(ep.size());
    for (size_t k = 0; k < ep.size(); ++k) {
      if (k > 0 && !(ep[k] > ep[k - 1]))
        p.fail("'Plastic Strains' must increase: point " + std::to_string(k + 1) + " (" +
               std::to_string(ep[k]) + ") is not above point " + std::to_string(k) + " (" +
               std::to_string(ep[k - 1]) + ")");
      if (k > 0 && sy[k] < sy[k - 1])
        p.fail("'Yield Stresses' must not decrease (softening is not supported): point " +
               std::to_string(k + 1) + " (" + std::to_string(sy[k]) + " GPa) is below point " +
               std::to_string(k) + " (" + std::to_string(sy[k - 1]) + " GPa)");
      law_.ep[k] = ep[k], law_.sy[k] = sy[k];
    }
  }
  bool planeStress(PlaneStressConstants& c) const override {
    elasticConstants(c);
    c.plastic = true, c.tabulated = true, c.table = law_;
    return true;
  }

 protected:
  void updateDeviator(const MaterialPoints& pts, int id, double dt) const override {
    returnMapping(pts, id, dt, G_, law_, NoDamage{}, "shrike::material_piecewise_plastic");
  }

 private:
  TabulatedHardening law_;
};
SHRIKE_REGISTER(Material, PiecewiseLinearPlastic, "Piecewise-Linear Plastic",
                "Von Mises plasticity with isotropic hardening along a piecewise-linear curve "
                "sy(ep), radial return (LS-DYNA *MAT_PIECEWISE_LINEAR_PLASTICITY with its curve; "
                "theory.md eq. 25b); shells use the plane-stress form of the same law.")

class JohnsonCook : public Material {
 public:
  static Spec spec() {
    Spec s = elasticSpec(false);
    s.realRequired("A", "GPa", "yield stress A").positive();
    s.real("B", 0, "GPa", "hardening modulus B").nonNegative();
    s.real("N", 1, "", "hardening exponent n").positive();
    s.real("C", 0, "", "strain-rate coefficient C").nonNegative();
    s.real("Reference Strain Rate", 1e-3, "1/ms", "reference strain rate (1e-3 1/ms = 1/s)")
        .positive();
    s.real("M", 1, "", "thermal softening exponent m of (1 - T*^m)").positive();
    s.real("Melt Temperature", 0, "K",
           "melting temperature T_melt of T* = (T - T_room)/(T_melt - T_room) (theory.md eq. "
           "26a); 0: no thermal softening")
        .nonNegative();
    s.real("Room Temperature", 293, "K",
           "room temperature T_room: every point starts at it (theory.md eq. 26b)")
        .positive();
    s.real("Specific Heat", 0, "J/(kg K)",
           "specific heat c_p: the plastic work heats a point by dT = chi sy dep / (rho c_p) "
           "(theory.md eq. 26b); 0: the temperature stays at T_room. Needed with 'Melt "
           "Temperature'")
        .nonNegative();
    s.real("Taylor-Quinney", 0.9, "",
           "Taylor-Quinney factor chi, the share of the plastic work that turns into heat "
           "(theory.md eq. 26b; 0.9 for most metals); the rest is stored in the material")
        .min(0)
        .max(1);
    // Damage (theory.md §3.3, eqs. (58)-(62)); LS-DYNA *MAT_JOHNSON_COOK D1-D5, EFMIN.
    s.real("D1", 0, "",
           "damage constant D1 of the failure strain ef = [D1 + D2 exp(D3 s*)][1 + D4 ln "
           "rate*][1 + D5 T*] (theory.md eq. (59)); D1 = ... = D5 = 0: no damage");
    s.real("D2", 0, "", "damage constant D2 (multiplies exp(D3 s*), s* = -p/q the triaxiality)");
    s.real("D3", 0, "", "damage constant D3 (triaxiality exponent; negative for metals)");
    s.real("D4", 0, "", "damage constant D4 (strain rate, with the 'Reference Strain Rate')");
    s.real("D5", 0, "", "damage constant D5 (temperature; needs 'Melt Temperature')");
    s.real("Minimum Failure Strain", 1e-6, "",
           "floor of the failure strain ef (LS-DYNA EFMIN): where the formula gives less (high "
           "triaxiality beyond the checked range s* in [-2/3, 2/3]), ef is this")
        .positive();
    return s;
  }
  explicit JohnsonCook(const Params& p) : Material(p) {
    law_ = {true,        p.real("A"), p.real("B"),
            p.real("N"), p.real("C"), p.real("Reference Strain Rate")};
    law_.troom = p.real("Room Temperature"), law_.cp = p.real("Specific Heat");
    law_.chi = p.real("Taylor-Quinney");
    if (p.real("Melt Temperature") > 0) {
      if (!(p.real("Specific Heat") > 0))
        p.fail(
            "'Melt Temperature' needs a positive 'Specific Heat' (the plastic work heats a "
            "point by chi sy dep / (rho c_p); without it the temperature never rises and "
            "'Melt Temperature' would have no effect)");
      if (!(p.real("Melt Temperature") > p.real("Room Temperature")))
        p.fail("'Melt Temperature' (" + std::to_string(p.real("Melt Temperature")) +
               ") must exceed 'Room Temperature' (" + std::to_string(p.real("Room Temperature")) +
               ")");
      law_.m = p.real("M"), law_.tmelt = p.real("Melt Temperature");
    }
    readDamage(p);
  }
  bool planeStress(PlaneStressConstants& c) const override {
    elasticConstants(c);
    c.plastic = true, c.johnsonCook = true, c.law = law_, c.damage = damageLaw_;
    return true;
  }
  double initialTemperature() const override { return law_.troom; }

 protected:
  void updateDeviator(const MaterialPoints& pts, int id, double dt) const override {
    if (damageLaw_.on)
      returnMapping(pts, id, dt, G_, law_, damageLaw_, "shrike::material_johnson_cook_damage");
    else
      returnMapping(pts, id, dt, G_, law_, NoDamage{}, "shrike::material_johnson_cook");
  }

 private:
  // The damage constants, refused when they give ef <= 0 where the model is used (theory.md
  // eq. (62)): D1 + D2 exp(D3 s*) > 0 for s* in [-2/3, 2/3] (every plane-stress state, from
  // equibiaxial compression to equibiaxial tension; monotonic in s*, so its two ends are
  // checked), 1 + D4 ln rate* > 0 for rate* up to 1e6 and 1 + D5 T* > 0 for T* in [0, 1].
  void readDamage(const Params& p) {
    JohnsonCookDamage& d = damageLaw_;
    d.d1 = p.real("D1"), d.d2 = p.real("D2"), d.d3 = p.real("D3");
    d.d4 = p.real("D4"), d.d5 = p.real("D5");
    d.efmin = p.real("Minimum Failure Strain");
    d.on = d.d1 != 0 || d.d2 != 0 || d.d3 != 0 || d.d4 != 0 || d.d5 != 0;
    if (!d.on) return;
    damage_ = true;
    auto num = [](double v) {
      char b[32];
      std::snprintf(b, sizeof b, "%g", v);
      return std::string(b);
    };
    const std::string consts = "D1 = " + num(d.d1) + ", D2 = " + num(d.d2) + ", D3 = " + num(d.d3);
    for (double ts : {-2.0 / 3.0, 2.0 / 3.0}) {
      const double ef = d.d1 + d.d2 * std::exp(d.d3 * ts);
      if (!(ef > 0))
        p.fail("Johnson-Cook damage: the failure strain D1 + D2 exp(D3 s*) = " + num(ef) +
               " is not positive at the triaxiality s* = " + (ts < 0 ? "-2/3" : "2/3") + " (" +
               consts +
               "): 'D1', 'D2' and 'D3' must give a positive failure strain for s* in "
               "[-2/3, 2/3], the range of plane stress from equibiaxial compression to "
               "equibiaxial tension (theory.md eq. (62)); beyond it the 'Minimum Failure "
               "Strain' floor applies");
    }
    const double rateMax = 1e6;
    if (!(1 + d.d4 * std::log(rateMax) > 0))
      p.fail("Johnson-Cook damage: 'D4' = " + num(d.d4) +
             " makes the rate factor 1 + D4 ln "
             "rate* = " +
             num(1 + d.d4 * std::log(rateMax)) +
             " not positive at rate* = 1e6 "
             "(strain rate / 'Reference Strain Rate'): the failure strain must stay positive "
             "for rate* in [1, 1e6] (theory.md eq. (62)); D4 > " +
             num(-1 / std::log(rateMax)) + " is needed");
    if (d.d5 != 0 && !(law_.tmelt > 0))
      p.fail("Johnson-Cook damage: 'D5' = " + num(d.d5) +
             " needs 'Melt Temperature' and "
             "'Specific Heat' (the homologous temperature T* of 1 + D5 T*); give them, or D5 = 0");
    if (!(1 + d.d5 > 0))
      p.fail("Johnson-Cook damage: 'D5' = " + num(d.d5) +
             " makes the temperature factor 1 + D5 "
             "T* = " +
             num(1 + d.d5) +
             " not positive at the melt (T* = 1): the failure strain "
             "must stay positive for T* in [0, 1] (theory.md eq. (62)); D5 > -1 is needed");
  }
  JohnsonCookLaw law_;
  JohnsonCookDamage damageLaw_;
};
SHRIKE_REGISTER(
    Material, JohnsonCook, "Johnson-Cook",
    "Johnson-Cook viscoplasticity sigma_y = (A + B ep^n)(1 + C ln rate*)(1 - T*^m), "
    "radial return with a Newton solve for the plastic increment (theory.md eqs. 26, "
    "26a); the temperature raised by the Taylor-Quinney share of the plastic work "
    "(eq. 26b); no thermal softening without 'Melt Temperature'. Optional Johnson-Cook damage "
    "D = sum dep / ef, failure at D = 1 (D1-D5; theory.md eqs. (58)-(62)); shells "
    "use the plane-stress form of the same law.")

class Rigid : public Material {
 public:
  static Spec spec() {
    Spec s;
    s.realRequired("Density", "kg/mm^3", "density (mass and inertia of rigid parts)").positive();
    s.real("Young's Modulus", 210, "GPa", "used only for contact stiffness").positive();
    s.real("Poisson's Ratio", 0.3, "", "used only for contact stiffness")
        .min(-1, true)
        .max(0.5, true);
    return s;
  }
  explicit Rigid(const Params& p) : Material(p) { rigid_ = true; }
};
SHRIKE_REGISTER(Material, Rigid, "Rigid",
                "A non-deformable body (rigid FE parts): density, and elastic constants for the "
                "contact stiffness only.")

}  // namespace

// --------------------------------------------------------------------------- library ---

MaterialLibrary::MaterialLibrary(const Params& list) {
  for (const auto& name : list.sublistNames()) {
    params_.push_back(list.sublist(name));
    materials_.push_back(Factory<Material>::create(params_.back()));
  }
}

int MaterialLibrary::withoutFailure(int id) {
  for (const auto& [m, copy] : noFail_)
    if (m == id) return copy;
  auto copy = Factory<Material>::create(params_[size_t(id)]);
  copy->disableFailure(materials_[size_t(id)]->name() + " (converted: no failure)");
  materials_.push_back(std::move(copy));
  params_.push_back(params_[size_t(id)]);
  noFail_.emplace_back(id, size() - 1);
  return size() - 1;
}

void MaterialLibrary::update(const MaterialPoints& pts, double dt) const {
  if (pts.count == 0) return;
  auto mat = pts.material;
  int lo = 0, hi = 0;
  Kokkos::parallel_reduce(
      "shrike::material_ids", RangePolicy(0, pts.count),
      KOKKOS_LAMBDA(int i, int& mn, int& mx) {
        mn = mat(i) < mn ? mat(i) : mn;
        mx = mat(i) > mx ? mat(i) : mx;
      },
      Kokkos::Min<int>(lo), Kokkos::Max<int>(hi));
  if (lo == hi) return materials_[size_t(lo)]->update(pts, lo, dt);  // one material: all points
  if (int(selection_.extent(0)) < pts.count)
    selection_ = IntView("materials.selection", size_t(pts.count));
  auto sel = selection_;
  for (int id = lo; id <= hi; ++id) {
    int n = 0;
    Kokkos::parallel_scan(
        "shrike::material_select", RangePolicy(0, pts.count),
        KOKKOS_LAMBDA(int i, int& at, bool last) {
          if (mat(i) != id) return;
          if (last) sel(at) = i;
          ++at;
        },
        n);
    if (n == 0) continue;
    MaterialPoints own = pts;
    own.count = n;
    own.index = Kokkos::subview(sel, std::make_pair(0, n));
    materials_[size_t(id)]->update(own, id, dt);
  }
}

int MaterialLibrary::id(const std::string& name, const Params& where) const {
  std::vector<std::string> names;
  for (size_t i = 0; i < materials_.size(); ++i) {
    if (materials_[i]->name() == name) return int(i);
    names.push_back(materials_[i]->name());
  }
  std::string msg = "parameter 'Material' = '" + name + "' names no material of 'Materials'.";
  const std::string close = closestMatch(name, names);
  if (!close.empty()) msg += " Did you mean '" + close + "'?";
  where.fail(msg + " Defined materials: " + (names.empty() ? "(none)" : joinQuoted(names)) + ".");
}

MaterialLibrary& materials(Model& model) {
  return model.service<MaterialLibrary>(
      [&] { return std::make_shared<MaterialLibrary>(model.input.sublist("Materials")); });
}

}  // namespace shrike

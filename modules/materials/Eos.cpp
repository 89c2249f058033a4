// The equations of state. Each is a small functor evaluated pointwise in one labelled kernel.
#include "modules/materials/Eos.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace shrike {

namespace {

// Evaluates F(rho, e, p, c) at every active point of material `id`.
template <class F>
void forPoints(const char* label, const MaterialPoints& pts, int id, const F& f) {
  auto idx = pts.index;
  auto rho = pts.rho;
  auto e = pts.e;
  auto p = pts.p;
  auto c = pts.c;
  Kokkos::parallel_for(
      label, RangePolicy(0, pts.count), KOKKOS_LAMBDA(int sel) {
        const int i = selectedPoint(idx, sel);
        f(rho(i), e(i), p(i), c(i));
      });
}

// An EOS evaluated by the functor F, whose field rho0 takes the material's reference density,
// in the kernel `label` (evaluate) or once on the host (pointValue).
template <class F>
class FunctorEos : public Eos {
 public:
  void evaluate(const MaterialPoints& pts, int id) const override {
    forPoints(label_, pts, id, functor());
  }
  void pointValue(double rho, double e, double& p, double& c) const override {
    functor()(rho, e, p, c);
  }

 protected:
  FunctorEos(const char* label, const F& f) : label_(label), f_(f) {}

 private:
  F functor() const {
    F f = f_;
    f.rho0 = rho0_;
    return f;
  }
  const char* label_;
  F f_;
};

// ---------------------------------------------------------------------- Mie-Gruneisen ---
// theory.md eq. (21): the paper's form, compression and tension branches, mu = rho/rho0 - 1.
struct MieGruneisenF {
  double rho0, C, S1, S2, S3, g0, a;
  KOKKOS_INLINE_FUNCTION double cold(double mu) const {
    if (mu > 0) {
      const double den =
          1 - (S1 - 1) * mu - S2 * mu * mu / (mu + 1) - S3 * mu * mu * mu / ((mu + 1) * (mu + 1));
      // The Hugoniot's denominator vanishes at extreme compression; keep it positive.
      const double d = den > 0.05 ? den : 0.05;
      return rho0 * C * C * mu * (1 + (1 - 0.5 * g0) * mu - 0.5 * a * mu * mu) / (d * d);
    }
    return rho0 * C * C * mu;
  }
  KOKKOS_INLINE_FUNCTION void operator()(double rho, double e, double& p, double& c) const {
    const double mu = rho / rho0 - 1;
    const double gam = g0 + a * mu;
    p = cold(mu) + gam * rho * e;
    // c^2 = dp/drho|_e + (p / rho^2) dp/de|_rho, the cold part by a central difference in mu.
    const double dmu = 1e-6;
    const double dcold = (cold(mu + dmu) - cold(mu - dmu)) / (2 * dmu) / rho0;
    const double c2 = dcold + a / rho0 * rho * e + gam * e + p / (rho * rho) * gam * rho;
    c = c2 > 0.01 * C * C ? kmath::sqrt(c2) : 0.1 * C;
  }
};

class MieGruneisen : public FunctorEos<MieGruneisenF> {
 public:
  static Spec spec() {
    Spec s;
    s.realRequired("C", "mm/ms", "bulk sound speed C (intercept of the Us-up line)").positive();
    s.real("S1", 0, "", "first Hugoniot slope coefficient");
    s.real("S2", 0, "", "second Hugoniot slope coefficient");
    s.real("S3", 0, "", "third Hugoniot slope coefficient");
    s.real("Gamma0", 0, "", "Gruneisen gamma gamma0");
    s.real("A", 0, "", "first-order volume correction a to gamma0");
    s.real("E0", 0, "J/kg", "initial specific internal energy e0 (J/kg = mm^2/ms^2)");
    return s;
  }
  explicit MieGruneisen(const Params& p)
      : FunctorEos("shrike::eos_mie_gruneisen", {0, p.real("C"), p.real("S1"), p.real("S2"),
                                                 p.real("S3"), p.real("Gamma0"), p.real("A")}),
        e0_(p.real("E0")) {}
  double initialEnergy() const override { return e0_; }

 private:
  double e0_;
};
SHRIKE_REGISTER(Eos, MieGruneisen, "Mie-Gruneisen",
                "Shock-Hugoniot EOS (LS-DYNA *EOS_GRUNEISEN), in the LOGOS paper's form: "
                "p = rho0 C^2 mu [1 + (1 - g0/2) mu - a/2 mu^2] / [1 - (S1-1) mu - S2 mu^2/(mu+1) "
                "- S3 mu^3/(mu+1)^2]^2 + (g0 + a mu) rho e in compression, rho0 C^2 mu + (g0 + a "
                "mu) rho e in tension (theory.md eq. 21).")

// ------------------------------------------------------------------ Linear Polynomial ---
// theory.md eq. (22), LS-DYNA *EOS_LINEAR_POLYNOMIAL with E = rho0 e.
struct LinearPolynomialF {
  double rho0, c0, c1, c2, c3, c4, c5, c6;
  KOKKOS_INLINE_FUNCTION void operator()(double rho, double e, double& p, double& c) const {
    const double mu = rho / rho0 - 1;
    const double mu2 = mu > 0 ? mu * mu : 0;  // quadratic terms vanish in tension
    const double E = rho0 * e;
    p = c0 + c1 * mu + c2 * mu2 + c3 * mu * mu * mu + (c4 + c5 * mu + c6 * mu2) * E;
    const double dpdmu =
        c1 + 2 * c2 * (mu > 0 ? mu : 0) + 3 * c3 * mu * mu + (c5 + 2 * c6 * (mu > 0 ? mu : 0)) * E;
    const double dpdE = c4 + c5 * mu + c6 * mu2;
    const double cs2 = dpdmu / rho0 + p / (rho * rho) * dpdE * rho0;
    const double floor = 1e-4 * c1 / rho0;
    c = kmath::sqrt(cs2 > floor ? cs2 : floor);
  }
};

class LinearPolynomial : public FunctorEos<LinearPolynomialF> {
 public:
  static Spec spec() {
    Spec s;
    s.real("C0", 0, "GPa", "constant pressure term");
    s.realRequired("C1", "GPa", "linear (bulk modulus) term").positive();
    s.real("C2", 0, "GPa", "quadratic term (compression only)");
    s.real("C3", 0, "GPa", "cubic term");
    s.real("C4", 0, "", "energy term");
    s.real("C5", 0, "", "energy x mu term");
    s.real("C6", 0, "", "energy x mu^2 term (compression only)");
    return s;
  }
  explicit LinearPolynomial(const Params& p)
      : FunctorEos("shrike::eos_linear_polynomial",
                   {0, p.real("C0"), p.real("C1"), p.real("C2"), p.real("C3"), p.real("C4"),
                    p.real("C5"), p.real("C6")}) {}
};
SHRIKE_REGISTER(Eos, LinearPolynomial, "Linear Polynomial",
                "p = C0 + C1 mu + C2 mu^2 + C3 mu^3 + (C4 + C5 mu + C6 mu^2) rho0 e, mu = "
                "rho/rho0 - 1, quadratic terms dropped in tension (LS-DYNA "
                "*EOS_LINEAR_POLYNOMIAL; theory.md eq. 22).")

// ------------------------------------------------------------------------------ Tait ---
// theory.md eq. (23): p = B ((rho/rho0)^gamma - 1) + p0, B = rho0 c0^2 / gamma.
struct TaitF {
  double rho0, c0, gamma, p0;
  KOKKOS_INLINE_FUNCTION void operator()(double rho, double, double& p, double& c) const {
    const double B = rho0 * c0 * c0 / gamma;
    const double r = kmath::pow(rho / rho0, gamma);
    p = B * (r - 1) + p0;
    c = kmath::sqrt(gamma * B * r / rho);
  }
};

class Tait : public FunctorEos<TaitF> {
 public:
  static Spec spec() {
    Spec s;
    s.realRequired("Sound Speed", "mm/ms", "reference sound speed c0").positive();
    s.real("Gamma", 7.0, "", "Tait exponent (7 for water)").positive();
    s.real("Reference Pressure", 0, "GPa", "background pressure p0");
    return s;
  }
  explicit Tait(const Params& p)
      : FunctorEos("shrike::eos_tait",
                   {0, p.real("Sound Speed"), p.real("Gamma"), p.real("Reference Pressure")}) {}
};
SHRIKE_REGISTER(Eos, Tait, "Tait",
                "Weakly compressible liquid (water): p = rho0 c0^2/gamma ((rho/rho0)^gamma - 1) + "
                "p0 (theory.md eq. 23).")

// ------------------------------------------------------------------------- Ideal Gas ---
// theory.md eq. (24): p = (gamma - 1) rho e, c = sqrt(gamma p / rho).
struct IdealGasF {
  double gamma;
  KOKKOS_INLINE_FUNCTION void operator()(double rho, double e, double& p, double& c) const {
    p = (gamma - 1) * rho * (e > 0 ? e : 0);
    c = kmath::sqrt(gamma * (gamma - 1) * (e > 0 ? e : 0));
  }
};

class IdealGas : public Eos {
 public:
  static Spec spec() {
    Spec s;
    s.real("Gamma", 1.4, "", "ratio of specific heats").min(1, true);
    return s;
  }
  explicit IdealGas(const Params& p) : f_{p.real("Gamma")} {}
  void evaluate(const MaterialPoints& pts, int id) const override {
    forPoints("shrike::eos_ideal_gas", pts, id, f_);
  }
  void pointValue(double rho, double e, double& p, double& c) const override { f_(rho, e, p, c); }

 private:
  IdealGasF f_;
};
SHRIKE_REGISTER(Eos, IdealGas, "Ideal Gas",
                "Gamma-law gas: p = (gamma - 1) rho e (theory.md eq. 24).")

// ------------------------------------------------------------------------- Tabulated ---
// theory.md eq. (24b), LS-DYNA *EOS_TABULATED: p = C(eps) + gamma T(eps) E, eps = ln(rho0/rho)
// the volumetric strain, E = rho0 e; C and T linear between the points, along the end
// segments beyond them.
struct TabulatedF {
  static constexpr int kMaxPoints = 16;
  double rho0 = 0, gamma = 0, floor = 0;  // floor: the least c^2
  int n = 0;
  double eps[kMaxPoints] = {}, C[kMaxPoints] = {}, T[kMaxPoints] = {};
  // The segment holding x (the points run from tension to compression: eps decreasing).
  KOKKOS_INLINE_FUNCTION int segment(double x) const {
    int k = 0;
    while (k + 2 < n && x < eps[k + 1]) ++k;
    return k;
  }
  KOKKOS_INLINE_FUNCTION void operator()(double rho, double e, double& p, double& c) const {
    const double x = kmath::log(rho0 / rho);
    const int k = segment(x);
    const double dx = eps[k + 1] - eps[k];
    const double dC = (C[k + 1] - C[k]) / dx, dT = (T[k + 1] - T[k]) / dx;
    const double Cx = C[k] + (x - eps[k]) * dC, Tx = T[k] + (x - eps[k]) * dT;
    const double E = rho0 * e;
    p = Cx + gamma * Tx * E;
    // c^2 = dp/drho|_e + (p / rho^2) dp/de|_rho, with deps/drho = -1/rho.
    const double c2 = -(dC + gamma * dT * E) / rho + p / (rho * rho) * gamma * Tx * rho0;
    c = kmath::sqrt(c2 > floor ? c2 : floor);
  }
};

class Tabulated : public Eos {
 public:
  static Spec spec() {
    Spec s;
    s.reals("Volumetric Strains", {}, "",
            "the points' volumetric strains eps_k = ln(rho0/rho), decreasing (from tension to "
            "compression), 2 to 16 points");
    s.reals("Cold Pressures", {}, "GPa",
            "C(eps_k): not decreasing with compression, and rising somewhere");
    s.reals("Thermal Terms", {}, "",
            "T(eps_k), multiplying gamma E (E = rho0 e); none given: T = 0");
    s.real("Gamma", 0, "", "the factor gamma of the thermal term");
    s.real("E0", 0, "J/kg", "initial specific internal energy e0 (J/kg = mm^2/ms^2)");
    return s;
  }
  explicit Tabulated(const Params& p) : e0_(p.real("E0")) {
    const std::vector<double> eps = p.reals("Volumetric Strains"), C = p.reals("Cold Pressures");
    std::vector<double> T = p.reals("Thermal Terms");
    if (T.empty()) T.assign(eps.size(), 0.0);
    if (eps.size() < 2 || eps.size() > size_t(TabulatedF::kMaxPoints))
      p.fail("the table needs 2 to " + std::to_string(TabulatedF::kMaxPoints) +
             " points, 'Volumetric Strains' has " + std::to_string(eps.size()));
    if (C.size() != eps.size() || T.size() != eps.size())
      p.fail("'Volumetric Strains' has " + std::to_string(eps.size()) +
             " values, 'Cold Pressures' " + std::to_string(C.size()) + " and 'Thermal Terms' " +
             std::to_string(T.size()) + ": one of each for each point");
    f_.n = int(eps.size());
    f_.gamma = p.real("Gamma");
    double stiffest = 0;
    for (size_t k = 0; k < eps.size(); ++k) {
      if (k > 0 && !(eps[k] < eps[k - 1]))
        p.fail("'Volumetric Strains' must decrease (from tension to compression): point " +
               std::to_string(k + 1) + " (" + std::to_string(eps[k]) + ") is not below point " +
               std::to_string(k) + " (" + std::to_string(eps[k - 1]) + ")");
      if (k > 0 && C[k] < C[k - 1])
        p.fail("'Cold Pressures' must not fall with compression: point " + std::to_string(k + 1) +
               " (" + std::to_string(C[k]) + " GPa) is below point " + std::to_string(k) + " (" +
               std::to_string(C[k - 1]) + " GPa)");
      if (k > 0) stiffest = std::max(stiffest, (C[k] - C[k - 1]) / (eps[k - 1] - eps[k]));
      f_.eps[k] = eps[k], f_.C[k] = C[k], f_.T[k] = T[k];
    }
    if (!(stiffest > 0))
      p.fail(
          "'Cold Pressures' never rise with compression: the material would have no "
          "stiffness");
    stiffest_ = stiffest;
  }
  void evaluate(const MaterialPoints& pts, int id) const override {
    forPoints("shrike::eos_tabulated", pts, id, functor());
  }
  void pointValue(double rho, double e, double& p, double& c) const override {
    functor()(rho, e, p, c);
  }
  double initialEnergy() const override { return e0_; }

 private:
  TabulatedF functor() const {
    TabulatedF f = f_;
    f.rho0 = rho0_;
    f.floor = 1e-4 * stiffest_ / rho0_;  // 1 % of the stiffest segment's sound speed
    return f;
  }
  TabulatedF f_;
  double e0_, stiffest_ = 0;
};
SHRIKE_REGISTER(Eos, Tabulated, "Tabulated",
                "p = C(eps) + gamma T(eps) rho0 e, eps = ln(rho0/rho), C and T tabulated, linear "
                "between the points and extrapolated along the end segments (LS-DYNA "
                "*EOS_TABULATED; theory.md eq. 24b).")

}  // namespace
}  // namespace shrike

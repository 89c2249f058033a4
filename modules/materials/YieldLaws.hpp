// Device-callable yield laws and the Johnson-Cook damage law, shared by the return mapping of
// solids and particles (Material.cpp) and the plane-stress return of shell layers
// (ShellSolver.cpp). theory.md §3.2, §3.3.
#pragma once

#include "core/Views.hpp"

namespace shrike {

// sy = (A + B ep^n)(1 + C ln max(rate/rate0, 1))(1 - T*^m), T* = (T - Troom)/(Tmelt - Troom),
// T the point's temperature, raised by the share chi of the plastic work (theory.md eqs. 26,
// 26a, 26b).
struct JohnsonCookLaw {
  bool plastic = true;
  double A = 0, B = 0, n = 1, C = 0, rate0 = 1e-3;
  double m = 1, troom = 0, tmelt = 0;  // tmelt = 0: no thermal softening
  double cp = 0, chi = 0.9;            // cp = 0: no heating (the temperature stays at troom)
  // T* of the temperature T, clamped to [0, 1] (0 without thermal softening).
  KOKKOS_INLINE_FUNCTION double homologous(double T) const {
    if (!(tmelt > 0)) return 0;
    const double ts = (T - troom) / (tmelt - troom);
    return ts <= 0 ? 0.0 : (ts >= 1 ? 1.0 : ts);
  }
  KOKKOS_INLINE_FUNCTION double thermal(double T) const {
    if (!(tmelt > 0)) return 1;
    const double ts = (T - troom) / (tmelt - troom);
    if (ts <= 0) return 1;  // at or below room temperature: no softening, no hardening
    if (ts >= 1) return 0;  // melted: no strength
    return 1 - kmath::pow(ts, m);
  }
  // theory.md eq. (26b): the temperature rise of the plastic increment dep at the flow stress
  // sy (GPa) and density rho (kg/mm^3): chi sy dep / (rho cp), sy dep / rho in J/kg.
  KOKKOS_INLINE_FUNCTION double heating(double sy, double dep, double rho) const {
    return cp > 0 && rho > 0 ? chi * sy * dep / (rho * cp) : 0.0;
  }
  KOKKOS_INLINE_FUNCTION double rateFactor(double rate) const {
    const double r = rate / rate0;
    return 1 + C * kmath::log(r > 1 ? r : 1.0);
  }
  KOKKOS_INLINE_FUNCTION double operator()(double ep, double rate) const {
    return (A + B * kmath::pow(ep > 0 ? ep : 0.0, n)) * rateFactor(rate);
  }
  KOKKOS_INLINE_FUNCTION double slope(double ep, double rate) const {
    const double e = ep > 1e-9 ? ep : 1e-9;  // finite slope at the onset of yield when n < 1
    return B * n * kmath::pow(e, n - 1) * rateFactor(rate);
  }
};

// Piecewise-linear isotropic hardening (theory.md eq. 25b; LS-DYNA *MAT_024 with its curve):
// sy(ep) interpolated linearly between the points (ep_k, sy_k), ep_0 = 0, extrapolated past
// the last point along the last segment. Device-callable: the points are held by value.
struct TabulatedHardening {
  static constexpr int kMaxPoints = 64;
  bool plastic = true;
  int n = 0;
  double ep[kMaxPoints] = {}, sy[kMaxPoints] = {};
  KOKKOS_INLINE_FUNCTION double thermal(double) const { return 1; }
  KOKKOS_INLINE_FUNCTION double heating(double, double, double) const { return 0; }
  // The segment holding e (the last one past the end).
  KOKKOS_INLINE_FUNCTION int segment(double e) const {
    int k = 0;
    while (k + 2 < n && e >= ep[k + 1]) ++k;
    return k;
  }
  KOKKOS_INLINE_FUNCTION double slope(double e) const {
    const int k = segment(e);
    return (sy[k + 1] - sy[k]) / (ep[k + 1] - ep[k]);
  }
  KOKKOS_INLINE_FUNCTION double value(double e) const {
    const double x = e > 0 ? e : 0.0;
    const int k = segment(x);
    return sy[k] + (x - ep[k]) * (sy[k + 1] - sy[k]) / (ep[k + 1] - ep[k]);
  }
  // The interface of the return mapping (no rate dependence).
  KOKKOS_INLINE_FUNCTION double operator()(double e, double) const { return value(e); }
  KOKKOS_INLINE_FUNCTION double slope(double e, double) const { return slope(e); }
};

// Johnson-Cook damage (theory.md eqs. (58)-(60)): D = sum dep / ef with
//   ef = max(efmin, [D1 + D2 exp(D3 s*)] [1 + D4 ln max(rate/rate0, 1)] [1 + D5 T*]),
// s* = -p / q the stress triaxiality, T* from the internal energy as the strength law's.
struct JohnsonCookDamage {
  bool on = false;
  double d1 = 0, d2 = 0, d3 = 0, d4 = 0, d5 = 0;
  double efmin = 1e-6;
  // theory.md eq. (59).
  KOKKOS_INLINE_FUNCTION double failureStrain(const JohnsonCookLaw& law, double triax, double rate,
                                              double T) const {
    const double r = rate / law.rate0;
    const double ef = (d1 + d2 * kmath::exp(d3 * triax)) * (1 + d4 * kmath::log(r > 1 ? r : 1.0)) *
                      (1 + d5 * law.homologous(T));
    return ef > efmin ? ef : efmin;
  }
  // The damage increment of a plastic increment dep ending at von Mises stress q and pressure p
  // (theory.md eq. (58)) at temperature T. None without a deviator (at the melt the triaxiality
  // is undefined).
  KOKKOS_INLINE_FUNCTION double increment(const JohnsonCookLaw& law, double dep, double q, double p,
                                          double rate, double T) const {
    if (!(dep > 0) || !(q > 0)) return 0;
    return dep / failureStrain(law, -p / q, rate, T);
  }
};

}  // namespace shrike

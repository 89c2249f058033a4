// Small tensor operations used inside kernels. Symmetric tensors are in Voigt order
// xx yy zz xy yz zx; the spin W holds (R_yz, R_zx, R_xy).
#pragma once

#include "core/Views.hpp"

namespace shrike {

KOKKOS_INLINE_FUNCTION double ddotSym(const double a[6], const double b[6]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + 2 * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5]);
}

// sqrt(3/2 S:S): the von Mises stress of a deviator.
KOKKOS_INLINE_FUNCTION double vonMises(const double s[6]) {
  return kmath::sqrt(1.5 * ddotSym(s, s));
}

// The inverse of a 3x3 matrix and its determinant (Ai is left untouched when det == 0).
KOKKOS_INLINE_FUNCTION double invert3(const double A[3][3], double Ai[3][3]) {
  const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                     A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                     A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  if (det == 0) return det;
  Ai[0][0] = (A[1][1] * A[2][2] - A[1][2] * A[2][1]) / det;
  Ai[0][1] = (A[0][2] * A[2][1] - A[0][1] * A[2][2]) / det;
  Ai[0][2] = (A[0][1] * A[1][2] - A[0][2] * A[1][1]) / det;
  Ai[1][0] = (A[1][2] * A[2][0] - A[1][0] * A[2][2]) / det;
  Ai[1][1] = (A[0][0] * A[2][2] - A[0][2] * A[2][0]) / det;
  Ai[1][2] = (A[0][2] * A[1][0] - A[0][0] * A[1][2]) / det;
  Ai[2][0] = (A[1][0] * A[2][1] - A[1][1] * A[2][0]) / det;
  Ai[2][1] = (A[0][1] * A[2][0] - A[0][0] * A[2][1]) / det;
  Ai[2][2] = (A[0][0] * A[1][1] - A[0][1] * A[1][0]) / det;
  return det;
}

// S <- Q S Q^T with Q = (I - A)^{-1} (I + A), A = dt/2 R (Hughes-Winget): an exact rotation, so
// a rigid spin leaves |S| unchanged to round-off (theory.md eq. 27). For a skew A with axial
// vector a, (I - A)^{-1} = I + (A + A^2) / (1 + |a|^2) and A^2 = a a^T - |a|^2 I, so the Cayley
// transform is Q = I + 2 (A + A^2) / (1 + |a|^2) in closed form (no inverse).
KOKKOS_INLINE_FUNCTION void rotateHughesWinget(double s[6], const double w[3], double dt) {
  // R = [[0, Rxy, -Rzx], [-Rxy, 0, Ryz], [Rzx, -Ryz, 0]], with R_ab = (L_ab - L_ba)/2, so the
  // axial vector of A = dt/2 R is a = -dt/2 (R_yz, R_zx, R_xy).
  const double h = -0.5 * dt;
  const double a0 = h * w[0], a1 = h * w[1], a2 = h * w[2];
  const double t2 = a0 * a0 + a1 * a1 + a2 * a2;
  const double k = 2 / (1 + t2);
  const double Q[3][3] = {{1 + k * (a0 * a0 - t2), k * (a0 * a1 - a2), k * (a0 * a2 + a1)},
                          {k * (a1 * a0 + a2), 1 + k * (a1 * a1 - t2), k * (a1 * a2 - a0)},
                          {k * (a2 * a0 - a1), k * (a2 * a1 + a0), 1 + k * (a2 * a2 - t2)}};
  const double S[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
  double T[3][3];  // T = Q S
  SHRIKE_UNROLL
  for (int i = 0; i < 3; ++i) SHRIKE_UNROLL
  for (int j = 0; j < 3; ++j) T[i][j] = Q[i][0] * S[0][j] + Q[i][1] * S[1][j] + Q[i][2] * S[2][j];
  // U = T Q^T is symmetric: its upper triangle, with the off-diagonal terms averaged as before.
  auto U = [&](int i, int j) { return T[i][0] * Q[j][0] + T[i][1] * Q[j][1] + T[i][2] * Q[j][2]; };
  s[0] = U(0, 0), s[1] = U(1, 1), s[2] = U(2, 2);
  s[3] = 0.5 * (U(0, 1) + U(1, 0)), s[4] = 0.5 * (U(1, 2) + U(2, 1));
  s[5] = 0.5 * (U(2, 0) + U(0, 2));
}

// S <- rotated S + dt 2G dev(D): the Jaumann-rate elastic trial deviator (theory.md eq. 27).
KOKKOS_INLINE_FUNCTION void elasticTrial(double s[6], const double d[6], const double w[3],
                                         double G, double dt) {
  rotateHughesWinget(s, w, dt);
  const double tr = (d[0] + d[1] + d[2]) / 3;
  for (int k = 0; k < 3; ++k) s[k] += dt * 2 * G * (d[k] - tr);
  for (int k = 3; k < 6; ++k) s[k] += dt * 2 * G * d[k];
}

}  // namespace shrike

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

// S <- Q S Q^T with Q = (I - dt/2 R)^{-1} (I + dt/2 R) (Hughes-Winget): an exact rotation, so
// a rigid spin leaves |S| unchanged to round-off (theory.md eq. 27).
KOKKOS_INLINE_FUNCTION void rotateHughesWinget(double s[6], const double w[3], double dt) {
  // R = [[0, Rxy, -Rzx], [-Rxy, 0, Ryz], [Rzx, -Ryz, 0]], with R_ab = (L_ab - L_ba)/2.
  const double ryz = w[0], rzx = w[1], rxy = w[2];
  const double h = 0.5 * dt;
  double R[3][3] = {{0, rxy, -rzx}, {-rxy, 0, ryz}, {rzx, -ryz, 0}};
  double A[3][3], B[3][3];  // A = I - h R, B = I + h R
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      A[i][j] = (i == j) - h * R[i][j];
      B[i][j] = (i == j) + h * R[i][j];
    }
  double Ai[3][3];
  invert3(A, Ai);  // det(I - h R) = 1 + h^2 |w|^2 > 0
  double Q[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Q[i][j] = 0;
      for (int k = 0; k < 3; ++k) Q[i][j] += Ai[i][k] * B[k][j];
    }
  const double S[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
  double T[3][3], U[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      T[i][j] = 0;
      for (int k = 0; k < 3; ++k) T[i][j] += Q[i][k] * S[k][j];
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      U[i][j] = 0;
      for (int k = 0; k < 3; ++k) U[i][j] += T[i][k] * Q[j][k];
    }
  s[0] = U[0][0], s[1] = U[1][1], s[2] = U[2][2];
  s[3] = 0.5 * (U[0][1] + U[1][0]), s[4] = 0.5 * (U[1][2] + U[2][1]);
  s[5] = 0.5 * (U[2][0] + U[0][2]);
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

// The hex8 element with one-point integration (theory.md §4.2): the exact volume gradient
// B_a = dV/dx_a of the trilinear element (the Flanagan-Belytschko mean-gradient operator, so
// that the uniform-strain element passes the patch test on distorted meshes), its volume, and
// the Flanagan-Belytschko hourglass base vectors. Nodes in Exodus order: 0-3 the face zeta = -1
// counter-clockwise seen from +zeta, 4-7 above them.
#pragma once

#include "core/Views.hpp"

namespace shrike::hex8 {

// B = dV/dx at the nodes of the element with coordinates x, y, z; returns the volume. The
// coefficients are those of d/dx_a of V = int det J over [-1, 1]^3, expanded exactly (generated
// by scripts/derive/hex8_volume_gradient.py; theory.md eq. (31)). V is linear in the x's, so
// V = sum_a x_a B^x_a.
KOKKOS_FORCEINLINE_FUNCTION double volumeGradient(const double x[8], const double y[8],
                                                  const double z[8], double bx[8], double by[8],
                                                  double bz[8]) {
  const double k = 1.0 / 12.0;
  bx[0] = k * (y[1] * (-z[2] - z[3] + z[4] + z[5]) + y[2] * (z[1] - z[3]) +
               y[3] * (z[1] + z[2] - z[4] - z[7]) + y[4] * (-z[1] + z[3] - z[5] + z[7]) +
               y[5] * (-z[1] + z[4]) + y[7] * (z[3] - z[4]));
  bx[1] = k * (y[0] * (z[2] + z[3] - z[4] - z[5]) + y[2] * (-z[0] - z[3] + z[5] + z[6]) +
               y[3] * (-z[0] + z[2]) + y[4] * (z[0] - z[5]) + y[5] * (z[0] - z[2] + z[4] - z[6]) +
               y[6] * (-z[2] + z[5]));
  bx[2] = k * (y[0] * (-z[1] + z[3]) + y[1] * (z[0] + z[3] - z[5] - z[6]) +
               y[3] * (-z[0] - z[1] + z[6] + z[7]) + y[5] * (z[1] - z[6]) +
               y[6] * (z[1] - z[3] + z[5] - z[7]) + y[7] * (-z[3] + z[6]));
  bx[3] = k * (y[0] * (-z[1] - z[2] + z[4] + z[7]) + y[1] * (z[0] - z[2]) +
               y[2] * (z[0] + z[1] - z[6] - z[7]) + y[4] * (-z[0] + z[7]) + y[6] * (z[2] - z[7]) +
               y[7] * (-z[0] + z[2] - z[4] + z[6]));
  bx[4] = k * (y[0] * (z[1] - z[3] + z[5] - z[7]) + y[1] * (-z[0] + z[5]) + y[3] * (z[0] - z[7]) +
               y[5] * (-z[0] - z[1] + z[6] + z[7]) + y[6] * (-z[5] + z[7]) +
               y[7] * (z[0] + z[3] - z[5] - z[6]));
  bx[5] = k * (y[0] * (z[1] - z[4]) + y[1] * (-z[0] + z[2] - z[4] + z[6]) + y[2] * (-z[1] + z[6]) +
               y[4] * (z[0] + z[1] - z[6] - z[7]) + y[6] * (-z[1] - z[2] + z[4] + z[7]) +
               y[7] * (z[4] - z[6]));
  bx[6] = k * (y[1] * (z[2] - z[5]) + y[2] * (-z[1] + z[3] - z[5] + z[7]) + y[3] * (-z[2] + z[7]) +
               y[4] * (z[5] - z[7]) + y[5] * (z[1] + z[2] - z[4] - z[7]) +
               y[7] * (-z[2] - z[3] + z[4] + z[5]));
  bx[7] = k * (y[0] * (-z[3] + z[4]) + y[2] * (z[3] - z[6]) + y[3] * (z[0] - z[2] + z[4] - z[6]) +
               y[4] * (-z[0] - z[3] + z[5] + z[6]) + y[5] * (-z[4] + z[6]) +
               y[6] * (z[2] + z[3] - z[4] - z[5]));
  by[0] = k * (z[1] * (-x[2] - x[3] + x[4] + x[5]) + z[2] * (x[1] - x[3]) +
               z[3] * (x[1] + x[2] - x[4] - x[7]) + z[4] * (-x[1] + x[3] - x[5] + x[7]) +
               z[5] * (-x[1] + x[4]) + z[7] * (x[3] - x[4]));
  by[1] = k * (z[0] * (x[2] + x[3] - x[4] - x[5]) + z[2] * (-x[0] - x[3] + x[5] + x[6]) +
               z[3] * (-x[0] + x[2]) + z[4] * (x[0] - x[5]) + z[5] * (x[0] - x[2] + x[4] - x[6]) +
               z[6] * (-x[2] + x[5]));
  by[2] = k * (z[0] * (-x[1] + x[3]) + z[1] * (x[0] + x[3] - x[5] - x[6]) +
               z[3] * (-x[0] - x[1] + x[6] + x[7]) + z[5] * (x[1] - x[6]) +
               z[6] * (x[1] - x[3] + x[5] - x[7]) + z[7] * (-x[3] + x[6]));
  by[3] = k * (z[0] * (-x[1] - x[2] + x[4] + x[7]) + z[1] * (x[0] - x[2]) +
               z[2] * (x[0] + x[1] - x[6] - x[7]) + z[4] * (-x[0] + x[7]) + z[6] * (x[2] - x[7]) +
               z[7] * (-x[0] + x[2] - x[4] + x[6]));
  by[4] = k * (z[0] * (x[1] - x[3] + x[5] - x[7]) + z[1] * (-x[0] + x[5]) + z[3] * (x[0] - x[7]) +
               z[5] * (-x[0] - x[1] + x[6] + x[7]) + z[6] * (-x[5] + x[7]) +
               z[7] * (x[0] + x[3] - x[5] - x[6]));
  by[5] = k * (z[0] * (x[1] - x[4]) + z[1] * (-x[0] + x[2] - x[4] + x[6]) + z[2] * (-x[1] + x[6]) +
               z[4] * (x[0] + x[1] - x[6] - x[7]) + z[6] * (-x[1] - x[2] + x[4] + x[7]) +
               z[7] * (x[4] - x[6]));
  by[6] = k * (z[1] * (x[2] - x[5]) + z[2] * (-x[1] + x[3] - x[5] + x[7]) + z[3] * (-x[2] + x[7]) +
               z[4] * (x[5] - x[7]) + z[5] * (x[1] + x[2] - x[4] - x[7]) +
               z[7] * (-x[2] - x[3] + x[4] + x[5]));
  by[7] = k * (z[0] * (-x[3] + x[4]) + z[2] * (x[3] - x[6]) + z[3] * (x[0] - x[2] + x[4] - x[6]) +
               z[4] * (-x[0] - x[3] + x[5] + x[6]) + z[5] * (-x[4] + x[6]) +
               z[6] * (x[2] + x[3] - x[4] - x[5]));
  bz[0] = k * (x[1] * (-y[2] - y[3] + y[4] + y[5]) + x[2] * (y[1] - y[3]) +
               x[3] * (y[1] + y[2] - y[4] - y[7]) + x[4] * (-y[1] + y[3] - y[5] + y[7]) +
               x[5] * (-y[1] + y[4]) + x[7] * (y[3] - y[4]));
  bz[1] = k * (x[0] * (y[2] + y[3] - y[4] - y[5]) + x[2] * (-y[0] - y[3] + y[5] + y[6]) +
               x[3] * (-y[0] + y[2]) + x[4] * (y[0] - y[5]) + x[5] * (y[0] - y[2] + y[4] - y[6]) +
               x[6] * (-y[2] + y[5]));
  bz[2] = k * (x[0] * (-y[1] + y[3]) + x[1] * (y[0] + y[3] - y[5] - y[6]) +
               x[3] * (-y[0] - y[1] + y[6] + y[7]) + x[5] * (y[1] - y[6]) +
               x[6] * (y[1] - y[3] + y[5] - y[7]) + x[7] * (-y[3] + y[6]));
  bz[3] = k * (x[0] * (-y[1] - y[2] + y[4] + y[7]) + x[1] * (y[0] - y[2]) +
               x[2] * (y[0] + y[1] - y[6] - y[7]) + x[4] * (-y[0] + y[7]) + x[6] * (y[2] - y[7]) +
               x[7] * (-y[0] + y[2] - y[4] + y[6]));
  bz[4] = k * (x[0] * (y[1] - y[3] + y[5] - y[7]) + x[1] * (-y[0] + y[5]) + x[3] * (y[0] - y[7]) +
               x[5] * (-y[0] - y[1] + y[6] + y[7]) + x[6] * (-y[5] + y[7]) +
               x[7] * (y[0] + y[3] - y[5] - y[6]));
  bz[5] = k * (x[0] * (y[1] - y[4]) + x[1] * (-y[0] + y[2] - y[4] + y[6]) + x[2] * (-y[1] + y[6]) +
               x[4] * (y[0] + y[1] - y[6] - y[7]) + x[6] * (-y[1] - y[2] + y[4] + y[7]) +
               x[7] * (y[4] - y[6]));
  bz[6] = k * (x[1] * (y[2] - y[5]) + x[2] * (-y[1] + y[3] - y[5] + y[7]) + x[3] * (-y[2] + y[7]) +
               x[4] * (y[5] - y[7]) + x[5] * (y[1] + y[2] - y[4] - y[7]) +
               x[7] * (-y[2] - y[3] + y[4] + y[5]));
  bz[7] = k * (x[0] * (-y[3] + y[4]) + x[2] * (y[3] - y[6]) + x[3] * (y[0] - y[2] + y[4] - y[6]) +
               x[4] * (-y[0] - y[3] + y[5] + y[6]) + x[5] * (-y[4] + y[6]) +
               x[6] * (y[2] + y[3] - y[4] - y[5]));

  double V = 0;
  for (int a = 0; a < 8; ++a) V += x[a] * bx[a];
  return V;
}

// Hourglass base vectors Gamma_alpha (theory.md eq. (33)): the products eta zeta, zeta xi,
// xi eta and xi eta zeta of the natural coordinates at the nodes.
KOKKOS_INLINE_FUNCTION double gammaBase(int alpha, int a) {
  // static: a table in read-only data, not an array built on the stack at every call.
  static constexpr double G[4][8] = {{1, 1, -1, -1, -1, -1, 1, 1},
                                     {1, -1, -1, 1, -1, 1, 1, -1},
                                     {1, -1, 1, -1, 1, -1, 1, -1},
                                     {-1, 1, -1, 1, 1, -1, 1, -1}};
  return G[alpha][a];
}

// The largest face area (the element's characteristic length is V / A_max, as in LS-DYNA).
KOKKOS_INLINE_FUNCTION double largestFaceArea(const double x[8], const double y[8],
                                              const double z[8]) {
  static constexpr int F[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6},
                                  {3, 0, 4, 7}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  double a2max = 0;  // the largest |n|^2 = (2A)^2: one square root per element, not six
  for (int f = 0; f < 6; ++f) {
    const int a = F[f][0], b = F[f][1], c = F[f][2], d = F[f][3];
    const double p[3] = {x[c] - x[a], y[c] - y[a], z[c] - z[a]};
    const double q[3] = {x[d] - x[b], y[d] - y[b], z[d] - z[b]};
    const double n[3] = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2],
                         p[0] * q[1] - p[1] * q[0]};
    const double n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    a2max = n2 > a2max ? n2 : a2max;
  }
  return 0.5 * kmath::sqrt(a2max);
}

// The smallest corner scaled Jacobian (theory.md eq. (84); Cubit's and Verdict's hex "Scaled
// Jacobian"): at each corner, det[e1 e2 e3] / (|e1| |e2| |e3|) of its three edges, ordered so
// that a right-handed element gives +1 for a cube; <= 0 where a corner is folded.
KOKKOS_INLINE_FUNCTION double scaledJacobian(const double x[8], const double y[8],
                                             const double z[8]) {
  static constexpr int C[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                  {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  double jmin = 1;
  for (int a = 0; a < 8; ++a) {
    double e[3][3];
    for (int k = 0; k < 3; ++k) {
      const int b = C[a][k];
      e[k][0] = x[b] - x[a], e[k][1] = y[b] - y[a], e[k][2] = z[b] - z[a];
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                       e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    double l2 = 1;
    for (int k = 0; k < 3; ++k) l2 *= e[k][0] * e[k][0] + e[k][1] * e[k][1] + e[k][2] * e[k][2];
    // A collapsed edge (zero length) is as bad as a folded corner.
    const double j = l2 > 0 ? det / kmath::sqrt(l2) : -1;
    jmin = j < jmin ? j : jmin;
  }
  return jmin;
}

}  // namespace shrike::hex8

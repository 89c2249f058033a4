// Material points: SPH particles and FE integration points alike. A material model maps
// (strain rate, spin, density, energy, state) at a point to (stress, state, sound speed); the
// models see only this view of the points, never the discretisation around them.
#pragma once

#include "core/Views.hpp"

namespace shrike {

struct MaterialPoints {
  int count = 0;      // points [0, count), or the count of `index`
  IntView index;      // a selection: the points index(k), k < count; empty: every point
  IntView material;   // material id of each point
  IntView status;     // 0 active; the model may set kEroded (1)
  ScalarView rho, e;  // density, specific internal energy (inputs)
  ScalarView p, c;    // pressure, sound speed (outputs)
  ScalarView epsp;    // equivalent plastic strain (state)
  ScalarView damage;  // Johnson-Cook damage D (state; read only by models with damage)
  ScalarView T;       // temperature, K (state; Johnson-Cook: heated by plastic work, eq. (26b))
  SymTensorView S;    // deviatoric stress (state), Voigt xx yy zz xy yz zx
  SymTensorView D;    // strain rate (input)
  Vec3View W;         // spin components (R_yz, R_zx, R_xy) (input)
};

// The k-th point of a selection (MaterialPoints::index; empty: every point).
KOKKOS_INLINE_FUNCTION int selectedPoint(const IntView& index, int k) {
  return index.extent(0) > 0 ? index(k) : k;
}

}  // namespace shrike

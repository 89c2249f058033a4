// Shared by the eroding-contact tests (ErodingContact, ErodingNodes): how deep points are
// inside live hex8 elements.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/Model.hpp"
#include "modules/contact/ContactCommon.hpp"

namespace shrike::verification {

// The deepest any point of `pts` (x, y, z triples, the same on every rank) is inside a live
// hex8 element of the rigid (`rigid` true) or of the deformable blocks, as a fraction of half
// the element's thickness, 0.5 V / A (a face takes penetrations up to that depth; deeper, the
// point has passed through it, theory.md §5.2), over all ranks. 0: none inside.
inline double deepestInside(Model& model, const std::vector<double>& pts, bool rigid) {
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
  constexpr int side[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6},
                              {3, 0, 4, 7}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  double worst = 0;
  for (const auto& E : model.elements) {
    if (E.type != ElementType::Hex8 || (E.body >= 0) != rigid) continue;
    auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
    auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
    auto vol = Kokkos::create_mirror_view_and_copy(HostSpace(), E.volume);
    for (int e = 0; e < E.numElements(); ++e) {
      if (st(e) != 0) continue;
      double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
      for (int a = 0; a < 8; ++a)
        for (int d = 0; d < 3; ++d)
          lo[d] = std::min(lo[d], x(conn(e, a), d)), hi[d] = std::max(hi[d], x(conn(e, a), d));
      double cen[6][3], nrm[6][3], amax = 0;
      for (int s = 0; s < 6; ++s) {
        double X[4][3];
        for (int k = 0; k < 4; ++k)
          for (int d = 0; d < 3; ++d) X[k][d] = x(conn(e, side[s][k]), d);
        double nn[3];
        contact::faceCross(X, nn);
        const double ln = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        amax = std::max(amax, 0.5 * ln);
        for (int d = 0; d < 3; ++d) {
          nrm[s][d] = nn[d] / ln;
          cen[s][d] = 0.25 * (X[0][d] + X[1][d] + X[2][d] + X[3][d]);
        }
      }
      const double allowed = 0.5 * vol(e) / amax;
      for (size_t p = 0; p + 2 < pts.size(); p += 3) {
        const double q[3] = {pts[p], pts[p + 1], pts[p + 2]};
        if (q[0] < lo[0] || q[0] > hi[0] || q[1] < lo[1] || q[1] > hi[1] || q[2] < lo[2] ||
            q[2] > hi[2])
          continue;
        double outside = -1e300;  // the largest signed distance out of a face plane
        for (int s = 0; s < 6; ++s) {
          double dd = 0;
          for (int d = 0; d < 3; ++d) dd += (q[d] - cen[s][d]) * nrm[s][d];
          outside = std::max(outside, dd);
        }
        if (outside < 0) worst = std::max(worst, -outside / allowed);
      }
    }
  }
  std::vector<double> w = {worst};
  model.maxAll(w);
  return w[0];
}

}  // namespace shrike::verification

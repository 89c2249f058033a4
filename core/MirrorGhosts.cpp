#include "core/MirrorGhosts.hpp"

#include <cmath>
#include <type_traits>

namespace shrike {

void MirrorGhosts::build(ParticleSet& P, double range) {
  planeStart_.assign(1, 0);
  first_ = P.size();
  std::vector<int> sources;
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  // Positions of the particles seen so far, mirrors included, to select mirror sources of
  // later planes (the image of an image at a corner).
  std::vector<std::array<double, 3>> pos(size_t(P.size()));
  for (int i = 0; i < P.size(); ++i) pos[size_t(i)] = {hx(i, 0), hx(i, 1), hx(i, 2)};
  for (const auto& pl : planes_) {
    const int n = int(pos.size());
    for (int i = 0; i < n; ++i) {
      const auto& x = pos[size_t(i)];
      const double d = (x[0] - pl.point[0]) * pl.normal[0] + (x[1] - pl.point[1]) * pl.normal[1] +
                       (x[2] - pl.point[2]) * pl.normal[2];
      if (d < range && d > -range) {
        sources.push_back(i);
        pos.push_back({x[0] - 2 * d * pl.normal[0], x[1] - 2 * d * pl.normal[1],
                       x[2] - 2 * d * pl.normal[2]});
      }
    }
    planeStart_.push_back(int(sources.size()));
  }
  source_ = IntView("mirror.source", int(sources.size()));
  auto hs = Kokkos::create_mirror_view(source_);
  for (size_t k = 0; k < sources.size(); ++k) hs(k) = sources[k];
  Kokkos::deep_copy(source_, hs);
  const int total = first_ + int(sources.size());
  if (total > P.capacity()) P.resize(int(1.2 * total) + 16);
  P.numGhost += int(sources.size());
  refresh(FieldGroup::All, P);
}

void MirrorGhosts::markKeys(const GidView& key) const {
  const int first = first_;
  auto src = source_;
  for (size_t k = 0; k < planes_.size(); ++k) {
    const GlobalId bit = GlobalId(1) << k;
    // Within a plane the sources come before the plane's own images.
    Kokkos::parallel_for(
        "shrike::mirror_keys", RangePolicy(planeStart_[k], planeStart_[k + 1]),
        KOKKOS_LAMBDA(int m) { key(first + m) = key(src(m)) | bit; });
  }
}

namespace {
// f(first + m) = f(src(m)) for m in [begin, end), every component. A function template, not
// the body of forEachFieldOf's generic lambda: CUDA takes no device lambda inside one.
template <class V>
void copyRows(const V& f, const IntView& src, int first, int begin, int end) {
  const int nc = componentsOf(f);
  Kokkos::parallel_for(
      "shrike::mirror_copy", RangePolicy(begin, end), KOKKOS_LAMBDA(int m) {
        for (int c = 0; c < nc; ++c) component(f, first + m, c) = component(f, src(m), c);
      });
}

// v' = M v, M = I - 2 n n^T.
KOKKOS_INLINE_FUNCTION void reflect(double* v, const double* n) {
  const double d = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
  for (int k = 0; k < 3; ++k) v[k] -= 2 * d * n[k];
}
}  // namespace

void MirrorGhosts::refresh(FieldGroup g, ParticleSet& P) const {
  for (size_t k = 0; k < planes_.size(); ++k) {
    const int begin = planeStart_[k], end = planeStart_[k + 1];
    if (begin == end) continue;
    const double n[3] = {planes_[k].normal[0], planes_[k].normal[1], planes_[k].normal[2]};
    const double q[3] = {planes_[k].point[0], planes_[k].point[1], planes_[k].point[2]};
    const int first = first_;
    auto src = source_;
    // Plain copies first: every field of the group, component by component...
    P.forEachFieldOf(g, [&](auto& view) { copyRows(view, src, first, begin, end); });
    // ...then the geometric fields reflected: positions, velocities, the deviatoric stress.
    const bool kin = g == FieldGroup::Kinematics || g == FieldGroup::All;
    const bool stress = g == FieldGroup::Stress || g == FieldGroup::All;
    const bool correction = g == FieldGroup::Correction || g == FieldGroup::All;
    auto Bv = P.Binv;
    auto x = P.x;
    auto v = P.v;
    auto vs = P.vs;
    auto x0 = P.x0;
    auto S = P.S;
    Kokkos::parallel_for(
        "shrike::mirror_reflect", RangePolicy(begin, end), KOKKOS_LAMBDA(int m) {
          const int i = first + m;
          if (kin) {
            const double d =
                (x(i, 0) - q[0]) * n[0] + (x(i, 1) - q[1]) * n[1] + (x(i, 2) - q[2]) * n[2];
            for (int c = 0; c < 3; ++c) x(i, c) -= 2 * d * n[c];
            double a[3] = {v(i, 0), v(i, 1), v(i, 2)}, b[3] = {vs(i, 0), vs(i, 1), vs(i, 2)};
            reflect(a, n), reflect(b, n);
            for (int c = 0; c < 3; ++c) v(i, c) = a[c], vs(i, c) = b[c];
          }
          if (correction) {
            // B' = M B M (B^{-1} transforms the same way).
            double b[3][3], M[3][3], T[3][3];
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c)
                b[r][c] = Bv(i, 3 * r + c), M[r][c] = (r == c) - 2 * n[r] * n[c];
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) {
                T[r][c] = 0;
                for (int j = 0; j < 3; ++j) T[r][c] += M[r][j] * b[j][c];
              }
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) {
                double u = 0;
                for (int j = 0; j < 3; ++j) u += T[r][j] * M[j][c];
                Bv(i, 3 * r + c) = u;
              }
          }
          if (stress) {
            // S' = M S M.
            const double s[3][3] = {{S(i, 0), S(i, 3), S(i, 5)},
                                    {S(i, 3), S(i, 1), S(i, 4)},
                                    {S(i, 5), S(i, 4), S(i, 2)}};
            double M[3][3], T[3][3], U[3][3];
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) M[r][c] = (r == c) - 2 * n[r] * n[c];
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) {
                T[r][c] = 0;
                for (int j = 0; j < 3; ++j) T[r][c] += M[r][j] * s[j][c];
              }
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) {
                U[r][c] = 0;
                for (int j = 0; j < 3; ++j) U[r][c] += T[r][j] * M[j][c];
              }
            S(i, 0) = U[0][0], S(i, 1) = U[1][1], S(i, 2) = U[2][2];
            S(i, 3) = U[0][1], S(i, 4) = U[1][2], S(i, 5) = U[2][0];
          }
        });
    (void)x0;
  }
}

}  // namespace shrike

// Solid elements turned into particles during the run: theory.md §4.6, eqs. (79)-(82).
#include "modules/sph/SolidToSph.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/io/Checkpoint.hpp"
#include "core/meshgen/Generators.hpp"

namespace shrike {

namespace {
// The failed elements of the block still to convert (status kEroded).
int countFailed(const ElementBlockData& E) {
  auto st = E.status;
  int n = 0;
  Kokkos::parallel_reduce(
      "shrike::solid_to_sph_failed", RangePolicy(0, E.numElements()),
      KOKKOS_LAMBDA(int el, int& c) { c += st(el) == kEroded ? 1 : 0; }, n);
  return n;
}
}  // namespace

int SolidToSph::sourceBlock(const Model& model, int part) {
  for (size_t b = 0; b < model.elements.size(); ++b)
    if (model.elements[b].part == part && model.elements[b].type == ElementType::Hex8)
      return int(b);
  return -1;
}

std::vector<double> SolidToSph::collect(Model& model) {
  std::vector<double> rec;
  if (block_ < 0) return rec;
  ElementBlockData& E = model.elements[size_t(block_)];
  if (E.numElements() == 0 || countFailed(E) == 0) return rec;
  const NodeData& N = model.nodes;
  auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
  auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
  auto egid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
  auto mass = Kokkos::create_mirror_view_and_copy(HostSpace(), E.mass);
  auto vol = Kokkos::create_mirror_view_and_copy(HostSpace(), E.volume);
  auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), E.S);
  auto e = Kokkos::create_mirror_view_and_copy(HostSpace(), E.e);
  auto epsp = Kokkos::create_mirror_view_and_copy(HostSpace(), E.epsp);
  auto dmg = Kokkos::create_mirror_view_and_copy(HostSpace(), E.damage);
  auto Te = Kokkos::create_mirror_view_and_copy(HostSpace(), E.temperature);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
  auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x0);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), N.v);
  auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), N.vs);
  auto ngid = Kokkos::create_mirror_view_and_copy(HostSpace(), N.gid);
  const int n3 = opt_.perEdge * opt_.perEdge * opt_.perEdge;
  std::vector<HexSubCell> cells;
  for (int el = 0; el < E.numElements(); ++el) {
    if (st(el) != kEroded) continue;
    st(el) = kConverted;
    const double me = mass(el);
    // The sub-cells' shares of the mass: their volume fractions in the reference
    // configuration (eq. (79)); equal shares for an element degenerate there.
    std::array<Point3, 8> p0;
    for (int a = 0; a < 8; ++a)
      for (int d = 0; d < 3; ++d) p0[size_t(a)][size_t(d)] = x0(conn(el, a), d);
    const bool ok = hexSubCells(p0, opt_.perEdge, cells);
    double v0 = 0;
    for (const auto& c : cells) v0 += c.volume;
    // The element's current volume (the last positive one once inverted) and density.
    const double Ve = vol(el) > 0 ? vol(el) : v0;
    const double rho = me / Ve;
    rec.push_back(double(egid(el))), rec.push_back(me);
    for (int a = 0; a < 8; ++a) rec.push_back(double(ngid(conn(el, a))));
    rec.push_back(double(n3));
    // Particle k at x(xi_k), with v(xi_k) + the uniform correction that makes the particles'
    // momentum the lumped share's, sum_a (m_e / 8) v_a (eqs. (79), (80)).
    const size_t nn = size_t(n3);
    std::vector<double> mk(nn), xk(3 * nn), vk(3 * nn), vsk(3 * nn);
    double P[3] = {0, 0, 0}, Ps[3] = {0, 0, 0}, Kshare = 0;
    for (int a = 0; a < 8; ++a) {
      const int nd = conn(el, a);
      for (int d = 0; d < 3; ++d) {
        P[d] += me / 8 * v(nd, d), Ps[d] += me / 8 * vs(nd, d);
        Kshare += 0.5 * (me / 8) * vs(nd, d) * vs(nd, d);
      }
    }
    double Q[3] = {0, 0, 0}, Qs[3] = {0, 0, 0};
    for (int k = 0; k < n3; ++k) {
      const auto Nk = hexShape(cells[size_t(k)].xi);
      mk[size_t(k)] = ok && v0 > 0 ? me * (cells[size_t(k)].volume / v0) : me / n3;
      for (int d = 0; d < 3; ++d) {
        double xs = 0, vv = 0, vvs = 0;
        for (int a = 0; a < 8; ++a) {
          const int nd = conn(el, a);
          xs += Nk[size_t(a)] * x(nd, d);
          vv += Nk[size_t(a)] * v(nd, d);
          vvs += Nk[size_t(a)] * vs(nd, d);
        }
        xk[size_t(3 * k + d)] = xs, vk[size_t(3 * k + d)] = vv, vsk[size_t(3 * k + d)] = vvs;
        Q[d] += mk[size_t(k)] * vv, Qs[d] += mk[size_t(k)] * vvs;
      }
    }
    double Kp = 0;
    const GlobalId first = opt_.firstParticle.at(egid(el));
    for (int k = 0; k < n3; ++k) {
      const double m = mk[size_t(k)];
      rec.push_back(double(first + k)), rec.push_back(m);
      for (int d = 0; d < 3; ++d) rec.push_back(xk[size_t(3 * k + d)]);
      for (int d = 0; d < 3; ++d) rec.push_back(vk[size_t(3 * k + d)] + (P[d] - Q[d]) / me);
      for (int d = 0; d < 3; ++d) {
        const double u = vsk[size_t(3 * k + d)] + (Ps[d] - Qs[d]) / me;
        rec.push_back(u);
        Kp += 0.5 * m * u * u;
      }
      rec.push_back(opt_.cslh * std::cbrt(m / rho));  // eq. (79)
      rec.push_back(rho), rec.push_back(e(el)), rec.push_back(epsp(el)), rec.push_back(dmg(el));
      for (int c = 0; c < 6; ++c) rec.push_back(S(el, c));
      rec.push_back(double(opt_.material));
      rec.push_back(Te(el));
    }
    // eq. (82): the kinetic energy the averaging removed, booked as the conversion's work.
    converted_ += 1.0, convertedMass_ += me;
    lost_ += Kshare - Kp, lostWork_ += Kp - Kshare;
  }
  Kokkos::deep_copy(E.status, st);
  return rec;
}

void SolidToSph::removeNodeMasses(Model& model, const std::vector<double>& all) {
  NodeData& N = model.nodes;
  if (N.count == 0) return;
  if (nodeIndexFor_ != N.count) {
    nodeIndex_.clear();
    auto g = Kokkos::create_mirror_view_and_copy(HostSpace(), N.gid);
    for (int i = 0; i < N.count; ++i) nodeIndex_[g(i)] = i;
    nodeIndexFor_ = N.count;
  }
  // The elements in mesh-id order on every rank, so a node's copies lose their shares in one
  // order (the same bits on any number of ranks).
  std::vector<std::pair<double, size_t>> order;
  for (size_t r = 0; r < all.size();) {
    order.emplace_back(all[r], r);
    r += kElementValues + size_t(all[r + kElementValues - 1]) * kParticleValues;
  }
  std::sort(order.begin(), order.end());
  auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), N.m);
  for (const auto& [id, r] : order) {
    const double share = all[r + 1] / 8;
    for (int a = 0; a < 8; ++a) {
      const auto it = nodeIndex_.find(GlobalId(all[r + 2 + size_t(a)]));
      if (it == nodeIndex_.end()) continue;
      double& mi = m(it->second);
      mi -= share;
      // A node left in no element: what remains is the round-off of the sum of its shares
      // (a few ulps of it), far below any share that is still there (eq. (81)).
      if (mi < 1e-9 * share) mi = 0;
    }
  }
  Kokkos::deep_copy(N.m, m);
}

void SolidToSph::wake(ParticleSet& P, const std::vector<double>& records) {
  const int np = int(records.size()) / kParticleValues;
  Kokkos::View<double**, Layout, HostSpace> h("solid_to_sph.records", size_t(np),
                                              size_t(kParticleValues));
  for (int r = 0; r < np; ++r)
    for (int c = 0; c < kParticleValues; ++c)
      h(r, c) = records[size_t(r) * kParticleValues + size_t(c)];
  auto rec = Kokkos::create_mirror_view_and_copy(MemSpace(), h);
  auto gid = P.gid;
  auto st = P.status;
  auto x = P.x, v = P.v, vs = P.vs, a = P.a, xb = P.xb;
  auto m = P.m, rho = P.rho, e = P.e, hh = P.h, h0 = P.h0, hb = P.hb, p = P.p, c = P.c;
  auto epsp = P.epsp, damage = P.damage, drho = P.drho, de = P.de, T = P.temperature;
  auto S = P.S, D = P.D;
  auto W = P.W;
  auto mat = P.material;
  auto owner = P.contactOwner;
  auto gap = P.contactGap, offset = P.contactOffset;
  Kokkos::parallel_for(
      "shrike::solid_to_sph_wake", RangePolicy(0, P.numOwned), KOKKOS_LAMBDA(int i) {
        if (st(i) != kDormant) return;
        // Binary search of the sorted record gids.
        int lo = 0, hi = np - 1, r = -1;
        const double g = double(gid(i));
        while (lo <= hi) {
          const int mid = (lo + hi) / 2;
          if (rec(mid, 0) == g) {
            r = mid;
            break;
          }
          if (rec(mid, 0) < g)
            lo = mid + 1;
          else
            hi = mid - 1;
        }
        if (r < 0) return;
        st(i) = kActive;
        m(i) = rec(r, 1);
        for (int d = 0; d < 3; ++d) {
          x(i, d) = xb(i, d) = rec(r, 2 + d);
          v(i, d) = rec(r, 5 + d);
          vs(i, d) = rec(r, 8 + d);
          a(i, d) = 0, W(i, d) = 0;
        }
        hh(i) = hb(i) = h0(i) = rec(r, 11);
        rho(i) = rec(r, 12), e(i) = rec(r, 13), epsp(i) = rec(r, 14), damage(i) = rec(r, 15);
        for (int k = 0; k < 6; ++k) S(i, k) = rec(r, 16 + k), D(i, k) = 0;
        mat(i) = int(rec(r, 22));
        T(i) = rec(r, 23);
        p(i) = 0, c(i) = 0, drho(i) = 0, de(i) = 0;
        owner(i) = 0, gap(i) = 0, offset(i) = 0;
      });
}

// Two stages: this rank's failed elements and their particles' records, gathered to every rank
// (core/Collective.hpp); then every rank converts them all.
bool SolidToSph::convertItems(int stage, Model& model, Collective& c, bool& converted) {
  if (stage == 0) {
    if (block_ == -2) block_ = sourceBlock(model, opt_.sourcePart);
    c.gather(collect(model));
    return true;
  }
  const std::vector<double>& all = c.records();
  if (all.empty()) return false;
  converted = true;
  removeNodeMasses(model, all);
  // The particle records, sorted by global id for the search in wake().
  std::vector<size_t> rows;
  for (size_t r = 0; r < all.size();) {
    const size_t np = size_t(all[r + kElementValues - 1]);
    for (size_t k = 0; k < np; ++k) rows.push_back(r + kElementValues + k * kParticleValues);
    r += kElementValues + np * kParticleValues;
  }
  std::sort(rows.begin(), rows.end(), [&](size_t a, size_t b) { return all[a] < all[b]; });
  std::vector<double> sorted;
  sorted.reserve(rows.size() * kParticleValues);
  for (size_t r : rows)
    sorted.insert(sorted.end(), all.begin() + long(r), all.begin() + long(r + kParticleValues));
  wake(model.particles, sorted);
  return false;
}

void SolidToSph::addSums(const Model&, LocalSums& s) const {
  s.column("converted_elements", converted_);
  s.column("converted_mass", convertedMass_);
  s.column("conversion_energy", lost_);
  s.external += lostWork_;  // eq. (82): in the balance as a (negative) work
}

void SolidToSph::saveState(StateWriter& w, const Model&) const {
  w.rankValues("converted", converted_.words());
  w.rankValues("converted_mass", convertedMass_.words());
  w.rankValues("lost", lost_.words());
  w.rankValues("lost_work", lostWork_.words());
}
void SolidToSph::loadState(const StateReader& r, Model&) {
  converted_ = ExactSum::fromWords(r.rankValues("converted"));
  convertedMass_ = ExactSum::fromWords(r.rankValues("converted_mass"));
  lost_ = ExactSum::fromWords(r.rankValues("lost"));
  lostWork_ = ExactSum::fromWords(r.rankValues("lost_work"));
}

}  // namespace shrike

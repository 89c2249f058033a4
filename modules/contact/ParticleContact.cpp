// Contact type "Particles to Surface" (theory.md §5): penalty node-to-face contact with SPH
// particles as the slave "nodes" and the exterior faces of FE parts (solids, shells, rigid
// bodies) as the master faces. A bucket search every few steps lists, for each particle, the
// faces it may touch before the next search; every step each particle is projected onto its
// candidate faces and, where it is closer than its contact thickness, pushed out along the face
// normal by a penalty force whose reaction goes to the face's nodes by the shape functions.
#include <Kokkos_ScatterView.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <unordered_map>

#include "core/Component.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "modules/materials/Material.hpp"

namespace shrike {

namespace {

// Bilinear shape functions of a quad at (xi, eta), nodes counter-clockwise from (-1, -1).
KOKKOS_INLINE_FUNCTION void quadShape(double xi, double eta, double N[4]) {
  N[0] = 0.25 * (1 - xi) * (1 - eta);
  N[1] = 0.25 * (1 + xi) * (1 - eta);
  N[2] = 0.25 * (1 + xi) * (1 + eta);
  N[3] = 0.25 * (1 - xi) * (1 + eta);
}

// The point of the bilinear face X(xi, eta) whose in-plane coordinates match p's projection:
// Newton on the tangent-plane equations, starting at the centre (theory.md eq. (50)).
KOKKOS_INLINE_FUNCTION void projectOnQuad(const double X[4][3], const double p[3], double& xi,
                                          double& eta) {
  xi = 0, eta = 0;
  for (int it = 0; it < 4; ++it) {
    double N[4];
    quadShape(xi, eta, N);
    const double dNx[4] = {-0.25 * (1 - eta), 0.25 * (1 - eta), 0.25 * (1 + eta), -0.25 * (1 + eta)};
    const double dNe[4] = {-0.25 * (1 - xi), -0.25 * (1 + xi), 0.25 * (1 + xi), 0.25 * (1 - xi)};
    double r[3] = {p[0], p[1], p[2]}, tx[3] = {0, 0, 0}, te[3] = {0, 0, 0};
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) {
        r[d] -= N[a] * X[a][d];
        tx[d] += dNx[a] * X[a][d];
        te[d] += dNe[a] * X[a][d];
      }
    const double a11 = tx[0] * tx[0] + tx[1] * tx[1] + tx[2] * tx[2];
    const double a12 = tx[0] * te[0] + tx[1] * te[1] + tx[2] * te[2];
    const double a22 = te[0] * te[0] + te[1] * te[1] + te[2] * te[2];
    const double b1 = r[0] * tx[0] + r[1] * tx[1] + r[2] * tx[2];
    const double b2 = r[0] * te[0] + r[1] * te[1] + r[2] * te[2];
    const double det = a11 * a22 - a12 * a12;
    if (!(det > 0)) return;
    const double dx = (a22 * b1 - a12 * b2) / det, de = (a11 * b2 - a12 * b1) / det;
    xi += dx, eta += de;
    if (kmath::fabs(dx) + kmath::fabs(de) < 1e-12) return;
  }
}

struct FaceSet {
  // All master faces of the interface, gathered from the blocks: node indices, the element's
  // volume, the block's bulk modulus (0 for rigid), the shell half-thickness (0 for solids).
  Int2DView nodes;
  ScalarView volume, bulk, halfThickness;
  IntView twoSided;
  int count = 0;
};

class ParticleSurfaceContact : public ContactInterface {
 public:
  static Spec spec() {
    Spec s;
    s.strings("Slave Parts", {}, "SPH parts whose particles are the slaves (empty: every SPH part)");
    s.strings("Master Parts", {}, "FE parts whose exterior faces are the masters (required)");
    s.real("Penalty Scale", 0.1, "", "f_s of the segment stiffness f_s K A^2 / V (LS-DYNA SFS)")
        .nonNegative();
    s.real("Soft Scale", 0.1, "",
           "s of the soft-constraint stiffness s m / dt^2 (LS-DYNA SOFT = 1, SOFSCL); the only "
           "term for rigid masters")
        .positive()
        .max(1);
    s.real("Stability Cap", 1.0, "",
           "upper bound on the stiffness as a multiple of m / dt^2 (the explicit limit is 4): "
           "keeps a light particle on a stiff face stable")
        .positive()
        .max(4, true);
    s.real("Thickness Scale", 1.0, "",
           "contact thickness of a particle = scale x half its spacing (V^(1/3) / 2)")
        .positive();
    s.real("Static Friction", 0, "", "Coulomb static friction coefficient").nonNegative();
    s.real("Dynamic Friction", 0, "", "Coulomb dynamic friction coefficient").nonNegative();
    s.real("Decay Coefficient", 0, "ms/mm",
           "exponential decay from static to dynamic friction with the sliding speed (LS-DYNA DC)")
        .nonNegative();
    s.integer("Search Interval", 10, "steps between bucket searches").min(1);
    s.string("Initial Penetration", "Report",
             "what to do with particles inside a master at t = 0: 'Report' (count and largest "
             "depth printed; the penalty pushes them out) or 'Error' (stop before the run)")
        .oneOf({"Report", "Error"});
    return s;
  }

  explicit ParticleSurfaceContact(const Params& p)
      : p_(p), name_(p.name()), fs_(p.real("Penalty Scale")), soft_(p.real("Soft Scale")),
        thick_(p.real("Thickness Scale")), mus_(p.real("Static Friction")),
        mud_(p.real("Dynamic Friction")), dc_(p.real("Decay Coefficient")),
        interval_(p.integer("Search Interval")), cap_(p.real("Stability Cap")) {
    if (p.strings("Master Parts").empty())
      p.fail("'Master Parts' must name at least one FE part");
    if (mud_ > mus_ && mus_ > 0)
      p.fail("'Dynamic Friction' must not exceed 'Static Friction'");
    if (mus_ == 0) mus_ = mud_;
  }

  std::string name() const override { return "contact " + name_; }
  std::vector<Phase> phases() const override { return {Phase::Contact}; }

  void setup(Model& model) override {
    // Slave parts.
    auto names = p_.strings("Slave Parts");
    slavePart_.assign(model.partNames.size(), names.empty() ? 1 : 0);
    for (const auto& n : names) {
      const int part = partIndex(model, n, "Slave Parts");
      for (const auto& E : model.elements)
        if (E.part == part)
          p_.fail("'Slave Parts' names '" + n + "', which is an FE part: slaves are SPH parts "
                  "(contact between FE parts is not available)");
      slavePart_.at(size_t(part)) = 1;
    }
    // Master faces from the blocks of the master parts.
    std::vector<int> masters;
    for (const auto& n : p_.strings("Master Parts")) masters.push_back(partIndex(model, n, "Master Parts"));
    MaterialLibrary& lib = materials(model);
    std::vector<std::array<int, 4>> nodes;
    std::vector<double> vol, bulk, half;
    std::vector<int> two;
    for (int m : masters) {
      bool found = false;
      for (const auto& E : model.elements) {
        if (E.part != m) continue;
        found = true;
        auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), E.faces);
        auto fv = Kokkos::create_mirror_view_and_copy(HostSpace(), E.faceVolume);
        const Material& mat = lib[E.material];
        for (size_t k = 0; k < f.extent(0); ++k) {
          nodes.push_back({f(k, 0), f(k, 1), f(k, 2), f(k, 3)});
          vol.push_back(fv(k));
          bulk.push_back(E.body >= 0 ? 0.0 : mat.bulkModulus());
          half.push_back(E.type == ElementType::Shell4 ? 0.5 * E.thickness : 0.0);
          two.push_back(E.type == ElementType::Shell4 ? 1 : 0);
        }
      }
      if (!found)
        p_.fail("'Master Parts' names '" + model.partNames[size_t(m)] +
                "', which is not an FE part (it has no elements)");
    }
    F_.count = int(nodes.size());
    F_.nodes = Int2DView("contact.faces", nodes.size(), 4);
    F_.volume = ScalarView("contact.volume", nodes.size());
    F_.bulk = ScalarView("contact.bulk", nodes.size());
    F_.halfThickness = ScalarView("contact.half", nodes.size());
    F_.twoSided = IntView("contact.two", nodes.size());
    auto hn = Kokkos::create_mirror_view(F_.nodes);
    auto hv = Kokkos::create_mirror_view(F_.volume);
    auto hb = Kokkos::create_mirror_view(F_.bulk);
    auto hh = Kokkos::create_mirror_view(F_.halfThickness);
    auto ht = Kokkos::create_mirror_view(F_.twoSided);
    for (size_t k = 0; k < nodes.size(); ++k) {
      for (int a = 0; a < 4; ++a) hn(k, a) = nodes[k][size_t(a)];
      hv(k) = vol[k], hb(k) = bulk[k], hh(k) = half[k], ht(k) = two[k];
    }
    Kokkos::deep_copy(F_.nodes, hn), Kokkos::deep_copy(F_.volume, hv);
    Kokkos::deep_copy(F_.bulk, hb), Kokkos::deep_copy(F_.halfThickness, hh);
    Kokkos::deep_copy(F_.twoSided, ht);
    // Reference density of each material (contact thickness from the particle volume).
    rho0_ = ScalarView("contact.rho0", size_t(lib.size()));
    auto hr = Kokkos::create_mirror_view(rho0_);
    for (int i = 0; i < lib.size(); ++i) hr(i) = lib[i].density();
    Kokkos::deep_copy(rho0_, hr);
    // The largest face size bounds how deep a penetration can be told from the far side.
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
    faceSize_ = 0;
    for (size_t k = 0; k < nodes.size(); ++k)
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) {
          double d2 = 0;
          for (int c = 0; c < 3; ++c) {
            const double d = x(nodes[k][size_t(a)], c) - x(nodes[k][size_t(b)], c);
            d2 += d * d;
          }
          faceSize_ = std::max(faceSize_, std::sqrt(d2));
        }
  }

  void run(Phase, Model& model) override {
    const bool first = !initialised_;
    if (model.rebuild || stepsSinceSearch_ >= interval_ || first) search(model);
    ++stepsSinceSearch_;
    computeForces(model, first);
    initialised_ = true;
  }

  void addSums(const Model& model, GlobalSums& s) const override {
    s.contact += energy_;
    const bool root = model.rootRank();
    const char* c[3] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d) s.extra.emplace_back("contact_" + name_ + "_force_" + c[d], force_[size_t(d)]);
    s.extra.emplace_back("contact_" + name_ + "_active", double(active_));
    s.extra.emplace_back("contact_" + name_ + "_max_penetration", root ? maxPenetration_ : 0.0);
    s.extra.emplace_back("contact_" + name_ + "_energy", energy_);
    s.extra.emplace_back("contact_" + name_ + "_max_pressure", root ? maxPressure_ : 0.0);
  }

 private:
  int partIndex(const Model& model, const std::string& n, const char* what) const {
    for (size_t i = 0; i < model.partNames.size(); ++i)
      if (model.partNames[i] == n) return int(i);
    std::string msg = std::string("parameter '") + what + "' names '" + n + "', which is not a part.";
    const std::string close = closestMatch(n, model.partNames);
    if (!close.empty()) msg += " Did you mean '" + close + "'?";
    p_.fail(msg + " Parts: " + joinQuoted(model.partNames) + ".");
  }

  // theory.md §5.3: faces binned on a grid; each particle lists the faces whose box, grown by
  // the search margin, holds it. The margin covers the relative motion until the next search.
  void search(Model& model) {
    stepsSinceSearch_ = 0;
    const auto& P = model.particles;
    const int n = P.numOwned;
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
    auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), P.v);
    auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
    auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), P.part);
    auto mat = Kokkos::create_mirror_view_and_copy(HostSpace(), P.material);
    auto nx = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
    auto nv = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.v);
    auto fn = Kokkos::create_mirror_view_and_copy(HostSpace(), F_.nodes);
    auto fh = Kokkos::create_mirror_view_and_copy(HostSpace(), F_.halfThickness);
    auto r0 = Kokkos::create_mirror_view_and_copy(HostSpace(), rho0_);
    double vmax = 0, rmax = 0;
    for (int i = 0; i < n; ++i) {
      vmax = std::max(vmax, std::sqrt(v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2)));
      rmax = std::max(rmax, 0.5 * thick_ * std::cbrt(m(i) / r0(mat(i))));
    }
    double vnode = 0, hmax = 0;
    for (int k = 0; k < F_.count; ++k) {
      hmax = std::max(hmax, fh(k));
      for (int a = 0; a < 4; ++a) {
        const int j = fn(k, a);
        vnode = std::max(vnode, std::sqrt(nv(j, 0) * nv(j, 0) + nv(j, 1) * nv(j, 1) + nv(j, 2) * nv(j, 2)));
      }
    }
    std::vector<double> g = {vmax, rmax, vnode};
    model.maxAll(g);
    vmax = g[0], rmax = g[1], vnode = g[2];
    const double dt = model.t.dt > 0 ? model.t.dt : 0.0;
    if (dt > 0) stiffnessDt_ = dt;
    // Fast projectiles: the relative motion over the search interval (with a 2x allowance for
    // a growing step) is inside the margin, so a particle cannot cross a face unlisted.
    margin_ = 2 * rmax + hmax + 2.0 * (vmax + vnode) * dt * interval_;
    rmax_ = rmax;
    // Only faces that can reach this rank's slaves are binned: the slaves' box grown by the
    // margin.
    double plo[3] = {1e300, 1e300, 1e300}, phi[3] = {-1e300, -1e300, -1e300};
    for (int i = 0; i < n; ++i) {
      if (!slavePart_[size_t(part(i))]) continue;
      for (int d = 0; d < 3; ++d) plo[d] = std::min(plo[d], x(i, d)), phi[d] = std::max(phi[d], x(i, d));
    }
    // Bin the faces' grown boxes.
    const double cell = std::max(faceSize_ + 2 * margin_, 1e-12);
    std::unordered_map<long long, std::vector<int>> bins;
    auto key = [](long long i, long long j, long long k) {
      return ((i + (1 << 20)) << 42) ^ ((j + (1 << 20)) << 21) ^ (k + (1 << 20));
    };
    for (int k = 0; k < F_.count; ++k) {
      double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
      for (int a = 0; a < 4; ++a)
        for (int d = 0; d < 3; ++d)
          lo[d] = std::min(lo[d], nx(fn(k, a), d)), hi[d] = std::max(hi[d], nx(fn(k, a), d));
      bool reach = true;
      for (int d = 0; d < 3; ++d)
        reach = reach && hi[d] + margin_ >= plo[d] && lo[d] - margin_ <= phi[d];
      if (!reach) continue;
      long long a0[3], a1[3];
      for (int d = 0; d < 3; ++d)
        a0[d] = (long long)std::floor((lo[d] - margin_) / cell),
        a1[d] = (long long)std::floor((hi[d] + margin_) / cell);
      for (long long i = a0[0]; i <= a1[0]; ++i)
        for (long long j = a0[1]; j <= a1[1]; ++j)
          for (long long l = a0[2]; l <= a1[2]; ++l) bins[key(i, j, l)].push_back(k);
    }
    // Candidates of each slave particle: the faces of its bin whose grown box holds it.
    std::vector<int> start(size_t(n) + 1, 0), list;
    for (int i = 0; i < n; ++i) {
      start[size_t(i)] = int(list.size());
      if (!slavePart_[size_t(part(i))]) continue;
      const long long c[3] = {(long long)std::floor(x(i, 0) / cell), (long long)std::floor(x(i, 1) / cell),
                              (long long)std::floor(x(i, 2) / cell)};
      auto it = bins.find(key(c[0], c[1], c[2]));
      if (it == bins.end()) continue;
      for (int k : it->second) {
        bool inside = true;
        for (int d = 0; d < 3 && inside; ++d) {
          double lo = 1e300, hi = -1e300;
          for (int a = 0; a < 4; ++a) lo = std::min(lo, nx(fn(k, a), d)), hi = std::max(hi, nx(fn(k, a), d));
          inside = x(i, d) >= lo - margin_ && x(i, d) <= hi + margin_;
        }
        if (inside) list.push_back(k);
      }
    }
    start[size_t(n)] = int(list.size());
    candStart_ = IntView("contact.start", size_t(n) + 1);
    candFace_ = IntView("contact.candidates", std::max<size_t>(list.size(), 1));
    auto hs = Kokkos::create_mirror_view(candStart_);
    auto hc = Kokkos::create_mirror_view(candFace_);
    for (int i = 0; i <= n; ++i) hs(i) = start[size_t(i)];
    for (size_t k = 0; k < list.size(); ++k) hc(k) = list[k];
    Kokkos::deep_copy(candStart_, hs), Kokkos::deep_copy(candFace_, hc);
    numSlaves_ = n;
  }

  // theory.md eqs. (50)-(54): gap, penalty force, friction, reaction on the face nodes.
  void computeForces(Model& model, bool first) {
    auto& P = model.particles;
    auto& N = model.nodes;
    const int n = numSlaves_;
    auto x = P.x;
    auto vs = P.vs;
    auto a = P.a;
    auto m = P.m;
    auto st = P.status;
    auto mat = P.material;
    auto nx = N.x;
    auto nvs = N.vs;
    auto fnod = Kokkos::Experimental::create_scatter_view(N.f);
    auto fcon = Kokkos::Experimental::create_scatter_view(N.fc);
    auto faces = F_.nodes;
    auto fvol = F_.volume;
    auto fbulk = F_.bulk;
    auto fhalf = F_.halfThickness;
    auto ftwo = F_.twoSided;
    auto cs = candStart_;
    auto cf = candFace_;
    auto rho0 = rho0_;
    const double dt = model.t.dt > 0 ? model.t.dt : 0.0;
    const double fs = fs_, soft = soft_, thick = thick_, mus = mus_, mud = mud_, dc = dc_;
    // The soft stiffness s m / dt^2 with the step of the last search, not the current one: a
    // step shortened to land on an output or end time must not make the contact stiffer.
    const double dtk = stiffnessDt_ > 0 ? stiffnessDt_ : dt;
    const double cap = cap_;
    const double tol = 0.02;  // faces extended by 2 % so that particles cannot slip at edges
    double fx = 0, fy = 0, fz = 0, power = 0, maxPen = 0;
    int count = 0;
    if (dt <= 0 && !first) return;
    if (int(pen_.extent(0)) < n) pen_ = ScalarView("contact.penetration", size_t(n));
    if (int(pres_.extent(0)) < n) pres_ = ScalarView("contact.pressure", size_t(n));
    auto penv = pen_;
    auto presv = pres_;
    auto pp = P.p;
    Kokkos::parallel_reduce(
        "shrike::contact_particles_to_surface", RangePolicy(0, n),
        KOKKOS_LAMBDA(int i, double& sx, double& sy, double& sz, double& pw, int& cnt) {
          penv(i) = 0;
          presv(i) = -1e300;
          if (st(i) != 0) return;
          const double r = 0.5 * thick * kmath::cbrt(m(i) / rho0(mat(i)));
          const double p[3] = {x(i, 0), x(i, 1), x(i, 2)};
          int best = -1;
          double bestD = -1e300, bestG = 0, bestXi = 0, bestEta = 0, bestN[3] = {0, 0, 0};
          for (int c = cs(i); c < cs(i + 1); ++c) {
            const int f = cf(c);
            double X[4][3], cen[3] = {0, 0, 0};
            for (int k = 0; k < 4; ++k)
              for (int d = 0; d < 3; ++d) X[k][d] = nx(faces(f, k), d), cen[d] += 0.25 * X[k][d];
            // Cheap rejection: outside the face's bounding sphere grown by the thicknesses.
            double R2 = 0;
            for (int k = 0; k < 4; ++k) {
              const double e2 = (X[k][0] - cen[0]) * (X[k][0] - cen[0]) +
                                (X[k][1] - cen[1]) * (X[k][1] - cen[1]) +
                                (X[k][2] - cen[2]) * (X[k][2] - cen[2]);
              R2 = e2 > R2 ? e2 : R2;
            }
            const double reach = kmath::sqrt(R2) * (1 + tol) + r + fhalf(f);
            const double pc2 = (p[0] - cen[0]) * (p[0] - cen[0]) + (p[1] - cen[1]) * (p[1] - cen[1]) +
                               (p[2] - cen[2]) * (p[2] - cen[2]);
            if (pc2 > reach * reach) continue;
            double xi, eta;
            projectOnQuad(X, p, xi, eta);
            if (kmath::fabs(xi) > 1 + tol || kmath::fabs(eta) > 1 + tol) continue;
            double Nq[4];
            quadShape(xi, eta, Nq);
            double s[3] = {0, 0, 0};
            for (int k = 0; k < 4; ++k)
              for (int d = 0; d < 3; ++d) s[d] += Nq[k] * X[k][d];
            // Outward normal (diagonals' cross product, right-hand rule of the face order).
            const double d1[3] = {X[2][0] - X[0][0], X[2][1] - X[0][1], X[2][2] - X[0][2]};
            const double d2[3] = {X[3][0] - X[1][0], X[3][1] - X[1][1], X[3][2] - X[1][2]};
            double nn[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                            d1[0] * d2[1] - d1[1] * d2[0]};
            const double ln = kmath::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
            if (!(ln > 0)) continue;
            for (int d = 0; d < 3; ++d) nn[d] /= ln;
            double dist = (p[0] - s[0]) * nn[0] + (p[1] - s[1]) * nn[1] + (p[2] - s[2]) * nn[2];
            if (ftwo(f) && dist < 0) {
              dist = -dist;
              for (int d = 0; d < 3; ++d) nn[d] = -nn[d];
            }
            const double g = dist - fhalf(f) - r;
            // A solid face tells penetrations up to half its element's depth V / A: deeper
            // points belong to the faces on the other side (theory.md §5.2).
            const double depthF = ftwo(f) ? 1e300 : 0.5 * fvol(f) / (0.5 * ln);
            if (g >= 0 || dist < -depthF) continue;
            // The face the particle is least deep behind wins (it leaves through that face).
            if (dist > bestD) {
              best = f, bestD = dist, bestG = g, bestXi = xi, bestEta = eta;
              for (int d = 0; d < 3; ++d) bestN[d] = nn[d];
            }
          }
          if (best < 0) return;
          double Nq[4];
          quadShape(bestXi, bestEta, Nq);
          // Stiffness: segment term f_s K A^2 / V (deformable faces), soft term s m / dt^2.
          double X[4][3];
          for (int k = 0; k < 4; ++k)
            for (int d = 0; d < 3; ++d) X[k][d] = nx(faces(best, k), d);
          const double d1[3] = {X[2][0] - X[0][0], X[2][1] - X[0][1], X[2][2] - X[0][2]};
          const double d2[3] = {X[3][0] - X[1][0], X[3][1] - X[1][1], X[3][2] - X[1][2]};
          const double cr[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                                d1[0] * d2[1] - d1[1] * d2[0]};
          const double A = 0.5 * kmath::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
          const double kseg = fs * fbulk(best) * A * A / fvol(best);
          const double ksoft = dtk > 0 ? soft * m(i) / (dtk * dtk) : 0.0;
          // Capped for stability: a light particle on a stiff face would otherwise make an
          // explicit spring faster than the step (k < 4 m / dt^2 is the limit).
          const double kcap = dtk > 0 ? cap * m(i) / (dtk * dtk) : kseg;
          double k = kseg > ksoft ? kseg : ksoft;
          k = k < kcap ? k : kcap;
          const double fn = -k * bestG;  // > 0
          double F[3] = {fn * bestN[0], fn * bestN[1], fn * bestN[2]};
          // Relative velocity of the particle against the face point.
          double vr[3] = {vs(i, 0), vs(i, 1), vs(i, 2)};
          for (int q = 0; q < 4; ++q)
            for (int d = 0; d < 3; ++d) vr[d] -= Nq[q] * nvs(faces(best, q), d);
          if (mus > 0 && dt > 0) {
            const double vn = vr[0] * bestN[0] + vr[1] * bestN[1] + vr[2] * bestN[2];
            double vt[3] = {vr[0] - vn * bestN[0], vr[1] - vn * bestN[1], vr[2] - vn * bestN[2]};
            const double lt = kmath::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
            if (lt > 0) {
              const double mu = mud + (mus - mud) * kmath::exp(-dc * lt);
              // At most the force that stops the sliding in one step (no reversal).
              double ft = mu * fn;
              const double stop = m(i) * lt / dt;
              if (stop < ft) ft = stop;
              for (int d = 0; d < 3; ++d) F[d] -= ft * vt[d] / lt;
            }
          }
          for (int d = 0; d < 3; ++d) a(i, d) += F[d] / m(i);
          auto fa = fnod.access();
          auto fca = fcon.access();
          for (int q = 0; q < 4; ++q)
            for (int d = 0; d < 3; ++d) {
              fa(faces(best, q), d) -= Nq[q] * F[d];
              fca(faces(best, q), d) -= Nq[q] * F[d];
            }
          sx -= F[0], sy -= F[1], sz -= F[2];
          pw += F[0] * vr[0] + F[1] * vr[1] + F[2] * vr[2];
          penv(i) = -bestG;
          presv(i) = pp(i);
          cnt += 1;
        },
        fx, fy, fz, power, count);
    Kokkos::parallel_reduce(
        "shrike::contact_largest_penetration", RangePolicy(0, n),
        KOKKOS_LAMBDA(int i, double& mx) { mx = penv(i) > mx ? penv(i) : mx; },
        Kokkos::Max<double>(maxPen));
    if (n == 0) maxPen = 0;
    double maxP = -1e300;
    Kokkos::parallel_reduce(
        "shrike::contact_largest_pressure", RangePolicy(0, n),
        KOKKOS_LAMBDA(int i, double& mx) { mx = presv(i) > mx ? presv(i) : mx; },
        Kokkos::Max<double>(maxP));
    Kokkos::Experimental::contribute(N.f, fnod);
    Kokkos::Experimental::contribute(N.fc, fcon);
    // Contact energy: minus the work of the contact forces (trapezoid rule in time).
    energy_ -= 0.5 * (power + lastPower_) * model.t.dtPrev;
    lastPower_ = power;
    std::vector<double> sums = {fx, fy, fz, double(count)};
    model.sumAll(sums);
    std::vector<double> mx = {maxPen, maxP};
    model.maxAll(mx);
    maxPressure_ = mx[1] > -1e299 ? mx[1] : 0.0;
    force_ = {sums[0], sums[1], sums[2]};
    active_ = (long long)sums[3];
    maxPenetration_ = mx[0];
    const bool root = model.rootRank();
    // Only the root's copy of the global values enters the (summed) history.
    if (!root) force_ = {0, 0, 0}, active_ = 0;
    if (first) {
      if (active_ > 0 || (!root && sums[3] > 0)) {
        std::ostringstream s;
        s << "contact '" << name_ << "': " << (long long)sums[3]
          << " particle(s) inside the master surface at t = 0, largest depth " << mx[0] << " mm";
        if (p_.string("Initial Penetration") == "Error")
          p_.fail(s.str() + " (Initial Penetration = 'Error')");
        if (root) std::cout << s.str() << " (the penalty pushes them out)" << std::endl;
      }
      // No work at t = 0.
      energy_ = 0;
    }
  }

  Params p_;
  std::string name_;
  double fs_, soft_, thick_, mus_, mud_, dc_;
  int interval_;
  double cap_;
  std::vector<char> slavePart_;
  FaceSet F_;
  ScalarView rho0_;
  double faceSize_ = 0, margin_ = 0, rmax_ = 0, stiffnessDt_ = 0;
  IntView candStart_, candFace_;
  ScalarView pen_, pres_;
  int numSlaves_ = 0, stepsSinceSearch_ = 0;
  bool initialised_ = false;
  double energy_ = 0, lastPower_ = 0, maxPenetration_ = 0, maxPressure_ = 0;
  std::array<double, 3> force_{0, 0, 0};
  long long active_ = 0;
};

}  // namespace

SHRIKE_REGISTER(ContactInterface, ParticleSurfaceContact, "Particles to Surface",
                "Penalty contact of SPH particles (slaves) with the exterior faces of FE parts "
                "(masters: solids, two-sided shells, rigid bodies); theory.md §5.")

}  // namespace shrike

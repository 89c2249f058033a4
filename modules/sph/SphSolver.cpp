#include "modules/sph/SphSolver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Kokkos_ScatterView.hpp>

#include "core/Registry.hpp"
#include "core/Scheduler.hpp"
#include "core/Simulation.hpp"
#include "core/io/Checkpoint.hpp"
#include "modules/materials/Material.hpp"
#include "modules/materials/Tensor.hpp"
#include "modules/sph/Kernel.hpp"

namespace shrike {

namespace {
Spec sphSectionSpec() {
  Spec s("Options of the SPH solver shared by every SPH part (LS-DYNA *CONTROL_SPH).");
  s.real("Linear Viscosity", 1.0, "", "Monaghan artificial viscosity, linear coefficient a")
      .nonNegative();
  s.real("Quadratic Viscosity", 2.0, "", "Monaghan artificial viscosity, quadratic coefficient b")
      .nonNegative();
  s.real("CFL", 0.3, "", "Courant number C_sph of the SPH time step (theory.md eq. 18)")
      .positive()
      .max(1);
  s.real("Skin", 0.1, "",
         "Verlet skin of the neighbour list, as a fraction of the largest initial h")
      .nonNegative();
  s.string("Form", "Standard",
           "pair stress term of the momentum and energy sums: 'Standard' sigma_i/rho_i^2 + "
           "sigma_k/rho_k^2 (theory.md eq. 13, LS-DYNA FORM=0); 'Fluid' (sigma_i + sigma_k)/"
           "(rho_i rho_k), which keeps a contact discontinuity between densities in equilibrium "
           "(theory.md eq. 13b); 'Renormalized' the standard form with each particle's kernel "
           "gradient corrected by B^{-1} (LS-DYNA FORM=1; theory.md eq. 13c), exact for linear "
           "fields also near free surfaces")
      .oneOf({"Standard", "Fluid", "Renormalized"});
  s.boolean("Gradient Correction", true,
            "normalise the velocity gradient so that linear fields are reproduced exactly");
  s.real("Min Density Ratio", 1e-3, "",
         "floor of a particle's density as a fraction of its material's density (theory.md "
         "eq. 28a): spray particles with a handful of neighbours get meaningless velocity "
         "divergences, and the density they integrate can underflow to zero (infinite volume)")
      .positive()
      .max(1);
  return s;
}
const bool kSection = registerSection("SPH", "SPH solver options", sphSectionSpec);
}  // namespace

SphSolver& sphSolver(Model& model) {
  return model.scheduler->ensure<SphSolver>([&] {
    const Params p = model.input.sublist("SPH");
    SphOptions o;
    o.linearViscosity = p.real("Linear Viscosity");
    o.quadraticViscosity = p.real("Quadratic Viscosity");
    o.cfl = p.real("CFL");
    o.skinFactor = p.real("Skin");
    o.gradientCorrection = p.boolean("Gradient Correction");
    o.fluidForm = p.string("Form") == "Fluid";
    o.renormalized = p.string("Form") == "Renormalized";
    o.minDensityRatio = p.real("Min Density Ratio");
    o.reproducible = model.input.sublist("Parallel").boolean("Reproducible");
    if (o.renormalized && !o.gradientCorrection)
      p.fail("Form = 'Renormalized' needs 'Gradient Correction' = true");
    return std::make_shared<SphSolver>(o);
  });
}

void SphSolver::noteInitialH(double h0max) {
  // Set while every rank still holds every particle, so the skin is the same on all ranks.
  skin_ = std::max(skin_, opt_.skinFactor * h0max);
}

void SphSolver::setPartLimits(int part, double hmin, double hmax, double vmax) {
  if (int(hmin_.size()) <= part) {
    hmin_.resize(size_t(part) + 1, 0), hmax_.resize(size_t(part) + 1, 1e30);
    vmax_.resize(size_t(part) + 1, 0);
  }
  hmin_[size_t(part)] = hmin, hmax_[size_t(part)] = hmax, vmax_[size_t(part)] = vmax;
}

void SphSolver::deactivateFast(Model& model) {
  bool any = false;
  for (double v : vmax_) any = any || v > 0;
  if (!any) return;
  auto& P = model.particles;
  const int np = int(vmax_.size());
  ScalarView lim("sph.vmax", np);
  auto hl = Kokkos::create_mirror_view(lim);
  for (int p = 0; p < np; ++p) hl(p) = vmax_[size_t(p)];
  Kokkos::deep_copy(lim, hl);
  auto v = P.v;
  auto st = P.status;
  auto part = P.part;
  auto S = P.S;
  // theory.md §3.3: |v^{n+1/2}| > v_max deactivates. Ghosts too, from their refreshed
  // velocities: every rank then agrees on the status of the pairs it sums without waiting for
  // the owner's status in the next Stress refresh.
  Kokkos::parallel_for(
      "shrike::sph_max_velocity", RangePolicy(0, P.size()), KOKKOS_LAMBDA(int i) {
        const int p = part(i);
        if (st(i) != kActive || p >= np || !(lim(p) > 0)) return;
        const double v2 = v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2);
        if (v2 > lim(p) * lim(p)) {
          st(i) = kDeactivated;
          for (int k = 0; k < 6; ++k) S(i, k) = 0;
        }
      });
}

void SphSolver::run(Phase phase, Model& model) {
  switch (phase) {
    case Phase::Neighbours:
      buildNeighbours(model);
      break;
    case Phase::Rates:
      computeRates(model);
      break;
    case Phase::Materials:
      updateMaterials(model);
      break;
    case Phase::Forces:
      computeForces(model);
      break;
    case Phase::Update:
      advanceEnergy(model);
      break;
    default:
      break;
  }
}

// ---------------------------------------------------------------------- neighbours ---

double SphSolver::interactionRange(const Model& model) const {
  const auto& P = model.particles;
  auto h = P.h;
  auto hb = P.hb;
  // After a restart the list is built for the rest of the skin of the last build (see
  // buildNeighbours): h up to the larger of h and its reference, one skin more.
  const bool restart = model.restartRebuild && !model.restartExact;
  double hmax = 0;
  Kokkos::parallel_reduce(
      "shrike::sph_hmax", RangePolicy(0, P.numOwned),
      KOKKOS_LAMBDA(int i, double& m) {
        const double hi = restart && hb(i) > h(i) ? hb(i) : h(i);
        m = hi > m ? hi : m;
      },
      Kokkos::Max<double>(hmax));
  hmax = std::max(hmax, 0.0);  // no particles on this rank
  const double skin = skin_ >= 0 ? skin_ : opt_.skinFactor * hmax;
  return CubicSpline::kSupport * (1 + opt_.hMargin) * hmax + (restart ? 2 : 1) * skin;
}

// Restart: the skin reference (xb, hb) came back with the particle fields, valid for whatever
// particles this rank holds once the restart has placed them; the list itself is rebuilt at
// the next step. Not numOwned now: the state is read before the particles go back to their
// ranks, and a count that differs from the one after the placement made the first step a
// fresh rebuild where the uninterrupted run kept its list (a restart on 2 ranks then differed
// from the uninterrupted run in the order of its sums, and so in round-off that grows).
void SphSolver::loadState(const StateReader&, Model&) {
  builtFor_ = kRestored;
}

// The pair list of the rates and forces (theory.md §6.4): ordered by the items' keys, or (not
// reproducible) a half list over the owned particles by index, visited in memory order.
NeighbourList SphSolver::pairList(const Vec3View& x, const ScalarView& h, const ParticleSet& P,
                                  double skinFactor) {
  if (opt_.reproducible) {
    GidView key = P.key;
    if (key.extent(0) < size_t(P.size())) {
      // No scheduler rebuild set the keys (a solver driven directly): the global ids, no mirrors.
      key = GidView("sph.key", size_t(P.size()));
      auto gid = P.gid;
      Kokkos::parallel_for(
          "shrike::sph_keys", RangePolicy(0, P.size()),
          KOKKOS_LAMBDA(int i) { key(i) = ParticleSet::orderKey(gid(i)); });
    }
    return buildOrderedHalfList(x, h, key, P.numOwned, P.size(), opt_.hMargin, skinFactor * skin_,
                                &list_, &P.status);
  }
  NeighbourList nl =
      buildNeighbourList(x, h, P.numOwned, P.size(), opt_.hMargin, skinFactor * skin_,
                         /*half=*/true, &list_, &P.status);
  nl.order = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "neighbours.order"),
                     size_t(P.numOwned));
  auto order = nl.order;
  Kokkos::parallel_for(
      "shrike::neighbour_memory_order", RangePolicy(0, P.numOwned),
      KOKKOS_LAMBDA(int i) { order(i) = i; });
  return nl;
}

bool SphSolver::needsRebuild(const Model& model) const {
  const auto& P = model.particles;
  if ((builtFor_ != P.numOwned && builtFor_ != kRestored) || skin_ < 0) return true;
  auto x = P.x;
  auto h = P.h;
  auto xb = P.xb;
  auto hb = P.hb;
  auto st = P.status;
  const double half2 = 0.25 * skin_ * skin_;
  const double grow = 1 + opt_.hMargin;
  int stale = 0;
  // Deactivated particles (over the part's Max Velocity) interact with nothing: however far
  // they fly, they need no new pairs.
  Kokkos::parallel_reduce(
      "shrike::sph_skin_check", RangePolicy(0, P.numOwned),
      KOKKOS_LAMBDA(int i, int& s) {
        if (st(i) != kActive) return;
        const double dx = x(i, 0) - xb(i, 0), dy = x(i, 1) - xb(i, 1), dz = x(i, 2) - xb(i, 2);
        if (dx * dx + dy * dy + dz * dz > half2 || h(i) > grow * hb(i)) s = 1;
      },
      Kokkos::Max<int>(stale));
  return stale > 0;  // the Max reducer starts from INT_MIN
}

void SphSolver::buildNeighbours(Model& model) {
  auto& P = model.particles;
  if (!model.rebuild && builtFor_ == P.numOwned) return;
  if (skin_ < 0) throw std::logic_error("SPH solver: no part set the neighbour skin");
  if (model.restartExact) {
    // The list of the last rebuild, exactly: from its positions, h and particle order.
    list_ = pairList(P.xb, P.hb, P);
    builtFor_ = P.numOwned;
    return;
  }
  if (model.restartRebuild) {
    // The rebuild after a restart, where the uninterrupted run kept its list: the reference
    // (xb, hb) stays, so the next rebuild comes at the same step. Until then every particle
    // stays within half a skin of xb, hence within a skin of x now, and h below (1 + margin)
    // hb: pairs within 2 max(h, hb) (1 + margin) + 2 skin now cover every pair that can
    // interact. Pairs beyond the kernel's support add exact zeros.
    auto h = P.h;
    auto hb = P.hb;
    ScalarView hr("sph.hRestart", size_t(P.size()));
    Kokkos::parallel_for(
        "shrike::sph_restart_h", RangePolicy(0, P.size()),
        KOKKOS_LAMBDA(int i) { hr(i) = hb(i) > h(i) ? hb(i) : h(i); });
    list_ = pairList(P.x, hr, P, 2);
    builtFor_ = P.numOwned;  // the particles migrated with their reference
    return;
  }
  list_ = pairList(P.x, P.h, P);
  Kokkos::deep_copy(Kokkos::subview(P.xb, std::make_pair(0, P.numOwned), Kokkos::ALL),
                    Kokkos::subview(P.x, std::make_pair(0, P.numOwned), Kokkos::ALL));
  Kokkos::deep_copy(Kokkos::subview(P.hb, std::make_pair(0, P.numOwned)),
                    Kokkos::subview(P.h, std::make_pair(0, P.numOwned)));
  builtFor_ = P.numOwned;
}

// -------------------------------------------------------------------------- scratch ---

template <int N>
SphSolver::Scratch<N> SphSolver::packScratch(int count) {
  const size_t need = size_t(N) * size_t(count);
  if (pack_.extent(0) < need)
    pack_ = Kokkos::View<double*, MemSpace>("sph.pack", need + need / 16 + 64);
  return Scratch<N>(pack_.data(), size_t(count));
}

template <int N>
SphSolver::Scratch<N> SphSolver::sumScratch(int count) {
  const size_t need = size_t(N) * size_t(count);
  if (sums_.extent(0) < need)
    sums_ = Kokkos::View<double*, MemSpace>("sph.sums", need + need / 16 + 64);
  Kokkos::deep_copy(Kokkos::subview(sums_, std::make_pair(size_t(0), need)), 0.0);
  return Scratch<N>(sums_.data(), size_t(count));
}

double SphSolver::scratchBytes() const {
  return sizeof(double) * double(pack_.extent(0) + sums_.extent(0) + divv_.extent(0));
}

// ---------------------------------------------------------------------------- rates ---

void SphSolver::computeRates(Model& model) {
  deactivateFast(model);
  auto& P = model.particles;
  const int n = P.numOwned;
  auto x = P.x;
  auto v = P.v;
  auto m = P.m;
  auto rho = P.rho;
  auto h = P.h;
  auto st = P.status;
  auto drho = P.drho;
  auto D = P.D;
  auto W = P.W;
  auto nb = P.neighbours;
  auto off = list_.offsets;
  auto list = list_.list;
  const bool correct = opt_.gradientCorrection;
  const bool renorm = opt_.renormalized;
  auto Bv = P.Binv;
  if (int(divv_.extent(0)) < n) divv_ = ScalarView("sph.divv", n);
  auto divv = divv_;
  // The rates of the step just taken, x^n -> x^{n+1} with v^{n+1/2}, are evaluated on the
  // midpoint configuration x^{n+1/2} = x^{n+1} - dt/2 v^{n+1/2} (Hughes and Winget 1980): the
  // density update is then second order, and a rigid rotation gives an exactly antisymmetric
  // velocity gradient whose Hughes-Winget rotation is the body's own rotation over the step.
  // On the end configuration x^{n+1} the same motion shows a spurious stretching of
  // (omega^2 dt / 2) in the plane of rotation (VERIFICATION.md case 2).
  const double half = 0.5 * model.t.dtPrev;

  // Pair sums over the ordered half list (theory.md §6.4): each pair once, at the item of the
  // smaller key, added to both items (to owned ones only), the centres visited in key order so
  // that every particle's sum has one order on any number of ranks. Accumulators per
  // particle: drho, L (9), the symmetric B (6: r_ik and grad_i W_ik are parallel), neighbour
  // count.
  // One record per particle (ghosts included) with what a pair reads of its partner: the
  // midpoint position x - dt/2 v, the velocity, h, the volume m/rho and the mass, side by
  // side so that a neighbour costs one or two cache lines instead of one per field, and the
  // volume divided once per particle rather than once per pair.
  const int nTot = P.size();
  auto R = packScratch<9>(nTot);
  Kokkos::parallel_for(
      "shrike::sph_rates_pack", RangePolicy(0, nTot), KOKKOS_LAMBDA(int i) {
        SHRIKE_UNROLL
        for (int d = 0; d < 3; ++d) R(i, d) = x(i, d) - half * v(i, d), R(i, 3 + d) = v(i, d);
        R(i, 6) = h(i), R(i, 7) = m(i) / rho(i), R(i, 8) = m(i);
      });
  auto acc = sumScratch<17>(n);
  auto sacc = Kokkos::Experimental::create_scatter_view(acc);
  auto order = list_.order;
  Kokkos::parallel_for(
      "shrike::sph_rates_pairs", RangePolicy(0, list_.numCentres), KOKKOS_LAMBDA(int j) {
        const int i = order(j);
        if (st(i) != kActive) return;
        auto A = sacc.access();
        const double xi[3] = {R(i, 0), R(i, 1), R(i, 2)};
        const double vi[3] = {R(i, 3), R(i, 4), R(i, 5)};
        const double hi = R(i, 6), Vi = R(i, 7), mi = R(i, 8);
        double sum[17] = {0};  // particle i's sums, kept in registers; k's are scattered
        for (int s = off(i); s < off(i + 1); ++s) {
          const int k = list(s);
          if (st(k) != kActive) continue;
          const double r[3] = {xi[0] - R(k, 0), xi[1] - R(k, 1), xi[2] - R(k, 2)};
          const double hik = 0.5 * (hi + R(k, 6));
          double r2, g;
          if (!CubicSpline::pairGradient(r, hik, r2, g)) continue;
          // grad_i W_ik = g r. With dv = v_k - v_i:
          // theory.md eq. (12): drho_i/dt = sum_k m_k v_ik . grad_i W_ik (v_ik = -dv); the
          // same pair gives particle k the same expression with m_i (both factors flip).
          // eq. (15): L_i += V_k (v_k - v_i) (x) grad_i W_ik = (g V_k dv) (x) r, and L_k the
          // same tensor with V_i; B likewise with r_ik (x) grad_i W_ik = g r (x) r (its pair
          // term enters with a minus sign), in Voigt order xx yy zz xy yz zx.
          const double dv[3] = {R(k, 3) - vi[0], R(k, 4) - vi[1], R(k, 5) - vi[2]};
          const double dvg = g * (dv[0] * r[0] + dv[1] * r[1] + dv[2] * r[2]);
          const double gk = g * R(k, 7);
          const double ak[3] = {gk * dv[0], gk * dv[1], gk * dv[2]};
          const double bk[3] = {-gk * r[0], -gk * r[1], -gk * r[2]};
          sum[0] -= R(k, 8) * dvg;
          SHRIKE_UNROLL
          for (int a = 0; a < 3; ++a) SHRIKE_UNROLL
          for (int b = 0; b < 3; ++b) sum[1 + 3 * a + b] += ak[a] * r[b];
          sum[10] += bk[0] * r[0], sum[11] += bk[1] * r[1], sum[12] += bk[2] * r[2];
          sum[13] += bk[0] * r[1], sum[14] += bk[1] * r[2], sum[15] += bk[2] * r[0];
          sum[16] += 1;
          if (k < n) {
            const double gi = g * Vi;
            const double ai[3] = {gi * dv[0], gi * dv[1], gi * dv[2]};
            const double bi[3] = {-gi * r[0], -gi * r[1], -gi * r[2]};
            A(k, 0) -= mi * dvg;
            SHRIKE_UNROLL
            for (int a = 0; a < 3; ++a) SHRIKE_UNROLL
            for (int b = 0; b < 3; ++b) A(k, 1 + 3 * a + b) += ai[a] * r[b];
            A(k, 10) += bi[0] * r[0], A(k, 11) += bi[1] * r[1], A(k, 12) += bi[2] * r[2];
            A(k, 13) += bi[0] * r[1], A(k, 14) += bi[1] * r[2], A(k, 15) += bi[2] * r[0];
            A(k, 16) += 1;
          }
        }
        if (i >= n) return;  // a ghost's row: its partners' terms only
        SHRIKE_UNROLL
        for (int q = 0; q < 17; ++q) A(i, q) += sum[q];
      });
  Kokkos::Experimental::contribute(acc, sacc);

  Kokkos::parallel_for(
      "shrike::sph_rates", RangePolicy(0, n), KOKKOS_LAMBDA(int i) {
        double dr = acc(i, 0);
        double L[3][3], B[3][3];
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) L[a][b] = acc(i, 1 + 3 * a + b);
        B[0][0] = acc(i, 10), B[1][1] = acc(i, 11), B[2][2] = acc(i, 12);
        B[0][1] = B[1][0] = acc(i, 13);
        B[1][2] = B[2][1] = acc(i, 14);
        B[2][0] = B[0][2] = acc(i, 15);
        const int count = int(acc(i, 16));
        bool corrected = false;
        for (int q = 0; q < 9; ++q) Bv(i, q) = (q % 4 == 0) ? 1.0 : 0.0;
        if (correct && count >= 4) {
          // L <- L B^{-1} (theory.md eq. 15a) when B is well conditioned.
          double Bi[3][3];
          const double det = invert3(B, Bi);
          if (det > 1e-3) {
            // Where B is nearly singular (particles nearly in a plane or a line) its inverse
            // would amplify noise: the correction is kept while |B^{-1}|_F^2 < 300, which
            // admits the corners of a lattice block (B ~ I/8 there).
            double nrm = 0;
            for (int a = 0; a < 3; ++a)
              for (int b = 0; b < 3; ++b) nrm += Bi[a][b] * Bi[a][b];
            if (nrm < 300.0) {
              corrected = true;
              for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) Bv(i, 3 * a + b) = Bi[a][b];
              double C[3][3];
              for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) {
                  C[a][b] = 0;
                  for (int c = 0; c < 3; ++c) C[a][b] += L[a][c] * Bi[c][b];
                }
              for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) L[a][b] = C[a][b];
            }
          }
        }
        // Renormalized form: the continuity rate from the corrected divergence (eq. 12c).
        if (renorm && corrected) dr = -rho(i) * (L[0][0] + L[1][1] + L[2][2]);
        drho(i) = dr;
        nb(i) = count;
        // theory.md eqs. (16): strain rate and spin.
        D(i, 0) = L[0][0], D(i, 1) = L[1][1], D(i, 2) = L[2][2];
        D(i, 3) = 0.5 * (L[0][1] + L[1][0]);
        D(i, 4) = 0.5 * (L[1][2] + L[2][1]);
        D(i, 5) = 0.5 * (L[2][0] + L[0][2]);
        W(i, 0) = 0.5 * (L[1][2] - L[2][1]);
        W(i, 1) = 0.5 * (L[2][0] - L[0][2]);
        W(i, 2) = 0.5 * (L[0][1] - L[1][0]);
        divv(i) = L[0][0] + L[1][1] + L[2][2];
      });

  // Density and smoothing length to time n with the rates at n-1/2 (theory.md eqs. 12, 28).
  const double dt = model.t.dtPrev;
  if (dt <= 0) return;
  const int np = int(hmin_.size());
  Kokkos::View<double* [2], Layout, MemSpace> lim("sph.hlimits", np);
  auto hl = Kokkos::create_mirror_view(lim);
  for (int p = 0; p < np; ++p) hl(p, 0) = hmin_[size_t(p)], hl(p, 1) = hmax_[size_t(p)];
  Kokkos::deep_copy(lim, hl);
  auto h0 = P.h0;
  auto part = P.part;
  auto mat = P.material;
  if (densityFloor_.extent(0) == 0) {
    const MaterialLibrary& lib = materials(model);
    densityFloor_ = ScalarView("sph.density_floor", size_t(std::max(lib.size(), 1)));
    auto hf = Kokkos::create_mirror_view(densityFloor_);
    for (int k = 0; k < lib.size(); ++k) hf(k) = opt_.minDensityRatio * lib[k].density();
    Kokkos::deep_copy(densityFloor_, hf);
  }
  auto rhoFloor = densityFloor_;
  Kokkos::parallel_for(
      "shrike::sph_advance_density", RangePolicy(0, n), KOKKOS_LAMBDA(int i) {
        if (st(i) != kActive) return;
        // drho/dt = -rho div v integrated exactly over the step (rho stays positive in a
        // free expansion, where a forward-Euler step can drive it below zero), and h with it:
        // dh/dt = -h/(3 rho) drho/dt gives h ~ rho^(-1/3). theory.md eq. (28a): not below the
        // floor (the exponential of a spray particle's meaningless divergence underflows).
        double ratio = kmath::exp(dt * drho(i) / rho(i));
        const double lowest = rhoFloor(mat(i));
        if (rho(i) * ratio < lowest) ratio = rho(i) > lowest ? lowest / rho(i) : 1.0;
        rho(i) *= ratio;
        const double hn = h(i) / kmath::cbrt(ratio);
        const double lo = lim(part(i), 0) * h0(i), hi = lim(part(i), 1) * h0(i);
        h(i) = hn < lo ? lo : (hn > hi ? hi : hn);
      });
}

// ------------------------------------------------------------------------ materials ---

void SphSolver::updateMaterials(Model& model) {
  auto& P = model.particles;
  MaterialPoints pts;
  pts.count = P.numOwned;
  pts.material = P.material, pts.status = P.status, pts.rho = P.rho, pts.e = P.e;
  pts.p = P.p, pts.c = P.c, pts.epsp = P.epsp, pts.S = P.S, pts.D = P.D, pts.W = P.W;
  pts.damage = P.damage;
  pts.T = P.temperature;
  const MaterialLibrary& lib = materials(model);
  lib.update(pts, model.t.dtPrev);
}

// --------------------------------------------------------------------------- forces ---

void SphSolver::computeForces(Model& model) {
  auto& P = model.particles;
  const int n = P.numOwned;
  auto x = P.x;
  auto v = P.vs;  // velocity at t^n (theory.md §8)
  auto a = P.a;
  auto m = P.m;
  auto rho = P.rho;
  auto h = P.h;
  auto p = P.p;
  auto c = P.c;
  auto S = P.S;
  auto st = P.status;
  auto de = P.de;
  auto off = list_.offsets;
  auto list = list_.list;
  const double qa = opt_.linearViscosity, qb = opt_.quadraticViscosity;
  const bool fluid = opt_.fluidForm;
  const bool renorm = opt_.renormalized;
  auto Bv = P.Binv;
  // One record per particle (ghosts included) with what a pair reads of its partner:
  // position, velocity at t^n, h, rho, c, m and the stress term T = sigma / rho^2 (standard
  // and renormalized forms) or sigma (fluid form), sigma = -p I + S: 16 numbers, two cache
  // lines, and the stress divided once per particle instead of once per pair.
  const int nTot = P.size();
  auto R = packScratch<16>(nTot);
  Kokkos::parallel_for(
      "shrike::sph_forces_pack", RangePolicy(0, nTot), KOKKOS_LAMBDA(int i) {
        SHRIKE_UNROLL
        for (int d = 0; d < 3; ++d) R(i, d) = x(i, d), R(i, 3 + d) = v(i, d);
        R(i, 6) = h(i), R(i, 7) = rho(i), R(i, 8) = c(i), R(i, 9) = m(i);
        const double s = fluid ? 1.0 : 1.0 / (rho(i) * rho(i));
        R(i, 10) = (S(i, 0) - p(i)) * s, R(i, 11) = (S(i, 1) - p(i)) * s;
        R(i, 12) = (S(i, 2) - p(i)) * s, R(i, 13) = S(i, 3) * s;
        R(i, 14) = S(i, 4) * s, R(i, 15) = S(i, 5) * s;
      });
  // Pair forces over the ordered half list (as the rates): f_ki = -f_ik, so a pair is
  // evaluated once and applied to both particles (momentum conserved pair by pair), to owned
  // ones only.
  auto acc = sumScratch<4>(n);
  auto sacc = Kokkos::Experimental::create_scatter_view(acc);
  auto order = list_.order;
  Kokkos::parallel_for(
      "shrike::sph_forces_pairs", RangePolicy(0, list_.numCentres), KOKKOS_LAMBDA(int j) {
        const int i = order(j);
        if (st(i) != kActive) return;
        auto F = sacc.access();
        const double xi[3] = {R(i, 0), R(i, 1), R(i, 2)};
        const double vi[3] = {R(i, 3), R(i, 4), R(i, 5)};
        const double hi = R(i, 6), rhoi = R(i, 7), ci = R(i, 8), mi = R(i, 9);
        // sigma_i / rho_i^2 (standard form) or sigma_i / rho_i (fluid form, divided by
        // rho_k per pair).
        const double fs = fluid ? 1.0 / rhoi : 1.0;
        const double Ai[6] = {R(i, 10) * fs, R(i, 11) * fs, R(i, 12) * fs,
                              R(i, 13) * fs, R(i, 14) * fs, R(i, 15) * fs};
        double fi[4] = {0, 0, 0, 0};  // particle i's sums in registers; k's are scattered
        for (int s = off(i); s < off(i + 1); ++s) {
          const int k = list(s);
          if (st(k) != kActive) continue;
          const double r[3] = {xi[0] - R(k, 0), xi[1] - R(k, 1), xi[2] - R(k, 2)};
          const double hik = 0.5 * (hi + R(k, 6));
          double r2, g;
          if (!CubicSpline::pairGradient(r, hik, r2, g)) continue;
          const double grad[3] = {g * r[0], g * r[1], g * r[2]};
          const double vik[3] = {vi[0] - R(k, 3), vi[1] - R(k, 4), vi[2] - R(k, 5)};
          const double rhok = R(k, 7);
          // theory.md eq. (17): Monaghan viscosity for approaching pairs.
          const double vr = vik[0] * r[0] + vik[1] * r[1] + vik[2] * r[2];
          double Pi = 0;
          if (vr < 0) {
            const double mu = hik * vr / (r2 + 0.01 * hik * hik);
            Pi = (-qa * 0.5 * (ci + R(k, 8)) * mu + qb * mu * mu) / (0.5 * (rhoi + rhok));
          }
          const double Ak[6] = {R(k, 10), R(k, 11), R(k, 12), R(k, 13), R(k, 14), R(k, 15)};
          double f[3];
          if (renorm) {
            // theory.md eq. (13c): (A_i B_i^{-1} + A_k B_k^{-1} - Pi I) grad_i W_ik.
            double gi[3], gk[3];
            SHRIKE_UNROLL
            for (int q = 0; q < 3; ++q) {
              gi[q] =
                  Bv(i, 3 * q) * grad[0] + Bv(i, 3 * q + 1) * grad[1] + Bv(i, 3 * q + 2) * grad[2];
              gk[q] =
                  Bv(k, 3 * q) * grad[0] + Bv(k, 3 * q + 1) * grad[1] + Bv(k, 3 * q + 2) * grad[2];
            }
            f[0] = Ai[0] * gi[0] + Ai[3] * gi[1] + Ai[5] * gi[2] + Ak[0] * gk[0] + Ak[3] * gk[1] +
                   Ak[5] * gk[2] - Pi * grad[0];
            f[1] = Ai[3] * gi[0] + Ai[1] * gi[1] + Ai[4] * gi[2] + Ak[3] * gk[0] + Ak[1] * gk[1] +
                   Ak[4] * gk[2] - Pi * grad[1];
            f[2] = Ai[5] * gi[0] + Ai[4] * gi[1] + Ai[2] * gi[2] + Ak[5] * gk[0] + Ak[4] * gk[1] +
                   Ak[2] * gk[2] - Pi * grad[2];
          } else {
            // theory.md eq. (13) / (13b): T = A_i + A_k - Pi I, then T . grad.
            double T[6];
            if (fluid) {
              // (sigma_i + sigma_k) / (rho_i rho_k) = (A_i + sigma_k / rho_i) / rho_k.
              const double ri = 1.0 / rhoi, rk = 1.0 / rhok;
              SHRIKE_UNROLL
              for (int q = 0; q < 6; ++q) T[q] = (Ai[q] + Ak[q] * ri) * rk;
            } else {
              SHRIKE_UNROLL
              for (int q = 0; q < 6; ++q) T[q] = Ai[q] + Ak[q];
            }
            T[0] -= Pi, T[1] -= Pi, T[2] -= Pi;
            f[0] = T[0] * grad[0] + T[3] * grad[1] + T[5] * grad[2];
            f[1] = T[3] * grad[0] + T[1] * grad[1] + T[4] * grad[2];
            f[2] = T[5] * grad[0] + T[4] * grad[1] + T[2] * grad[2];
          }
          // theory.md eqs. (13), (14): a_i += m_k f, de_i -= m_k/2 v_ik . f; for k the pair
          // vector flips and v_ki = -v_ik: a_k -= m_i f, de_k -= m_i/2 v_ik . f.
          const double w = vik[0] * f[0] + vik[1] * f[1] + vik[2] * f[2];
          const double mk = R(k, 9);
          fi[0] += mk * f[0], fi[1] += mk * f[1], fi[2] += mk * f[2];
          fi[3] -= 0.5 * mk * w;
          if (k < n) {
            F(k, 0) -= mi * f[0], F(k, 1) -= mi * f[1], F(k, 2) -= mi * f[2];
            F(k, 3) -= 0.5 * mi * w;
          }
        }
        if (i >= n) return;  // a ghost's row: its partners' terms only
        SHRIKE_UNROLL
        for (int d = 0; d < 4; ++d) F(i, d) += fi[d];
      });
  Kokkos::Experimental::contribute(acc, sacc);
  Kokkos::parallel_for(
      "shrike::sph_forces", RangePolicy(0, n), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) a(i, d) = acc(i, d);
        de(i) = acc(i, 3);
      });
}

void SphSolver::advanceEnergy(Model& model) {
  auto& P = model.particles;
  auto e = P.e;
  auto de = P.de;
  auto st = P.status;
  const double dt = model.t.dt;
  Kokkos::parallel_for(
      "shrike::sph_advance_energy", RangePolicy(0, P.numOwned), KOKKOS_LAMBDA(int i) {
        if (st(i) == kActive) e(i) += dt * de(i);
      });
}

// ------------------------------------------------------------------------ time step ---

double SphSolver::stableTimeStep(const Model& model) const {
  const auto& P = model.particles;
  auto h = P.h;
  auto c = P.c;
  auto st = P.status;
  auto divv = divv_;
  const bool haveDiv = int(divv_.extent(0)) >= P.numOwned;
  const double qa = opt_.linearViscosity, qb = opt_.quadraticViscosity;
  double dt = 1e300;
  // theory.md eqs. (18)-(19).
  Kokkos::parallel_reduce(
      "shrike::sph_time_step", RangePolicy(0, P.numOwned),
      KOKKOS_LAMBDA(int i, double& mn) {
        if (st(i) != kActive) return;
        const double dv = haveDiv ? divv(i) : 0.0;
        const double Q = qa * c(i) + (dv < 0 ? qb * h(i) * (-dv) : 0.0);
        const double t = h(i) / (Q + kmath::sqrt(Q * Q + c(i) * c(i)));
        mn = t < mn ? t : mn;
      },
      Kokkos::Min<double>(dt));
  return opt_.cfl * dt;
}

// The particle with the smallest step of eqs. (18)-(19), on the host (only when the step has
// collapsed, for the message).
std::string SphSolver::timeStepItem(const Model& model) const {
  const auto& P = model.particles;
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), P.h);
  auto c = Kokkos::create_mirror_view_and_copy(HostSpace(), P.c);
  auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), P.status);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), P.gid);
  auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), P.part);
  auto divv = Kokkos::create_mirror_view_and_copy(HostSpace(), divv_);
  const bool haveDiv = int(divv.extent(0)) >= P.numOwned;
  const double qa = opt_.linearViscosity, qb = opt_.quadraticViscosity;
  int best = -1;
  double bestDt = 0;
  for (int i = 0; i < P.numOwned; ++i) {
    if (st(i) != kActive) continue;
    const double dv = haveDiv ? divv(i) : 0.0;
    const double Q = qa * c(i) + (dv < 0 ? qb * h(i) * (-dv) : 0.0);
    const double t = h(i) / (Q + std::sqrt(Q * Q + c(i) * c(i)));
    if (best < 0 || t < bestDt || std::isnan(t)) best = i, bestDt = t;
    if (std::isnan(t)) break;
  }
  if (best < 0) return "";
  std::ostringstream s;
  s << "particle " << gid(best) << " of part '"
    << (size_t(part(best)) < model.partNames.size() ? model.partNames[size_t(part(best))] : "?")
    << "' at x = (" << x(best, 0) << ", " << x(best, 1) << ", " << x(best, 2)
    << "): h = " << h(best) << ", c = " << c(best) << ", step " << opt_.cfl * bestDt;
  return s.str();
}

}  // namespace shrike

#include "modules/fem/SolidSolver.hpp"

#include <Kokkos_ScatterView.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Scheduler.hpp"
#include "core/io/Checkpoint.hpp"
#include "core/Simulation.hpp"
#include "modules/fem/Hex8.hpp"
#include "modules/materials/Material.hpp"
#include "modules/materials/Tensor.hpp"

namespace shrike {

namespace {
Spec solidSectionSpec() {
  Spec s("Options of the finite-element solver shared by every solid (hex8) part.");
  s.real("Bulk Viscosity Linear", 0.06, "",
         "linear bulk viscosity coefficient C_L (LS-DYNA *CONTROL_BULK_VISCOSITY Q2)")
      .nonNegative();
  s.real("Bulk Viscosity Quadratic", 1.5, "",
         "quadratic bulk viscosity coefficient C_Q (LS-DYNA Q1)")
      .nonNegative();
  s.real("CFL", 0.9, "", "Courant number of the element time step (theory.md eq. (35))")
      .positive()
      .max(1);
  s.real("Erosion Time Step", 0, "ms",
         "a deformable hex8 element whose time step (with the CFL factor) falls below this, or "
         "whose volume becomes non-positive, is eroded: no stress, no force, its mass stays on "
         "its nodes (LS-DYNA *CONTROL_TIMESTEP ERODE = 1 with TSMIN; for Lagrangian birds). "
         "0: never")
      .nonNegative();
  return s;
}
const bool kSection = registerSection("FE", "finite-element solver options", solidSectionSpec);

MaterialPoints pointsOf(const ElementBlockData& E) {
  MaterialPoints pts;
  pts.count = int(E.p.extent(0));
  pts.material = E.pointMaterial;
  pts.status = E.pointStatus;
  pts.rho = E.rho, pts.e = E.e, pts.p = E.p, pts.c = E.c, pts.epsp = E.epsp;
  pts.damage = E.damage;
  pts.T = E.temperature;
  pts.S = E.S, pts.D = E.D, pts.W = E.W;
  return pts;
}

bool isSolid(const ElementBlockData& E) {
  return E.type == ElementType::Hex8 && E.body < 0;
}
}  // namespace

SolidSolver& solidSolver(Model& model) {
  return model.scheduler->ensure<SolidSolver>([&] {
    const Params p = model.input.sublist("FE");
    SolidOptions o;
    o.linearQ = p.real("Bulk Viscosity Linear");
    o.quadraticQ = p.real("Bulk Viscosity Quadratic");
    o.cfl = p.real("CFL");
    o.erosionStep = p.real("Erosion Time Step");
    return std::make_shared<SolidSolver>(o);
  });
}

void SolidSolver::run(Phase phase, Model& model) {
  switch (phase) {
    case Phase::Rates:
      computeRates(model);
      break;
    case Phase::Materials:
      updateMaterials(model);
      break;
    case Phase::Forces:
      computeForces(model);
      break;
    default:
      break;
  }
}

// theory.md eqs. (31)-(32): L = sum_a v_a (x) B_a / V at x^{n-1/2} = x^n - dt/2 v^{n-1/2};
// rho^n = m / V(x^n); e gets the first half of the work increment with the old stress.
void SolidSolver::computeRates(Model& model) {
  const double dt = model.t.dtPrev;
  auto x = model.nodes.x;
  auto v = model.nodes.v;
  gradient_.resize(model.elements.size());
  for (size_t b = 0; b < model.elements.size(); ++b) {
    auto& E = model.elements[b];
    if (!isSolid(E)) continue;
    if (int(gradient_[b].extent(0)) != E.numElements())
      gradient_[b] = Hex8GradientView("shrike::hex8_gradient", E.numElements());
    auto grad = gradient_[b];
    auto conn = E.connectivity;
    auto vol = E.volume;
    auto mass = E.mass;
    auto st = E.status;
    auto D = E.D;
    auto W = E.W;
    auto rho = E.rho;
    auto e = E.e;
    auto S = E.S;
    auto p = E.p;
    auto q = E.q;
    auto pst = E.pointStatus;
    const bool erodeInverted =
        opt_.erosionStep > 0 || E.erosionStepRatio > 0 || E.erosionJacobian > 0;
    Kokkos::parallel_for(
        "shrike::hex8_rates", RangePolicy(0, E.numElements()), KOKKOS_LAMBDA(int el) {
          double xm[8], ym[8], zm[8], xn[8], yn[8], zn[8], vv[8][3];
          SHRIKE_UNROLL
          for (int a = 0; a < 8; ++a) {
            const int n = conn(el, a);
            SHRIKE_UNROLL
            for (int d = 0; d < 3; ++d) vv[a][d] = v(n, d);
            xn[a] = x(n, 0), yn[a] = x(n, 1), zn[a] = x(n, 2);
            xm[a] = xn[a] - 0.5 * dt * vv[a][0];
            ym[a] = yn[a] - 0.5 * dt * vv[a][1];
            zm[a] = zn[a] - 0.5 * dt * vv[a][2];
          }
          double bx[8], by[8], bz[8];
          const double Vm = hex8::volumeGradient(xm, ym, zm, bx, by, bz);
          if (!(Vm > 0) && (st(el) != 0 || erodeInverted)) {
            // Inverted (or collapsed) and eroded, or erosion on: no rates, the last positive
            // volume and density kept (an eroded element carries no stress).
            st(el) = st(el) == kActive ? kEroded : st(el), pst(el) = 1;
            SHRIKE_UNROLL
            for (int k = 0; k < 6; ++k) D(el, k) = 0;
            W(el, 0) = W(el, 1) = W(el, 2) = 0;
            return;
          }
          double L[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
          SHRIKE_UNROLL
          for (int a = 0; a < 8; ++a) SHRIKE_UNROLL
          for (int i = 0; i < 3; ++i) {
            L[i][0] += vv[a][i] * bx[a];
            L[i][1] += vv[a][i] * by[a];
            L[i][2] += vv[a][i] * bz[a];
          }
          SHRIKE_UNROLL
          for (int i = 0; i < 3; ++i) SHRIKE_UNROLL
          for (int j = 0; j < 3; ++j) L[i][j] /= Vm;
          D(el, 0) = L[0][0], D(el, 1) = L[1][1], D(el, 2) = L[2][2];
          D(el, 3) = 0.5 * (L[0][1] + L[1][0]);
          D(el, 4) = 0.5 * (L[1][2] + L[2][1]);
          D(el, 5) = 0.5 * (L[2][0] + L[0][2]);
          W(el, 0) = 0.5 * (L[1][2] - L[2][1]);
          W(el, 1) = 0.5 * (L[2][0] - L[0][2]);
          W(el, 2) = 0.5 * (L[0][1] - L[1][0]);
          const double Vn = hex8::volumeGradient(xn, yn, zn, bx, by, bz);
          if (!(Vn > 0) && (st(el) != 0 || erodeInverted)) {
            st(el) = st(el) == kActive ? kEroded : st(el), pst(el) = 1;
            return;
          }
          SHRIKE_UNROLL
          for (int a = 0; a < 8; ++a)
            grad(el, a) = bx[a], grad(el, 8 + a) = by[a], grad(el, 16 + a) = bz[a];
          vol(el) = Vn;
          rho(el) = mass(el) / Vn;
          if (st(el) != 0 || dt <= 0) return;
          // First half of de = dt/rho_mid (s:D - (p + q) tr D) (theory.md eq. (34)).
          double s[6], d[6];
          SHRIKE_UNROLL
          for (int k = 0; k < 6; ++k) s[k] = S(el, k), d[k] = D(el, k);
          const double tr = d[0] + d[1] + d[2];
          e(el) += 0.5 * dt * Vm / mass(el) * (ddotSym(s, d) - (p(el) + q(el)) * tr);
        });
  }
}

void SolidSolver::updateMaterials(Model& model) {
  const double dt = model.t.dtPrev;
  MaterialLibrary& lib = materials(model);
  const double cl = opt_.linearQ, cq = opt_.quadraticQ;
  auto x = model.nodes.x;
  double dtMin = 1e30;
  for (auto& E : model.elements) {
    if (!isSolid(E)) continue;
    const MaterialPoints pts = pointsOf(E);
    const double erosionStep = opt_.erosionStep / opt_.cfl;  // before the CFL factor
    lib.update(pts, dt);
    auto conn = E.connectivity;
    auto vol = E.volume;
    auto mass = E.mass;
    auto st = E.status;
    auto pst = E.pointStatus;
    auto D = E.D;
    auto rho = E.rho;
    auto c = E.c;
    auto e = E.e;
    auto S = E.S;
    auto p = E.p;
    auto q = E.q;
    auto step0 = E.step0;
    const double stepRatio = E.erosionStepRatio, minJacobian = E.erosionJacobian;
    // Bulk viscosity q = rho l (C_Q l (tr D)^2 - C_L c tr D) in compression (theory.md eq.
    // (36)), the second half of the energy increment, and the element time step (eq. (35)).
    double bmin = 1e30;
    Kokkos::parallel_reduce(
        "shrike::hex8_state", RangePolicy(0, E.numElements()),
        KOKKOS_LAMBDA(int el, double& mn) {
          if (pst(el) != 0 && st(el) == kActive) st(el) = kEroded;
          double xe[8], ye[8], ze[8];
          SHRIKE_UNROLL
          for (int a = 0; a < 8; ++a) {
            const int n = conn(el, a);
            xe[a] = x(n, 0), ye[a] = x(n, 1), ze[a] = x(n, 2);
          }
          const double l = vol(el) / hex8::largestFaceArea(xe, ye, ze);
          const double tr = D(el, 0) + D(el, 1) + D(el, 2);
          q(el) = tr < 0 && st(el) == 0 ? rho(el) * l * (cq * l * tr * tr - cl * c(el) * tr) : 0.0;
          if (st(el) != 0) {
            SHRIKE_UNROLL
            for (int k = 0; k < 6; ++k) S(el, k) = 0;
            p(el) = 0;
            return;
          }
          if (dt > 0) {
            double s[6], d[6];
            SHRIKE_UNROLL
            for (int k = 0; k < 6; ++k) s[k] = S(el, k), d[k] = D(el, k);
            // The mid-step volume is close to the current one here: V^n (the same to O(dt)).
            e(el) += 0.5 * dt * vol(el) / mass(el) * (ddotSym(s, d) - (p(el) + q(el)) * tr);
          }
          const double Q = cl * c(el) + cq * l * (tr < 0 ? -tr : 0.0);
          const double t = l / (Q + kmath::sqrt(Q * Q + c(el) * c(el)));
          if (!(step0(el) > 0)) step0(el) = t;
          // Erosion by the time step (LS-DYNA TSMIN), by its fall against the first one (eq.
          // (83)) or by the corners' distortion (eq. (84)): from the next step on, no stress.
          if ((erosionStep > 0 && !(t >= erosionStep)) ||
              (stepRatio > 0 && !(t >= stepRatio * step0(el))) ||
              (minJacobian > 0 && !(hex8::scaledJacobian(xe, ye, ze) >= minJacobian))) {
            st(el) = st(el) == kActive ? kEroded : st(el), pst(el) = 1;
            SHRIKE_UNROLL
            for (int k = 0; k < 6; ++k) S(el, k) = 0;
            p(el) = 0, q(el) = 0;
            return;
          }
          mn = t < mn ? t : mn;
        },
        Kokkos::Min<double>(bmin));
    dtMin = std::min(dtMin, bmin);
  }
  dt_ = dtMin;
}

// theory.md eqs. (32)-(33): f_a = -sigma B_a at x^n, plus the hourglass force
// f_a = -sum_alpha gamma_a,alpha Q_alpha with Q_alpha = c_h q_alpha, c_h = Q_h rho c V^(2/3) / 4
// (viscous), or the accumulated stiffness forces of eqs. (63)-(65).
void SolidSolver::computeForces(Model& model) {
  auto x = model.nodes.x;
  auto v = model.nodes.v;
  auto sf = Kokkos::Experimental::create_scatter_view(model.nodes.f);
  for (size_t b = 0; b < model.elements.size(); ++b) {
    auto& E = model.elements[b];
    if (!isSolid(E)) continue;
    auto grad = gradient_[b];
    auto vol = E.volume;
    auto conn = E.connectivity;
    auto st = E.status;
    auto rho = E.rho;
    auto c = E.c;
    auto S = E.S;
    auto p = E.p;
    auto q = E.q;
    auto W = E.W;
    auto mass = E.mass;
    auto hgs = E.hourglassState;
    const double qh = E.hourglass;
    const bool stiffness = E.hourglassType == HourglassType::Stiffness;
    // Nodes shared by ranks take this element's force through their slots (theory.md §6.4).
    auto slot = E.slot;
    auto rows = model.nodes.slots;
    const bool slotted = slot.extent(0) > 0;
    const double dtPrev = model.t.dtPrev;
    ExactSum power;
    Kokkos::parallel_reduce(
        "shrike::hex8_forces", RangePolicy(0, E.numElements()),
        KOKKOS_LAMBDA(int el, ExactSum& hg) {
          if (st(el) != 0) return;
          double work = 0;  // the element's hourglass work over the step
          auto f = sf.access();
          double xe[8], ye[8], ze[8], ve[8][3];
          SHRIKE_UNROLL
          for (int a = 0; a < 8; ++a) {
            const int n = conn(el, a);
            xe[a] = x(n, 0), ye[a] = x(n, 1), ze[a] = x(n, 2);
            SHRIKE_UNROLL
            for (int d = 0; d < 3; ++d) ve[a][d] = v(n, d);
          }
          // B at x^n from the rates phase of this step (theory.md eq. (31)).
          double bx[8], by[8], bz[8];
          SHRIKE_UNROLL
          for (int a = 0; a < 8; ++a)
            bx[a] = grad(el, a), by[a] = grad(el, 8 + a), bz[a] = grad(el, 16 + a);
          const double V = vol(el);
          const double pq = p(el) + q(el);
          const double sxx = S(el, 0) - pq, syy = S(el, 1) - pq, szz = S(el, 2) - pq;
          const double sxy = S(el, 3), syz = S(el, 4), szx = S(el, 5);
          double fe[8][3];
          SHRIKE_UNROLL
          for (int a = 0; a < 8; ++a) {
            fe[a][0] = -(sxx * bx[a] + sxy * by[a] + szx * bz[a]);
            fe[a][1] = -(sxy * bx[a] + syy * by[a] + syz * bz[a]);
            fe[a][2] = -(szx * bx[a] + syz * by[a] + szz * bz[a]);
          }
          if (qh > 0) {
            // gamma_a = Gamma_a - b_a (Gamma . x) with b = B / V (Flanagan-Belytschko), so
            // q_alpha = sum_a gamma_a v_a = Gamma . v - (Gamma . x) . (sum_a b_a v_a^T): the
            // modes need only the node sums Gamma . x and Gamma . v and the matrix
            // M = sum_a b_a v_a^T = L^T V (theory.md eq. (33)).
            const double iv = 1.0 / V;
            double M[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
            SHRIKE_UNROLL
            for (int a = 0; a < 8; ++a) SHRIKE_UNROLL
            for (int d = 0; d < 3; ++d) {
              M[0][d] += bx[a] * ve[a][d];
              M[1][d] += by[a] * ve[a][d];
              M[2][d] += bz[a] * ve[a][d];
            }
            double hx[4], hy[4], hz[4], qv[4][3];
            SHRIKE_UNROLL
            for (int al = 0; al < 4; ++al) {
              double gx = 0, gy = 0, gz = 0, gv0 = 0, gv1 = 0, gv2 = 0;
              SHRIKE_UNROLL
              for (int a = 0; a < 8; ++a) {
                const double G = hex8::gammaBase(al, a);
                gx += G * xe[a], gy += G * ye[a], gz += G * ze[a];
                gv0 += G * ve[a][0], gv1 += G * ve[a][1], gv2 += G * ve[a][2];
              }
              hx[al] = gx * iv, hy[al] = gy * iv, hz[al] = gz * iv;
              qv[al][0] = gv0 - (hx[al] * M[0][0] + hy[al] * M[1][0] + hz[al] * M[2][0]);
              qv[al][1] = gv1 - (hx[al] * M[0][1] + hy[al] * M[1][1] + hz[al] * M[2][1]);
              qv[al][2] = gv2 - (hx[al] * M[0][2] + hy[al] * M[1][2] + hz[al] * M[2][2]);
            }
            // Generalized hourglass forces scale * Q_alpha: f_a = -scale sum_alpha gamma_a Q_alpha.
            double Q[4][3], scale = 1;
            if (stiffness) {
              // theory.md eq. (64): kappa = Q_h rho c^2 sum_a |B_a|^2 / (3 V), at most the
              // stiffness whose highest hourglass frequency, sqrt(8 kappa lambda / m) with lambda
              // the Gershgorin bound of the largest eigenvalue of the modes' Gram matrix
              // gamma_alpha . gamma_beta, equals 2 c / l (l = V / A_max, the length of the
              // element's step): a distorted element's long gamma must not set the time step.
              double bb = 0, gam[4][8];
              SHRIKE_UNROLL
              for (int a = 0; a < 8; ++a) {
                bb += bx[a] * bx[a] + by[a] * by[a] + bz[a] * bz[a];
                SHRIKE_UNROLL
                for (int al = 0; al < 4; ++al)
                  gam[al][a] =
                      hex8::gammaBase(al, a) - (bx[a] * hx[al] + by[a] * hy[al] + bz[a] * hz[al]);
              }
              double gram[4][4];
              SHRIKE_UNROLL
              for (int al = 0; al < 4; ++al) SHRIKE_UNROLL
              for (int be = 0; be < 4; ++be) {
                double g = 0;
                SHRIKE_UNROLL
                for (int a = 0; a < 8; ++a) g += gam[al][a] * gam[be][a];
                gram[al][be] = g;
              }
              double lam = 0;
              SHRIKE_UNROLL
              for (int al = 0; al < 4; ++al) {
                const double row = kmath::fabs(gram[al][0]) + kmath::fabs(gram[al][1]) +
                                   kmath::fabs(gram[al][2]) + kmath::fabs(gram[al][3]);
                lam = row > lam ? row : lam;
              }
              const double l = V / hex8::largestFaceArea(xe, ye, ze);
              const double cc = c(el) * c(el);
              const double kq = qh * rho(el) * cc * bb / (3 * V);
              const double kmax = cc * mass(el) / (2 * l * l * lam);
              const double kappa = kq < kmax ? kq : kmax;
              // A stiffness that fell since the last step scales the stored forces with it
              // (the hourglass displacement Q / kappa kept): the stored energy then never
              // exceeds the work done, which a softening element would otherwise give back
              // with interest (theory.md eq. (63)).
              const double kOld = hgs(el, 12);
              const double drop = kOld > kappa ? kappa / kOld : 1.0;
              hgs(el, 12) = kappa;
              // theory.md eq. (63): the old forces turned with the element's spin over the step
              // (Cayley rotation by a = dt w / 2, w the axial vector of W = -(W_yz, W_zx, W_xy)
              // as stored), then Q += kappa dt q.
              const double a0 = -0.5 * dtPrev * W(el, 0), a1 = -0.5 * dtPrev * W(el, 1),
                           a2 = -0.5 * dtPrev * W(el, 2);
              const double k2 = 2 / (1 + a0 * a0 + a1 * a1 + a2 * a2);
              SHRIKE_UNROLL
              for (int al = 0; al < 4; ++al) {
                const double o0 = hgs(el, 3 * al), o1 = hgs(el, 3 * al + 1),
                             o2 = hgs(el, 3 * al + 2);
                const double c0 = a1 * o2 - a2 * o1, c1 = a2 * o0 - a0 * o2, c2 = a0 * o1 - a1 * o0;
                const double r0 = drop * (o0 + k2 * (c0 + a1 * c2 - a2 * c1));
                const double r1 = drop * (o1 + k2 * (c1 + a2 * c0 - a0 * c2));
                const double r2 = drop * (o2 + k2 * (c2 + a0 * c1 - a1 * c0));
                Q[al][0] = r0 + kappa * dtPrev * qv[al][0];
                Q[al][1] = r1 + kappa * dtPrev * qv[al][1];
                Q[al][2] = r2 + kappa * dtPrev * qv[al][2];
                hgs(el, 3 * al) = Q[al][0], hgs(el, 3 * al + 1) = Q[al][1];
                hgs(el, 3 * al + 2) = Q[al][2];
                // theory.md eq. (65): the step's work with the mean of the rotated old and the
                // new forces (the stored energy |Q|^2 / (2 kappa) exactly, at constant kappa).
                work += 0.5 * dtPrev *
                        ((r0 + Q[al][0]) * qv[al][0] + (r1 + Q[al][1]) * qv[al][1] +
                         (r2 + Q[al][2]) * qv[al][2]);
              }
            } else {
              // theory.md eq. (33): Q_alpha = c_h q_alpha (c_h applied to the force below, as
              // scale), power c_h sum_alpha |q_alpha|^2, the work with v^{n-1/2} over the step.
              scale = qh * rho(el) * c(el) * kmath::cbrt(V * V) / 4;
              double pw = 0;
              SHRIKE_UNROLL
              for (int al = 0; al < 4; ++al) {
                SHRIKE_UNROLL
                for (int d = 0; d < 3; ++d) Q[al][d] = qv[al][d];
                pw +=
                    scale * (qv[al][0] * qv[al][0] + qv[al][1] * qv[al][1] + qv[al][2] * qv[al][2]);
              }
              work = pw * dtPrev;
            }
            // f_a = -scale (sum_alpha Gamma_a Q_alpha - b_a . P), P = sum_alpha h_alpha Q_alpha^T.
            double P[3][3];
            SHRIKE_UNROLL
            for (int d = 0; d < 3; ++d) {
              P[0][d] = hx[0] * Q[0][d] + hx[1] * Q[1][d] + hx[2] * Q[2][d] + hx[3] * Q[3][d];
              P[1][d] = hy[0] * Q[0][d] + hy[1] * Q[1][d] + hy[2] * Q[2][d] + hy[3] * Q[3][d];
              P[2][d] = hz[0] * Q[0][d] + hz[1] * Q[1][d] + hz[2] * Q[2][d] + hz[3] * Q[3][d];
            }
            SHRIKE_UNROLL
            for (int a = 0; a < 8; ++a) SHRIKE_UNROLL
            for (int d = 0; d < 3; ++d) {
              const double gq = hex8::gammaBase(0, a) * Q[0][d] + hex8::gammaBase(1, a) * Q[1][d] +
                                hex8::gammaBase(2, a) * Q[2][d] + hex8::gammaBase(3, a) * Q[3][d];
              fe[a][d] -= scale * (gq - (bx[a] * P[0][d] + by[a] * P[1][d] + bz[a] * P[2][d]));
            }
          }
          SHRIKE_UNROLL
          for (int a = 0; a < 8; ++a) {
            const int r = slotted ? slot(el, a) : -1;
            if (r >= 0) {
              for (int d = 0; d < 3; ++d) rows(r, d) = fe[a][d];
              continue;
            }
            const int n = conn(el, a);
            SHRIKE_UNROLL
            for (int d = 0; d < 3; ++d) f(n, d) += fe[a][d];
          }
          // One exact term per element (theory.md §6.4).
          hg += work;
        },
        ExactReducer<ExactSum>(power));
    hourglass_ += power;
  }
  Kokkos::Experimental::contribute(model.nodes.f, sf);
}

double SolidSolver::stableTimeStep(const Model&) const {
  return opt_.cfl * dt_;
}

// The element with the smallest step of eq. (35), on the host (only when the step has
// collapsed, for the message): its id, part, centroid, volume and sound speed.
std::string SolidSolver::timeStepItem(const Model& model) const {
  const double cl = opt_.linearQ, cq = opt_.quadraticQ;
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
  std::ostringstream s;
  double best = 0;
  for (const auto& E : model.elements) {
    if (!isSolid(E)) continue;
    auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
    auto vol = Kokkos::create_mirror_view_and_copy(HostSpace(), E.volume);
    auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
    auto D = Kokkos::create_mirror_view_and_copy(HostSpace(), E.D);
    auto c = Kokkos::create_mirror_view_and_copy(HostSpace(), E.c);
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
    for (int el = 0; el < E.numElements(); ++el) {
      if (st(el) != 0) continue;
      double xe[8], ye[8], ze[8], cen[3] = {0, 0, 0};
      for (int a = 0; a < 8; ++a) {
        const int n = conn(el, a);
        xe[a] = x(n, 0), ye[a] = x(n, 1), ze[a] = x(n, 2);
        for (int d = 0; d < 3; ++d) cen[d] += x(n, d) / 8;
      }
      const double l = vol(el) / hex8::largestFaceArea(xe, ye, ze);
      const double tr = D(el, 0) + D(el, 1) + D(el, 2);
      const double Q = cl * c(el) + cq * l * (tr < 0 ? -tr : 0.0);
      const double t = l / (Q + std::sqrt(Q * Q + c(el) * c(el)));
      if (!s.str().empty() && !(t < best)) continue;
      best = t;
      s.str("");
      s << "element " << gid(el) << " of part '"
        << (size_t(E.part) < model.partNames.size() ? model.partNames[size_t(E.part)] : "?")
        << "' (block '" << E.name << "') at centroid (" << cen[0] << ", " << cen[1] << ", "
        << cen[2] << "): volume " << vol(el) << ", sound speed " << c(el) << ", step "
        << opt_.cfl * t;
    }
  }
  return s.str();
}

void SolidSolver::addSums(const Model& model, LocalSums& s) const {
  for (const auto& E : model.elements) {
    if (!isSolid(E)) continue;
    auto mass = E.mass;
    auto e = E.e;
    auto st = E.status;
    ExactSum sum;
    // A converted element's energy went to its particles (theory.md §4.6).
    Kokkos::parallel_reduce(
        "shrike::hex8_internal_energy", RangePolicy(0, E.numElements()),
        KOKKOS_LAMBDA(int el, ExactSum& u) {
          if (st(el) != kConverted) u += mass(el) * e(el);
        },
        ExactReducer<ExactSum>(sum));
    s.internal += sum;
  }
  // theory.md eqs. (73), (74): the eroded elements' mass, internal energy and the kinetic energy of
  // their share of the node masses, reported; all three are already inside the mass, internal
  // and kinetic sums (an eroded element keeps its mass on its nodes and its energy), so they
  // are not added to the total again.
  ExactSum em, ek, ei;
  for (const auto& E : model.elements) {
    if (!isSolid(E)) continue;
    auto mass = E.mass;
    auto e = E.e;
    auto st = E.status;
    auto conn = E.connectivity;
    auto v = model.nodes.vs;  // the integer-time velocity of the kinetic sum (theory.md §8)
    ExactSums<3> q;
    Kokkos::parallel_reduce(
        "shrike::hex8_eroded_sums", RangePolicy(0, E.numElements()),
        KOKKOS_LAMBDA(int el, ExactSums<3>& u) {
          if (st(el) == kActive || st(el) == kConverted) return;
          double v2 = 0;
          for (int a = 0; a < 8; ++a)
            for (int d = 0; d < 3; ++d) v2 += v(conn(el, a), d) * v(conn(el, a), d);
          u[0] += mass(el);
          u[1] += 0.5 * mass(el) / 8 * v2;
          u[2] += mass(el) * e(el);
        },
        ExactReducer<ExactSums<3>>(q));
    em += q[0], ek += q[1], ei += q[2];
  }
  s.column("eroded_mass", em);
  s.column("eroded_kinetic_energy", ek);
  s.column("eroded_internal_energy", ei);
  s.hourglass += hourglass_;
}

void SolidSolver::afterPreload(Model& model) {
  // The pre-load's hourglass work is not part of the run's balance; what the stiffness form
  // stored in the relaxed state is: |Q|^2 / (2 kappa) per mode (theory.md eqs. (63), (65)).
  ExactSum stored;
  for (const auto& E : model.elements) {
    if (!isSolid(E) || E.hourglassState.extent(0) == 0) continue;
    auto hgs = E.hourglassState;
    ExactSum s;
    Kokkos::parallel_reduce(
        "shrike::hex8_stored_hourglass", RangePolicy(0, E.numElements()),
        KOKKOS_LAMBDA(int el, ExactSum& u) {
          const double k = hgs(el, 12);
          if (!(k > 0)) return;
          for (int j = 0; j < 12; ++j) u += hgs(el, j) * hgs(el, j) / (2 * k);
        },
        ExactReducer<ExactSum>(s));
    stored += s;
  }
  hourglass_ = stored;
}

}  // namespace shrike

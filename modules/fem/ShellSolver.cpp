#include "modules/fem/ShellSolver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Kokkos_ScatterView.hpp>
#include <cmath>

#include "core/Error.hpp"
#include "core/Scheduler.hpp"
#include "core/io/Checkpoint.hpp"
#include "core/Simulation.hpp"
#include "modules/materials/Material.hpp"

namespace shrike {

namespace shell4 {
// Gauss-Legendre points on (-1, 1) by Newton iteration on P_n, weights halved to sum to 1.
Layers gaussLayers(int n) {
  if (n < 1 || n > kMaxLayers) throw InputError("shell layers must be in [1, 10]");
  Layers L;
  L.n = n;
  for (int i = 0; i < n; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1, p1 = p2;
      }
      if (n == 1) p1 = z, p0 = 1;
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::fabs(dz) < 1e-16) break;
    }
    L.zeta[i] = -z;                               // ascending
    L.weight[i] = 1.0 / ((1 - z * z) * dp * dp);  // 2 / ((1 - z^2) P_n'^2), halved
  }
  return L;
}
}  // namespace shell4

namespace {
bool isShell(const ElementBlockData& E) {
  return E.type == ElementType::Shell4 && E.body < 0;
}

// The Johnson-Cook yield stress of a layer at a fixed strain rate and thermal factor (theory.md
// eqs. 26, 26a), for the plane-stress return.
struct JohnsonCookYield {
  JohnsonCookLaw law;
  double rate, th;
  KOKKOS_INLINE_FUNCTION double value(double ep) const { return th * law(ep, rate); }
  KOKKOS_INLINE_FUNCTION double slope(double ep) const { return th * law.slope(ep, rate); }
};
}  // namespace

ShellSolver& shellSolver(Model& model) {
  return model.scheduler->ensure<ShellSolver>([&] {
    ShellOptions o;
    o.cfl = model.input.sublist("FE").real("CFL");
    return std::make_shared<ShellSolver>(o);
  });
}

void ShellSolver::run(Phase phase, Model& model) {
  if (phase == Phase::Forces) computeForces(model);
}

// theory.md §4.3, eqs. (37)-(43).
void ShellSolver::computeForces(Model& model) {
  const double dt = model.t.dtPrev;
  auto x = model.nodes.x;
  auto v = model.nodes.v;
  auto w = model.nodes.w;
  auto sf = Kokkos::Experimental::create_scatter_view(model.nodes.f);
  auto sm = Kokkos::Experimental::create_scatter_view(model.nodes.mt);
  MaterialLibrary& lib = materials(model);
  double dtMin = 1e30;
  for (auto& E : model.elements) {
    if (!isShell(E)) continue;
    const Material& mat = lib[E.material];
    PlaneStressConstants pc;
    mat.planeStress(pc);  // checked by the part
    const shell4::Layers L = shell4::gaussLayers(E.layers);
    const double Ey = pc.E, nu = pc.nu, G = Ey / (2 * (1 + nu)), kG = opt_.shearFactor * G;
    const double Cp = Ey / (1 - nu * nu);  // plane-stress modulus
    const bool plastic = pc.plastic;
    // Failure (theory.md §3.3): a layer fails when its plastic strain reaches the material's
    // erosion strain or its Johnson-Cook damage reaches 1 (eq. (61)); the element erodes when
    // `nfail` of its layers have failed (LS-DYNA NUMFIP, default 1).
    const double erode = mat.erosionStrain();
    const int nfail = E.failedLayers;
    const double sy0 = pc.sy0, Hh = pc.H;
    const bool tabulated = pc.tabulated;
    const TabulatedHardening table = pc.table;
    const bool jc = pc.johnsonCook;
    const JohnsonCookLaw law = pc.law;
    const JohnsonCookDamage dlaw = pc.damage;
    const bool withDamage = pc.damage.on;
    const double rho0 = mat.density(), th = E.thickness, qh = E.hourglass;
    const bool stiffness = E.hourglassType == HourglassType::Stiffness;
    auto hgs = E.hourglassState;
    const double cPlate = std::sqrt(Cp / rho0);
    const int nl = L.n;
    auto conn = E.connectivity;
    auto slot = E.slot;  // nodes shared by ranks: their slots (theory.md §6.4)
    auto rows = model.nodes.slots;
    const bool slotted = slot.extent(0) > 0;
    auto st = E.status;
    auto vol = E.volume;
    auto S = E.S;
    auto D = E.D;
    auto p = E.p;
    auto c = E.c;
    auto en = E.e;
    auto ep = E.epsp;
    auto dmg = E.damage;
    auto Tk = E.temperature;
    auto pst = E.pointStatus;
    auto rho = E.rho;
    auto mass = E.mass;
    ExactSum power;
    double bmin = 1e30;
    Kokkos::parallel_reduce(
        "shrike::shell4_forces", RangePolicy(0, E.numElements()),
        KOKKOS_LAMBDA(int el, ExactSum& hg, double& mn) {
          if (st(el) != 0) return;
          double pw = 0;  // the element's hourglass power
          auto f = sf.access();
          auto m = sm.access();
          double xe[4][3], ve[4][3], we[4][3];
          for (int a = 0; a < 4; ++a) {
            const int n = conn(el, a);
            for (int d = 0; d < 3; ++d) xe[a][d] = x(n, d), ve[a][d] = v(n, d), we[a][d] = w(n, d);
          }
          double e[3][3];
          if (!shell4::frame(xe, e)) return;
          double xl[4], yl[4], B1[4], B2[4];
          const double A = shell4::gradient(xe, e, xl, yl, B1, B2);
          vol(el) = A * th;
          const double rc = mass(el) / (A * th);  // current density (constant thickness)
          // Velocities and angular velocities in the co-rotational frame.
          double vl[4][3], wl[4][3];
          for (int a = 0; a < 4; ++a)
            for (int i = 0; i < 3; ++i) {
              vl[a][i] = e[i][0] * ve[a][0] + e[i][1] * ve[a][1] + e[i][2] * ve[a][2];
              wl[a][i] = e[i][0] * we[a][0] + e[i][1] * we[a][1] + e[i][2] * we[a][2];
            }
          // eq. (39): membrane rates, curvature rates, transverse shear (engineering shears),
          // at the mid-step geometry x^{n-1/2} = x^n - dt/2 v^{n-1/2} that the velocities
          // moved through: at x^n a spinning element would see a spurious radial strain rate
          // -dt omega^2 / 2 (it drifted a centrifugally stretched blade back by 23 % in 0.5 ms).
          // The operator of that geometry is taken in the frame e of x^n, where the stresses
          // are kept and the forces act (the two frames differ by dt/2 of the element's spin).
          double xm[4][3], xlm[4], ylm[4], C1[4], C2[4];
          for (int a = 0; a < 4; ++a)
            for (int d = 0; d < 3; ++d) xm[a][d] = xe[a][d] - 0.5 * dt * ve[a][d];
          if (!(shell4::gradient(xm, e, xlm, ylm, C1, C2) > 0)) return;
          double dxx = 0, dyy = 0, gxy = 0, kxx = 0, kyy = 0, kxy = 0, gxz = 0, gyz = 0;
          for (int a = 0; a < 4; ++a) {
            dxx += C1[a] * vl[a][0];
            dyy += C2[a] * vl[a][1];
            gxy += C2[a] * vl[a][0] + C1[a] * vl[a][1];
            kxx += C1[a] * wl[a][1];
            kyy -= C2[a] * wl[a][0];
            kxy += C2[a] * wl[a][1] - C1[a] * wl[a][0];
            gxz += C1[a] * vl[a][2] + 0.25 * wl[a][1];
            gyz += C2[a] * vl[a][2] - 0.25 * wl[a][0];
          }
          // eqs. (40)-(41) at each layer; resultants N, M, Q per unit length (eq. (43)).
          double Nxx = 0, Nyy = 0, Nxy = 0, Mxx = 0, Myy = 0, Mxy = 0, Qx = 0, Qy = 0;
          for (int k = 0; k < nl; ++k) {
            const int i = el * nl + k;
            const double z = 0.5 * th * L.zeta[k], wt = L.weight[k] * th;
            const double d0 = dxx + z * kxx, d1 = dyy + z * kyy, d2 = gxy + z * kxy;
            const double old[5] = {S(i, 0) - p(i), S(i, 1) - p(i), S(i, 3), S(i, 4), S(i, 5)};
            double s[3] = {old[0], old[1], old[2]};
            double syz = old[3], szx = old[4];
            bool failed = pst(i) != 0;  // a failed layer carries no stress (theory.md §3.3)
            if (dt > 0 && !failed) {
              s[0] += dt * Cp * (d0 + nu * d1);
              s[1] += dt * Cp * (d1 + nu * d0);
              s[2] += dt * G * d2;
              syz += dt * kG * gyz;
              szx += dt * kG * gxz;
              if (plastic && !jc && tabulated) {
                ep(i) += shell4::planeStressReturn(s, Ey, nu, table, ep(i));
              } else if (plastic && !jc) {
                ep(i) += shell4::planeStressReturn(s, Ey, nu, sy0, Hh, ep(i));
              } else if (plastic) {
                // Johnson-Cook (theory.md eqs. 26, 26a, 41, (60)): the deviatoric rate with
                // the plastically incompressible thickness rate d_zz = -(d_xx + d_yy), the
                // thermal factor at the layer's temperature of time n.
                const double dz = -(d0 + d1);
                const double rate =
                    kmath::sqrt(2.0 / 3.0 * (d0 * d0 + d1 * d1 + dz * dz + 0.5 * d2 * d2));
                const double Tn = Tk(i);
                const double thf = law.thermal(Tn);
                double dep = 0;
                if (thf > 0) {
                  dep =
                      shell4::planeStressReturn(s, Ey, nu, JohnsonCookYield{law, rate, thf}, ep(i));
                } else {
                  // At and above the melt: no strength, the whole trial deviator is plastic.
                  const double q2 = s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3 * s[2] * s[2];
                  dep = kmath::sqrt(q2) / (3 * G);
                  s[0] = s[1] = s[2] = 0;
                }
                ep(i) += dep;
                if (dep > 0) {
                  // theory.md eqs. (58), (60) at the returned plane stress: p = -(s_xx + s_yy)/3;
                  // eq. (26b): the layer heated by the plastic work at its flow stress q.
                  const double q =
                      kmath::sqrt(s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3 * s[2] * s[2]);
                  if (withDamage)
                    dmg(i) += dlaw.increment(law, dep, q, -(s[0] + s[1]) / 3, rate, Tn);
                  Tk(i) += law.heating(q, dep, rc);
                }
              }
              // Specific internal energy: the stress power with the mean of old and new stress.
              en(i) += 0.5 * dt / rc *
                       ((old[0] + s[0]) * d0 + (old[1] + s[1]) * d1 + (old[2] + s[2]) * d2 +
                        (old[3] + syz) * gyz + (old[4] + szx) * gxz);
              if ((erode > 0 && ep(i) >= erode) || (withDamage && dmg(i) >= 1)) {
                pst(i) = 1;  // theory.md eq. (61): the layer fails
                failed = true;
              }
            }
            if (failed) s[0] = s[1] = s[2] = syz = szx = 0;
            const double mean = (s[0] + s[1]) / 3;
            S(i, 0) = s[0] - mean, S(i, 1) = s[1] - mean, S(i, 2) = -mean;
            S(i, 3) = s[2], S(i, 4) = syz, S(i, 5) = szx;
            p(i) = -mean;
            c(i) = cPlate;
            rho(i) = rc;
            D(i, 0) = d0, D(i, 1) = d1, D(i, 2) = 0;
            D(i, 3) = 0.5 * d2, D(i, 4) = 0.5 * gyz, D(i, 5) = 0.5 * gxz;
            Nxx += wt * s[0], Nyy += wt * s[1], Nxy += wt * s[2];
            Mxx += wt * z * s[0], Myy += wt * z * s[1], Mxy += wt * z * s[2];
            Qx += wt * szx, Qy += wt * syz;
          }
          if (erode > 0 || withDamage) {
            int failed = 0;
            for (int k = 0; k < nl; ++k) failed += pst(el * nl + k) != 0 ? 1 : 0;
            if (failed >= nfail) {
              // Eroded: no stress and no force from now on (it stays in the output, STATUS 1).
              st(el) = 1;
              for (int k = 0; k < nl; ++k) {
                const int i = el * nl + k;
                for (int q = 0; q < 6; ++q) S(i, q) = 0;
                p(i) = 0;
              }
              return;
            }
          }
          // eq. (43): f = -dP/dv, m = -dP/dw with P = A (N : d + M : kappa + Q . gamma).
          double fl[4][3], ml[4][3];
          for (int a = 0; a < 4; ++a) {
            fl[a][0] = -A * (B1[a] * Nxx + B2[a] * Nxy);
            fl[a][1] = -A * (B2[a] * Nyy + B1[a] * Nxy);
            fl[a][2] = -A * (B1[a] * Qx + B2[a] * Qy);
            ml[a][0] = A * (B2[a] * Myy + B1[a] * Mxy + 0.25 * Qy);
            ml[a][1] = -A * (B1[a] * Mxx + B2[a] * Mxy + 0.25 * Qx);
            ml[a][2] = 0;
          }
          // eq. (42): viscous hourglass forces on the membrane (x, y), out-of-plane (z) and
          // rotational (x, y) modes of gamma; eqs. (66)-(67): their stiffness form.
          if (qh > 0) {
            double g[4];
            shell4::hourglassVector(xl, yl, B1, B2, g);
            double qv[3] = {0, 0, 0}, qr[2] = {0, 0};
            for (int a = 0; a < 4; ++a) {
              for (int i = 0; i < 3; ++i) qv[i] += g[a] * vl[a][i];
              qr[0] += g[a] * wl[a][0], qr[1] += g[a] * wl[a][1];
            }
            if (stiffness) {
              // theory.md eq. (66): the mode forces, kept in the co-rotational frame (objective
              // as the stresses), grow by C dt q with the stiffnesses of the membrane, the
              // out-of-plane and the rotational modes (B.B = sum_a B1_a^2 + B2_a^2).
              double bb = 0;
              for (int a = 0; a < 4; ++a) bb += B1[a] * B1[a] + B2[a] * B2[a];
              const double km = qh * Ey * th * A * bb / 8;
              const double kw = qh * kG * th * th * th * bb / 12;
              const double kr = qh * Ey * th * th * th * A * bb / 192;
              const double kk[5] = {km, km, kw, kr, kr};
              const double rate[5] = {qv[0], qv[1], qv[2], qr[0], qr[1]};
              // A stiffness that fell since the last step scales its stored forces with it
              // (as for the hex8, theory.md eq. (63)): no energy is given back that was not put in.
              double drop[3];
              for (int j = 0; j < 3; ++j) {
                const double kOld = hgs(el, 5 + j), kNew = kk[2 * j];
                drop[j] = kOld > kNew ? kNew / kOld : 1.0;
                hgs(el, 5 + j) = kNew;
              }
              const int group[5] = {0, 0, 1, 2, 2};
              double Qh[5];
              for (int i = 0; i < 5; ++i) {
                const double old = drop[group[i]] * hgs(el, i);
                Qh[i] = old + kk[i] * dt * rate[i];
                hgs(el, i) = Qh[i];
                // eq. (67): the step's work with the mean of the old and new mode forces.
                pw += 0.5 * (old + Qh[i]) * rate[i];
              }
              for (int a = 0; a < 4; ++a) {
                for (int i = 0; i < 3; ++i) fl[a][i] -= g[a] * Qh[i];
                for (int i = 0; i < 2; ++i) ml[a][i] -= g[a] * Qh[3 + i];
              }
            } else {
              const double sa = kmath::sqrt(A);
              const double cm = qh * rho0 * cPlate * th * sa / 4;
              const double cw = qh * rho0 * cPlate * th * th / 4;
              const double cr = qh * rho0 * cPlate * th * th * th * sa / 48;
              const double cv[3] = {cm, cm, cw};
              for (int a = 0; a < 4; ++a) {
                for (int i = 0; i < 3; ++i) {
                  const double fh = -cv[i] * g[a] * qv[i];
                  fl[a][i] += fh;
                  pw -= fh * vl[a][i];
                }
                for (int i = 0; i < 2; ++i) {
                  const double mh = -cr * g[a] * qr[i];
                  ml[a][i] += mh;
                  pw -= mh * wl[a][i];
                }
              }
            }
          }
          // Back to the global frame and onto the nodes (nodes shared by ranks: into their
          // slots, theory.md §6.4).
          for (int a = 0; a < 4; ++a) {
            const int n = conn(el, a);
            const int r = slotted ? slot(el, a) : -1;
            for (int d = 0; d < 3; ++d) {
              const double fg = fl[a][0] * e[0][d] + fl[a][1] * e[1][d] + fl[a][2] * e[2][d];
              const double mg = ml[a][0] * e[0][d] + ml[a][1] * e[1][d] + ml[a][2] * e[2][d];
              if (r >= 0) {
                rows(r, d) = fg, rows(r, 3 + d) = mg;
              } else {
                f(n, d) += fg, m(n, d) += mg;
              }
            }
          }
          // eq. (44): dt = l / c_plate with l = A / longest side.
          double side = 0;
          for (int a = 0; a < 4; ++a) {
            const int b = (a + 1) % 4;
            double s2 = 0;
            for (int d = 0; d < 3; ++d) s2 += (xe[b][d] - xe[a][d]) * (xe[b][d] - xe[a][d]);
            side = s2 > side ? s2 : side;
          }
          const double t = A / kmath::sqrt(side) / cPlate;
          mn = t < mn ? t : mn;
          // The hourglass work over the step, one exact term per element (theory.md §6.4).
          hg += pw * dt;
        },
        ExactReducer<ExactSum>(power), Kokkos::Min<double>(bmin));
    hourglass_ += power;
    dtMin = std::min(dtMin, bmin);
  }
  Kokkos::Experimental::contribute(model.nodes.f, sf);
  Kokkos::Experimental::contribute(model.nodes.mt, sm);
  dt_ = dtMin;
}

double ShellSolver::stableTimeStep(const Model&) const {
  return opt_.cfl * dt_;
}

// The shell with the smallest step of eq. (44), on the host (only when the step has collapsed,
// for the message): its id, part, centroid, area and plate wave speed.
std::string ShellSolver::timeStepItem(const Model& model) const {
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
  std::ostringstream s;
  double best = 0;
  for (const auto& E : model.elements) {
    if (!isShell(E)) continue;
    auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
    auto vol = Kokkos::create_mirror_view_and_copy(HostSpace(), E.volume);
    auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
    auto c = Kokkos::create_mirror_view_and_copy(HostSpace(), E.c);
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
    const int per = E.pointsPerElement();
    for (int el = 0; el < E.numElements(); ++el) {
      if (st(el) != 0) continue;
      double side = 0, cen[3] = {0, 0, 0};
      for (int a = 0; a < 4; ++a) {
        const int n = conn(el, a), m = conn(el, (a + 1) % 4);
        double s2 = 0;
        for (int d = 0; d < 3; ++d) {
          s2 += (x(m, d) - x(n, d)) * (x(m, d) - x(n, d));
          cen[d] += x(n, d) / 4;
        }
        side = std::max(side, s2);
      }
      const double A = vol(el) / E.thickness, cp = c(el * per);
      const double t = A / std::sqrt(side) / cp;
      if (!s.str().empty() && !(t < best)) continue;
      best = t;
      s.str("");
      s << "element " << gid(el) << " of part '"
        << (size_t(E.part) < model.partNames.size() ? model.partNames[size_t(E.part)] : "?")
        << "' (block '" << E.name << "') at centroid (" << cen[0] << ", " << cen[1] << ", "
        << cen[2] << "): area " << A << ", plate wave speed " << cp << ", step " << opt_.cfl * t;
    }
  }
  return s.str();
}

void ShellSolver::addSums(const Model& model, LocalSums& s) const {
  for (const auto& E : model.elements) {
    if (!isShell(E)) continue;
    const shell4::Layers L = shell4::gaussLayers(E.layers);
    const int nl = L.n;
    auto mass = E.mass;
    auto e = E.e;
    ExactSum sum;
    Kokkos::parallel_reduce(
        "shrike::shell4_internal_energy", RangePolicy(0, E.numElements()),
        KOKKOS_LAMBDA(int el, ExactSum& u) {
          for (int k = 0; k < nl; ++k) u += mass(el) * L.weight[k] * e(el * nl + k);
        },
        ExactReducer<ExactSum>(sum));
    s.internal += sum;
  }
  addErodedSums(model, s);
  s.hourglass += hourglass_;
}

// theory.md eqs. (73), (74) for shells, as for the hex8 (SolidSolver::addSums): the eroded
// shells' mass, the kinetic energy of their share of the node masses and rotational inertias
// (m_e/4 and m_e/4 (t^2 + A_0)/8 at each node, theory.md §4.3, A_0 = m_e / (rho_0 t)) at the
// integer-time velocities, and the internal energy of their layers. Already inside the totals
// (the mass stays on the nodes, the layers keep their energy): a breakdown, into the same
// columns as the hex8's.
void ShellSolver::addErodedSums(const Model& model, LocalSums& s) const {
  ExactSum em, ek, ei;
  for (const auto& E : model.elements) {
    if (!isShell(E)) continue;
    const shell4::Layers L = shell4::gaussLayers(E.layers);
    const int nl = L.n;
    const double th = E.thickness, rho0 = E.density;
    auto mass = E.mass;
    auto e = E.e;
    auto st = E.status;
    auto conn = E.connectivity;
    auto v = model.nodes.vs;
    auto w = model.nodes.ws;
    ExactSums<3> q;
    Kokkos::parallel_reduce(
        "shrike::shell4_eroded_sums", RangePolicy(0, E.numElements()),
        KOKKOS_LAMBDA(int el, ExactSums<3>& u) {
          if (st(el) == 0) return;
          double v2 = 0, w2 = 0;
          for (int a = 0; a < 4; ++a)
            for (int d = 0; d < 3; ++d) {
              v2 += v(conn(el, a), d) * v(conn(el, a), d);
              w2 += w(conn(el, a), d) * w(conn(el, a), d);
            }
          const double share = mass(el) / 4, A0 = mass(el) / (rho0 * th);
          u[0] += mass(el);
          u[1] += 0.5 * share * v2 + 0.5 * share * (th * th + A0) / 8 * w2;
          for (int k = 0; k < nl; ++k) u[2] += mass(el) * L.weight[k] * e(el * nl + k);
        },
        ExactReducer<ExactSums<3>>(q));
    em += q[0], ek += q[1], ei += q[2];
  }
  s.column("eroded_mass", em);
  s.column("eroded_kinetic_energy", ek);
  s.column("eroded_internal_energy", ei);
}

void ShellSolver::afterPreload(Model& model) {
  // The pre-load's hourglass work is not part of the run's balance; what the stiffness form
  // stored in the relaxed state is: Q^2 / (2 k) per mode (theory.md eqs. (66), (67)).
  ExactSum stored;
  for (const auto& E : model.elements) {
    if (!isShell(E) || E.hourglassState.extent(0) == 0) continue;
    auto hgs = E.hourglassState;
    ExactSum s;
    Kokkos::parallel_reduce(
        "shrike::shell4_stored_hourglass", RangePolicy(0, E.numElements()),
        KOKKOS_LAMBDA(int el, ExactSum& u) {
          const int group[5] = {0, 0, 1, 2, 2};
          for (int i = 0; i < 5; ++i) {
            const double k = hgs(el, 5 + group[i]);
            if (k > 0) u += hgs(el, i) * hgs(el, i) / (2 * k);
          }
        },
        ExactReducer<ExactSum>(s));
    stored += s;
  }
  hourglass_ = stored;
}

}  // namespace shrike

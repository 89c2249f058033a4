#include "modules/fem/RigidBody.hpp"

#include <cmath>

#include "core/Scheduler.hpp"
#include "core/io/Checkpoint.hpp"

namespace shrike {

namespace {

using V3 = std::array<double, 3>;

double dot(const V3& a, const V3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 mul(const Mat3& A, const V3& x) {
  V3 y{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) y[size_t(i)] += A[size_t(i)][size_t(j)] * x[size_t(j)];
  return y;
}
Mat3 mul(const Mat3& A, const Mat3& B) {
  Mat3 C{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        C[size_t(i)][size_t(j)] += A[size_t(i)][size_t(k)] * B[size_t(k)][size_t(j)];
  return C;
}
Mat3 transpose(const Mat3& A) {
  Mat3 T{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) T[size_t(i)][size_t(j)] = A[size_t(j)][size_t(i)];
  return T;
}
Mat3 inverse(const Mat3& A) {
  double a[3][3], ai[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = A[size_t(i)][size_t(j)];
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      ai[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / det;
    }
  Mat3 B{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) B[size_t(i)][size_t(j)] = ai[i][j];
  return B;
}
// exp([phi]x): the rotation by |phi| about phi (Rodrigues).
Mat3 rotation(const V3& phi) {
  const double t = std::sqrt(dot(phi, phi));
  Mat3 R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  if (t == 0) return R;
  const V3 n{phi[0] / t, phi[1] / t, phi[2] / t};
  const double c = std::cos(t), s = std::sin(t), C = 1 - c;
  R = {{{c + n[0] * n[0] * C, n[0] * n[1] * C - n[2] * s, n[0] * n[2] * C + n[1] * s},
        {n[1] * n[0] * C + n[2] * s, c + n[1] * n[1] * C, n[1] * n[2] * C - n[0] * s},
        {n[2] * n[0] * C - n[1] * s, n[2] * n[1] * C + n[0] * s, c + n[2] * n[2] * C}}};
  return R;
}
// Spatial angular velocity from the angular momentum: omega = R I0^-1 R^T L; with rotations
// about global axes C held (theory.md eq. (48b)): omega_C = 0, I_FF omega_F = L_F over the free
// axes F, with I = R I0 R^T (the reaction moment lies along C, so L_F is the body's own).
V3 angularVelocity(const RigidBodyState& b, const Mat3& R, const V3& L) {
  const auto& C = b.fixedRotation;
  if (!C[0] && !C[1] && !C[2]) return mul(R, mul(inverse(b.inertia0), mul(transpose(R), L)));
  const Mat3 I = mul(R, mul(b.inertia0, transpose(R)));
  int F[3], n = 0;
  for (int d = 0; d < 3; ++d)
    if (!C[size_t(d)]) F[n++] = d;
  V3 w{0, 0, 0};
  auto at = [&](int i, int j) { return I[size_t(F[i])][size_t(F[j])]; };
  if (n == 1) {
    w[size_t(F[0])] = L[size_t(F[0])] / at(0, 0);
  } else if (n == 2) {
    const double det = at(0, 0) * at(1, 1) - at(0, 1) * at(1, 0);
    w[size_t(F[0])] = (at(1, 1) * L[size_t(F[0])] - at(0, 1) * L[size_t(F[1])]) / det;
    w[size_t(F[1])] = (at(0, 0) * L[size_t(F[1])] - at(1, 0) * L[size_t(F[0])]) / det;
  }
  return w;
}
// The angular momentum I omega of a body turning at omega (spatial), I = R I0 R^T.
V3 angularMomentum(const RigidBodyState& b, const Mat3& R, const V3& w) {
  return mul(R, mul(b.inertia0, mul(transpose(R), w)));
}
}  // namespace

RigidPose rigidPose(const RigidBodyState& b, double t) {
  RigidPose p;
  if (!b.prescribed) {
    p.R = b.R, p.c = b.com, p.c0 = b.com0;
    return p;
  }
  // theta(t) with a linear ramp of the rate over `ramp`.
  const double theta =
      b.ramp > 0 && t < b.ramp ? 0.5 * b.omega * t * t / b.ramp : b.omega * (t - 0.5 * b.ramp);
  p.R = rotation({theta * b.axis[0], theta * b.axis[1], theta * b.axis[2]});
  p.c0 = b.center;
  for (int d = 0; d < 3; ++d) p.c[size_t(d)] = b.center[size_t(d)] + b.velocity[size_t(d)] * t;
  return p;
}

RigidBodies& rigidBodies(Model& model) {
  return model.scheduler->ensure<RigidBodies>([] { return std::make_shared<RigidBodies>(); });
}

int RigidBodies::add(const RigidBodyState& b) {
  bodies_.push_back(b);
  return int(bodies_.size()) - 1;
}

// Mass, centre and inertia of body b from its hex8 elements (2 x 2 x 2 Gauss points, exact for
// the trilinear geometry's volume and first moments) or the lumped masses of its shell nodes.
void RigidBodies::computeMassProperties(Model& model, int bi) {
  RigidBodyState& b = bodies_[size_t(bi)];
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
  double m = 0, mx[3] = {0, 0, 0}, mxx[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  auto addPoint = [&](double w, const double* p) {
    m += w;
    for (int i = 0; i < 3; ++i) {
      mx[i] += w * p[i];
      for (int j = 0; j < 3; ++j) mxx[i][j] += w * p[i] * p[j];
    }
  };
  for (const auto& E : model.elements) {
    if (E.body != bi) continue;
    auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
    auto mass = Kokkos::create_mirror_view_and_copy(HostSpace(), E.mass);
    const int npe = int(conn.extent(1));
    for (int e = 0; e < E.numElements(); ++e) {
      if (E.type != ElementType::Hex8) {
        for (int a = 0; a < npe; ++a) addPoint(mass(e) / npe, &hx(conn(e, a), 0));
        continue;
      }
      // Gauss points of the trilinear map, weighted by det J, scaled to the element mass.
      const double g = 1 / std::sqrt(3.0);
      const int sg[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                            {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
      double wsum = 0, pts[8][3], w[8];
      for (int q = 0; q < 8; ++q) {
        const double xi[3] = {g * sg[q][0], g * sg[q][1], g * sg[q][2]};
        double J[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, p[3] = {0, 0, 0};
        for (int a = 0; a < 8; ++a) {
          const double N =
              0.125 * (1 + sg[a][0] * xi[0]) * (1 + sg[a][1] * xi[1]) * (1 + sg[a][2] * xi[2]);
          const double dN[3] = {0.125 * sg[a][0] * (1 + sg[a][1] * xi[1]) * (1 + sg[a][2] * xi[2]),
                                0.125 * sg[a][1] * (1 + sg[a][0] * xi[0]) * (1 + sg[a][2] * xi[2]),
                                0.125 * sg[a][2] * (1 + sg[a][0] * xi[0]) * (1 + sg[a][1] * xi[1])};
          for (int i = 0; i < 3; ++i) {
            p[i] += N * hx(conn(e, a), i);
            for (int k = 0; k < 3; ++k) J[i][k] += dN[k] * hx(conn(e, a), i);
          }
        }
        w[q] = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
               J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
               J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        wsum += w[q];
        for (int i = 0; i < 3; ++i) pts[q][i] = p[i];
      }
      for (int q = 0; q < 8; ++q) addPoint(mass(e) * w[q] / wsum, pts[q]);
    }
  }
  b.mass = m;
  for (int i = 0; i < 3; ++i) b.com0[size_t(i)] = m > 0 ? mx[i] / m : 0;
  // I = sum m (|r|^2 1 - r r) about the centre of mass.
  double c[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[i][j] = mxx[i][j] - m * b.com0[size_t(i)] * b.com0[size_t(j)];
  const double tr = c[0][0] + c[1][1] + c[2][2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b.inertia0[size_t(i)][size_t(j)] = (i == j ? tr : 0.0) - c[i][j];
  b.com = b.com0;
}

// This rank's terms of the resultant force and moment (about the current centre) of the node
// forces of each body: every rank holds the body's nodes with their whole force
// (Model::addNodeLoads), the counted copies enter an exact sum over the ranks (theory.md §6.4),
// the same bits on any rank count. One pass over the nodes per body.
std::vector<ExactSum> RigidBodies::resultantTerms(Model& model) {
  const auto& N = model.nodes;
  auto x = N.x;
  auto f = N.f;
  auto body = N.body;
  auto counted = N.counted;
  std::vector<ExactSum> sums(6 * bodies_.size());
  for (size_t k = 0; k < bodies_.size(); ++k) {
    const int kb = int(k);
    const double c0 = bodies_[k].com[0], c1 = bodies_[k].com[1], c2 = bodies_[k].com[2];
    ExactSums<6> fm;
    Kokkos::parallel_reduce(
        "shrike::rigid_resultants", RangePolicy(0, N.count),
        KOKKOS_LAMBDA(int i, ExactSums<6>& u) {
          if (body(i) != kb || !counted(i)) return;
          const double r0 = x(i, 0) - c0, r1 = x(i, 1) - c1, r2 = x(i, 2) - c2;
          const double f0 = f(i, 0), f1 = f(i, 1), f2 = f(i, 2);
          u[0] += f0, u[1] += f1, u[2] += f2;
          // r x f with its roundings fixed by explicit fused multiply-adds (the same bits
          // whatever the compiler contracts; those of the host loop this kernel replaced).
          u[3] += fma(-r2, f1, r1 * f2);
          u[4] += fma(-r0, f2, r2 * f0);
          u[5] += fma(r0, f1, -(r1 * f0));
        },
        ExactReducer<ExactSums<6>>(fm));
    for (int d = 0; d < 6; ++d) sums[6 * k + size_t(d)] = fm[d];
  }
  return sums;
}

// The work of a phase in three stages, with the sums over the ranks between them (core/
// Collective.hpp): the resultants' terms, the bodies' motion with the drives' work terms, the
// drives' work.
bool RigidBodies::runStage(Phase, int stage, Model& model, Collective& c) {
  if (bodies_.empty()) return false;
  if (stage == 0) {
    c.sum(resultantTerms(model));
    return true;
  }
  if (stage == 1) {
    c.sum(advance(model, c.sums()));
    return true;
  }
  for (size_t k = 0; k < bodies_.size(); ++k)
    if (bodies_[k].prescribed) bodies_[k].externalWork += c.sums()[k].value();
  return false;
}

// theory.md §4.4: each body's motion over the step n -> n+1 under the resultants (summed over
// the ranks), imposed on its nodes as the velocity v^{n+1/2} = (x^{n+1}_target - x^n) / dt, so
// that the one integrator moves them. Returns this rank's terms of the drives' work.
std::vector<ExactSum> RigidBodies::advance(Model& model, const std::vector<ExactSum>& sums) {
  for (size_t b = 0; b < bodies_.size(); ++b)
    for (size_t d = 0; d < 3; ++d)
      bodies_[b].force[d] = sums[6 * b + d].value(),
      bodies_[b].moment[d] = sums[6 * b + 3 + d].value();
  auto& N = model.nodes;
  const double dt = model.t.dt, dtMid = 0.5 * (model.t.dtPrev + dt);
  const double t1 = model.t.time + dt;
  std::vector<Mat3> Rn(bodies_.size());
  std::vector<V3> cn(bodies_.size()), c0(bodies_.size());
  for (size_t k = 0; k < bodies_.size(); ++k) {
    RigidBodyState& b = bodies_[k];
    if (b.prescribed) {
      const RigidPose p = rigidPose(b, t1);
      Rn[k] = p.R, c0[k] = p.c0, cn[k] = p.c;
      for (int d = 0; d < 3; ++d) b.com[size_t(d)] = b.com0[size_t(d)] + b.velocity[size_t(d)] * t1;
    } else {
      const V3 Lold = b.L, vold = b.vcom;
      for (int d = 0; d < 3; ++d) {
        // theory.md eq. (48b): a held direction's reaction cancels the force along it.
        b.vcom[size_t(d)] +=
            b.fixedTranslation[size_t(d)] ? 0.0 : dtMid * b.force[size_t(d)] / b.mass;
        b.L[size_t(d)] += dtMid * b.moment[size_t(d)];
      }
      // R^{n+1} = exp(dt omega^{n+1/2}) R^n, omega^{n+1/2} from L with the mid-step rotation.
      V3 w = angularVelocity(b, b.R, b.L);
      for (int it = 0; it < 4; ++it) {
        const Mat3 Rmid = mul(rotation({0.5 * dt * w[0], 0.5 * dt * w[1], 0.5 * dt * w[2]}), b.R);
        w = angularVelocity(b, Rmid, b.L);
      }
      b.R = mul(rotation({dt * w[0], dt * w[1], dt * w[2]}), b.R);
      // Held rotations: L's held components are those of I omega in the new orientation (the
      // reaction moment's), so that omega(R, L) keeps them 0.
      if (b.fixedRotation[0] || b.fixedRotation[1] || b.fixedRotation[2])
        b.L = angularMomentum(b, b.R, angularVelocity(b, b.R, b.L));
      for (int d = 0; d < 3; ++d) b.com[size_t(d)] += dt * b.vcom[size_t(d)];
      Rn[k] = b.R;
      c0[k] = b.com0;
      cn[k] = b.com;
      // Kinetic energy at t^{n+1} from the extrapolated velocities (as for the nodes).
      const double fx = dtMid > 0 ? 0.5 * dt / dtMid : 0;
      V3 v1, L1;
      for (int d = 0; d < 3; ++d) {
        v1[size_t(d)] = b.vcom[size_t(d)] + fx * (b.vcom[size_t(d)] - vold[size_t(d)]);
        L1[size_t(d)] = b.L[size_t(d)] + fx * (b.L[size_t(d)] - Lold[size_t(d)]);
      }
      const V3 w1 = angularVelocity(b, b.R, L1);
      b.kinetic = 0.5 * b.mass * dot(v1, v1) + 0.5 * dot(w1, L1);
      for (int d = 0; d < 3; ++d) b.momentum[size_t(d)] = b.mass * v1[size_t(d)];
    }
  }
  // Node velocities towards their targets (theory.md §4.4); the work of prescribed drives
  // (exact sums of the counted copies' terms). Nodes with rotations (shell nodes tied to a
  // body, rigid shells) turn with the body's angular velocity at n+1/2; the drive's work
  // includes the moments on them. One pass over the nodes per body.
  auto x = N.x;
  auto x0 = N.x0;
  auto v = N.v;
  auto vs = N.vs;
  auto f = N.f;
  auto body = N.body;
  auto counted = N.counted;
  auto Im = N.Im;
  auto w = N.w;
  auto ws = N.ws;
  auto mt = N.mt;
  std::vector<ExactSum> work(bodies_.size());
  for (size_t k = 0; k < bodies_.size(); ++k) {
    const RigidBodyState& b = bodies_[k];
    double spin[3];
    if (b.prescribed) {
      const double tm = model.t.time + 0.5 * dt;
      const double rate = b.ramp > 0 && tm < b.ramp ? b.omega * tm / b.ramp : b.omega;
      for (int d = 0; d < 3; ++d) spin[d] = rate * b.axis[size_t(d)];
    } else {
      const V3 om = angularVelocity(b, b.R, b.L);
      for (int d = 0; d < 3; ++d) spin[d] = om[size_t(d)];
    }
    double R[9], cb[3], cr[3];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) R[3 * i + j] = Rn[k][size_t(i)][size_t(j)];
      cb[i] = cn[k][size_t(i)], cr[i] = c0[k][size_t(i)];
    }
    const int kb = int(k);
    Kokkos::parallel_reduce(
        "shrike::rigid_node_velocities", RangePolicy(0, N.count),
        KOKKOS_LAMBDA(int i, ExactSum& u) {
          if (body(i) != kb) return;
          const double r[3] = {x0(i, 0) - cr[0], x0(i, 1) - cr[1], x0(i, 2) - cr[2]};
          for (int d = 0; d < 3; ++d) {
            double Rr = 0;
            for (int j = 0; j < 3; ++j) Rr += R[3 * d + j] * r[j];
            v(i, d) = dt > 0 ? (cb[d] + Rr - x(i, d)) / dt : v(i, d);
          }
          if (Im(i) > 0)
            for (int d = 0; d < 3; ++d) w(i, d) = spin[d];
          if (counted(i)) {
            for (int d = 0; d < 3; ++d) u += -(f(i, d) * 0.5 * (vs(i, d) + v(i, d)) * dtMid);
            if (Im(i) > 0)
              for (int d = 0; d < 3; ++d) u += -(mt(i, d) * 0.5 * (ws(i, d) + w(i, d)) * dtMid);
          }
        },
        ExactReducer<ExactSum>(work[k]));
  }
  return work;
}

void RigidBodies::addSums(const Model& model, LocalSums& s) const {
  // Bodies are replicated: their own quantities count on the root rank only; the forces are
  // already global.
  const bool root = model.rootRank();
  for (const auto& b : bodies_) {
    if (root) {
      if (b.prescribed) {
        s.external += b.externalWork;
      } else {
        s.kinetic += b.kinetic;
        for (int d = 0; d < 3; ++d) s.momentum[size_t(d)] += b.momentum[size_t(d)];
        s.mass += b.mass;
      }
    }
    const double w = root ? 1.0 : 0.0;
    const char* c[3] = {"x", "y", "z"};
    for (int d = 0; d < 3; ++d)
      s.column("rigid_" + b.name + "_force_" + c[d], w * b.force[size_t(d)]);
    for (int d = 0; d < 3; ++d)
      s.column("rigid_" + b.name + "_moment_" + c[d], w * b.moment[size_t(d)]);
    if (!b.prescribed)
      for (int d = 0; d < 3; ++d) s.column("rigid_" + b.name + "_L_" + c[d], w * b.L[size_t(d)]);
  }
}

// Restart: each body's state, the same on every rank. The mass properties come from the
// elements again and must agree (the same model).
namespace {
std::vector<double> packBody(const RigidBodyState& b) {
  std::vector<double> v = {b.mass, b.externalWork, b.kinetic};
  for (const auto* a : {&b.com, &b.vcom, &b.L, &b.force, &b.moment, &b.momentum})
    v.insert(v.end(), a->begin(), a->end());
  for (const auto& row : b.R) v.insert(v.end(), row.begin(), row.end());
  return v;
}
}  // namespace

void RigidBodies::saveState(StateWriter& w, const Model&) const {
  for (const auto& b : bodies_) w.values(b.name, packBody(b));
}

void RigidBodies::loadState(const StateReader& r, Model&) {
  for (auto& b : bodies_) {
    const std::vector<double> v = r.values(b.name);
    if (v.size() != packBody(b).size()) r.fail("rigid body '" + b.name + "': malformed state");
    if (std::abs(v[0] - b.mass) > 1e-12 * std::abs(b.mass))
      r.fail("rigid body '" + b.name + "' has another mass than in the input: another model");
    size_t k = 1;
    b.externalWork = v[k++], b.kinetic = v[k++];
    for (auto* a : {&b.com, &b.vcom, &b.L, &b.force, &b.moment, &b.momentum})
      for (auto& x : *a) x = v[k++];
    for (auto& row : b.R)
      for (auto& x : row) x = v[k++];
  }
}

}  // namespace shrike

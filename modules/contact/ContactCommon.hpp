// The pieces every penalty node-to-face contact shares (theory.md §5): the master face set
// gathered from FE blocks, the bilinear projection and the choice of the penetrated face, the
// penalty stiffness, Coulomb friction, the bucket search and the per-interface diagnostics.
// "Particles to Surface" (ParticleContact.cpp) and "Nodes to Surface" (NodeContact.cpp) differ
// only in who the slaves are.
#pragma once

#include <array>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "core/Collective.hpp"
#include "core/Model.hpp"
#include "core/Parameters.hpp"

namespace shrike {
class StateWriter;
class StateReader;
}  // namespace shrike

namespace shrike::contact {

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
    const double dNx[4] = {-0.25 * (1 - eta), 0.25 * (1 - eta), 0.25 * (1 + eta),
                           -0.25 * (1 + eta)};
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
  // All master faces of an interface, gathered from the blocks: node indices, the element's
  // volume and the face's area (both of the reference geometry, x0), the block's bulk modulus
  // (0 for rigid), the shell half-thickness (0 for solids), two-sidedness (shells) and the part
  // of the face.
  Int2DView nodes;
  ScalarView volume, area, bulk, halfThickness;
  IntView twoSided, part;
  int count = 0;
  double size = 0;  // the largest distance between two nodes of a face, at set-up
};

// One exterior face: face `face` of model.elements[block].faces (theory.md §5.1).
struct FaceRef {
  int block = -1, face = -1;
  bool operator<(const FaceRef& o) const {
    return block != o.block ? block < o.block : face < o.face;
  }
  bool operator==(const FaceRef& o) const { return block == o.block && face == o.face; }
};

// The exterior faces of every FE block of the model parts `parts`; fails naming `param` when a
// part has no elements.
std::vector<FaceRef> partFaces(Model& model, const std::vector<int>& parts, const Params& p,
                               const char* param);

// The faces of the mesh's side sets `sets` (names, or ids), each the exterior face of an FE
// part's block with the orientation of §5.1 (outward; shells: sides 1 and 2 are the element,
// two-sided), in the order of the blocks' exterior faces; a face in two sets counts once.
// Fails naming `param` when a set is not in the mesh (listing the mesh's side sets), is empty,
// or holds a face that is not an exterior face of an FE part's block (an interior face, a
// shell edge, an SPH block).
std::vector<FaceRef> sideSetFaces(Model& model, const std::vector<std::string>& sets,
                                  const Params& p, const char* param);

// The model nodes of the mesh's node sets `sets` (names, or ids), sorted (the same order on
// every rank: the exterior nodes every rank holds keep their relative numbering); each must be
// a node of an exterior face of an FE part's block (fails naming `param` otherwise).
std::vector<int> nodeSetNodes(Model& model, const std::vector<std::string>& sets, const Params& p,
                              const char* param);

// The master faces of an interface: the exterior faces of the parts `masterParts` and the
// faces of the side sets 'Master Side Sets', each once, in the blocks' face order.
std::vector<FaceRef> masterFaces(Model& model, const Params& p,
                                 const std::vector<int>& masterParts);

// The face set of the faces `faces` (in that order).
FaceSet makeFaceSet(Model& model, const std::vector<FaceRef>& faces);

// makeFaceSet(partFaces(...)).
FaceSet gatherFaces(Model& model, const std::vector<int>& parts, const Params& p,
                    const char* param);

// theory.md §5.5, eqs. (71)-(73): the eroding master surface of the FE parts `parts` (LS-DYNA
// ERODING_*). A deformable block's face is a master face while exactly one of its elements is
// live, oriented outward for that element; rigid blocks keep their exterior faces. Every rank
// knows the same eroded elements, so the face set and its order are the same on every rank.
class ErodingSurface {
 public:
  // Asks, before the decomposition, that the parts' interior face nodes be held by every rank.
  static void prepare(Model& model, const std::vector<int>& parts);
  // Follows the erosion of the blocks of `parts`; the surface is that of the blocks of
  // `surfaceParts` (a subset; all of `parts` when empty): "Nodes to Surface" also follows the
  // erosion of slave parts whose faces are no masters.
  void setup(Model& model, const std::vector<int>& parts,
             const std::vector<int>& surfaceParts = {});
  // The elements of this rank that eroded since the last call, as records (block, gid) to be
  // gathered to every rank (a Collective); add() then takes every rank's, and is true if the
  // set grew (the face set must then be rebuilt).
  std::vector<double> freshlyEroded(const Model& model);
  bool add(const std::vector<double>& all);
  // The master faces for the eroded set known now, in block then face order (eq. (71)).
  FaceSet faces(Model& model);
  // For each face of the last faces(): 1 if erosion exposed it (not a face of the first set).
  const std::vector<char>& exposed() const { return exposed_; }
  // The identity (block, 2 x list index + reversed) of each face of the last faces().
  const std::vector<std::pair<int, long long>>& keys() const { return keyList_; }
  long long erodedCount() const { return (long long)eroded_.size(); }
  // theory.md eq. (75): per node of this rank, 0 when it is a node of the followed deformable
  // blocks and every element of it there has eroded (it belongs to no live element), else 1.
  std::vector<char> liveNodes(const Model& model) const;
  // Restart: the eroded elements known (block, gid), the same on every rank.
  std::vector<double> save() const;
  void load(Model& model, const std::vector<double>& v);

 private:
  void markKnown(Model& model);
  std::vector<int> blocks_;         // FE blocks of the parts
  std::vector<int> surfaceBlocks_;  // ... of those whose faces are the surface
  std::set<std::pair<int, long long>> eroded_;
  std::vector<std::vector<char>> known_;  // per block: this rank's elements already gathered
  std::set<std::pair<int, long long>> initialKeys_;  // (block, 2 x list index + reversed)
  std::vector<char> exposed_;
  std::vector<std::pair<int, long long>> keyList_;
  bool built_ = false;
};

// The index of part `name`; fails naming `param`, the closest name and the parts otherwise.
int partIndex(const Model& model, const std::string& name, const Params& p, const char* param);

// The penalty and friction options every interface declares (theory.md eqs. (51), (53)).
struct PenaltyOptions {
  double fs = 0.1, soft = 0.1, cap = 1, mus = 0, mud = 0, dc = 0, damping = 0;
  int interval = 10;
};
void addPenaltySpec(Spec& s, const char* softDoc);
PenaltyOptions penaltyOptions(const Params& p);

// The penetrated face chosen for one slave point (theory.md §5.2).
struct FaceHit {
  int face = -1;
  double d = -1e300, g = 0, xi = 0, eta = 0, n[3] = {0, 0, 0};
};

// Outward normal of a face, unnormalised: the diagonals' cross product (right-hand rule of the
// face order); its length is twice the face's area.
KOKKOS_INLINE_FUNCTION void faceCross(const double X[4][3], double nn[3]) {
  const double d1[3] = {X[2][0] - X[0][0], X[2][1] - X[0][1], X[2][2] - X[0][2]};
  const double d2[3] = {X[3][0] - X[1][0], X[3][1] - X[1][1], X[3][2] - X[1][2]};
  nn[0] = d1[1] * d2[2] - d1[2] * d2[1];
  nn[1] = d1[2] * d2[0] - d1[0] * d2[2];
  nn[2] = d1[0] * d2[1] - d1[1] * d2[0];
}

// theory.md eq. (50a): the gap of a point p (contact thickness r) in front of face f (corners X)
// whose projection falls outside it, to the nearest point c of the face's boundary:
// g = |p - c| - t_s/2 - r along n = (p - c)/|p - c| (the face's edges and corners rounded, as
// Radioss's TYPE7 gap around edges). Kept in `best` when penetrated and less deep than it.
KOKKOS_INLINE_FUNCTION void edgeGap(const FaceSet& F, int f, const double X[4][3],
                                    const double p[3], double r, FaceHit& best) {
  const double reach = r + F.halfThickness(f);
  if (!(reach > 0)) return;
  double nn[3];
  faceCross(X, nn);
  double e2 = 1e300, c[3] = {0, 0, 0}, xi = 0, eta = 0;
  const double cxi[4] = {-1, 1, 1, -1}, ceta[4] = {-1, -1, 1, 1};  // the corners' (xi, eta)
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) % 4;
    double e[3], w[3], ee = 0, we = 0;
    for (int d = 0; d < 3; ++d) e[d] = X[k1][d] - X[k][d], w[d] = p[d] - X[k][d];
    for (int d = 0; d < 3; ++d) ee += e[d] * e[d], we += w[d] * e[d];
    double t = ee > 0 ? we / ee : 0.0;
    t = t < 0 ? 0.0 : (t > 1 ? 1.0 : t);
    double q[3], q2 = 0;
    for (int d = 0; d < 3; ++d) q[d] = X[k][d] + t * e[d], q2 += (p[d] - q[d]) * (p[d] - q[d]);
    if (q2 < e2) {
      e2 = q2;
      for (int d = 0; d < 3; ++d) c[d] = q[d];
      xi = (1 - t) * cxi[k] + t * cxi[k1], eta = (1 - t) * ceta[k] + t * ceta[k1];
    }
  }
  const double dist = kmath::sqrt(e2);
  if (!(dist > 0) || dist >= reach) return;
  const double side = (p[0] - c[0]) * nn[0] + (p[1] - c[1]) * nn[1] + (p[2] - c[2]) * nn[2];
  // In front of a solid's face (behind it is inside the solid); a shell's edge is round all
  // round, in its plane too.
  if (!F.twoSided(f) && !(side > 0)) return;
  if (!(dist > best.d)) return;
  best.face = f, best.d = dist, best.g = dist - reach, best.xi = xi, best.eta = eta;
  for (int d = 0; d < 3; ++d) best.n[d] = (p[d] - c[d]) / dist;
}

// theory.md eq. (50): projects p (contact thickness r) on the candidate faces cand[c0, c1) and
// returns the face it penetrates (g < 0); hit.face < 0 if none. Which face when several qualify:
// `nearest` false (particles), the penetrated face the point is least deep behind; `nearest`
// true (FE nodes, §5.4), the face nearest to the point (distance to the face clamped to its
// edges), penetrated or not, and contact only if that face is penetrated: a node just outside a
// solid's face is not taken as deep behind the neighbouring face whose 2 % extension reaches it.
// Particles (not `nearest`) also meet the faces' rounded edges and corners (theory.md eq. (50a)):
// when no face's projection takes the point, the gap to the nearest point of a face's boundary.
KOKKOS_INLINE_FUNCTION FaceHit findPenetratedFace(const FaceSet& F, const Vec3View& nx,
                                                  const IntView& cand, int c0, int c1,
                                                  const double p[3], double r,
                                                  bool nearest = false) {
  const double tol = 0.02;  // faces extended by 2 % so that slaves cannot slip at edges
  FaceHit hit, edge;
  double bestDist2 = 1e300;
  for (int c = c0; c < c1; ++c) {
    const int f = cand(c);
    double X[4][3], cen[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) X[k][d] = nx(F.nodes(f, k), d), cen[d] += 0.25 * X[k][d];
    // Cheap rejection: outside the face's bounding sphere grown by the thicknesses.
    double R2 = 0;
    for (int k = 0; k < 4; ++k) {
      const double e2 = (X[k][0] - cen[0]) * (X[k][0] - cen[0]) +
                        (X[k][1] - cen[1]) * (X[k][1] - cen[1]) +
                        (X[k][2] - cen[2]) * (X[k][2] - cen[2]);
      R2 = e2 > R2 ? e2 : R2;
    }
    const double reach = kmath::sqrt(R2) * (1 + tol) + r + F.halfThickness(f);
    const double pc2 = (p[0] - cen[0]) * (p[0] - cen[0]) + (p[1] - cen[1]) * (p[1] - cen[1]) +
                       (p[2] - cen[2]) * (p[2] - cen[2]);
    if (pc2 > reach * reach) continue;
    double xi, eta;
    projectOnQuad(X, p, xi, eta);
    if (kmath::fabs(xi) > 1 + tol || kmath::fabs(eta) > 1 + tol) {
      if (!nearest) edgeGap(F, f, X, p, r, edge);
      continue;
    }
    double Nq[4];
    quadShape(xi, eta, Nq);
    double s[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) s[d] += Nq[k] * X[k][d];
    double nn[3];
    faceCross(X, nn);
    const double ln = kmath::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    if (!(ln > 0)) continue;
    for (int d = 0; d < 3; ++d) nn[d] /= ln;
    double dist = (p[0] - s[0]) * nn[0] + (p[1] - s[1]) * nn[1] + (p[2] - s[2]) * nn[2];
    if (F.twoSided(f) && dist < 0) {
      dist = -dist;
      for (int d = 0; d < 3; ++d) nn[d] = -nn[d];
    }
    const double g = dist - F.halfThickness(f) - r;
    // A solid face tells penetrations up to half its element's depth V / A: deeper points
    // belong to the faces on the other side (theory.md §5.2).
    const double depthF = F.twoSided(f) ? 1e300 : 0.5 * F.volume(f) / (0.5 * ln);
    if (dist < -depthF) continue;
    if (nearest) {
      // Distance to the face's nearest point, (xi, eta) clamped to the face.
      const double cx = xi > 1 ? 1 : (xi < -1 ? -1 : xi), ce = eta > 1 ? 1 : (eta < -1 ? -1 : eta);
      double Nc[4], e2 = 0;
      quadShape(cx, ce, Nc);
      for (int d = 0; d < 3; ++d) {
        double xc = 0;
        for (int k = 0; k < 4; ++k) xc += Nc[k] * X[k][d];
        e2 += (p[d] - xc) * (p[d] - xc);
      }
      if (e2 < bestDist2) {
        bestDist2 = e2;
        hit.face = f, hit.d = dist, hit.g = g, hit.xi = xi, hit.eta = eta;
        for (int d = 0; d < 3; ++d) hit.n[d] = nn[d];
      }
      continue;
    }
    if (g >= 0) continue;
    // The face the slave is least deep behind wins (it leaves through that face).
    if (dist > hit.d) {
      hit.face = f, hit.d = dist, hit.g = g, hit.xi = xi, hit.eta = eta;
      for (int d = 0; d < 3; ++d) hit.n[d] = nn[d];
    }
  }
  if (nearest && hit.g >= 0) hit.face = -1;
  // theory.md eq. (50a): the rounded edges only where no face's projection takes the point, so a
  // point over a face (or over the shared edge of two) keeps the plane gap (50).
  if (!nearest && hit.face < 0 && edge.face >= 0) return edge;
  return hit;
}

// theory.md eq. (51): k = min(max(f_s K A^2 / V, s m / dt^2), c_k m / dt^2) for the slave of
// mass m on face f (K = 0 on rigid faces: the soft term alone); A and V are the reference
// face's area and element's volume, so a face that stretches does not stiffen a loaded spring.
// dtk is the step of the searches (the largest so far).
KOKKOS_INLINE_FUNCTION double penaltyStiffness(const PenaltyOptions& o, const FaceSet& F, int f,
                                               double m, double dtk) {
  const double A = F.area(f);
  const double kseg = o.fs * F.bulk(f) * A * A / F.volume(f);
  const double ksoft = dtk > 0 ? o.soft * m / (dtk * dtk) : 0.0;
  // Capped for stability: a light slave on a stiff face would otherwise make an explicit
  // spring faster than the step (k < 4 m / dt^2 is the limit).
  const double kcap = dtk > 0 ? o.cap * m / (dtk * dtk) : kseg;
  const double k = kseg > ksoft ? kseg : ksoft;
  return k < kcap ? k : kcap;
}

// theory.md eq. (52b): the slave's offset o <= 0 after this step, from its raw gap g < 0, its
// gap of the last step `base` (0 when it was not in contact) and its offset `o`: a gap that
// deepened beyond twice the relative approach over the step (the more approaching of the
// integer-time and half-step normal velocities vr, vrh against the normal n) is kept out of the
// spring; the offset rises with the gap as the slave leaves. `history` false (t = 0): initial
// penetrations are pushed out. The spring then acts on g - o.
KOKKOS_INLINE_FUNCTION double contactHistoryOffset(double g, double base, double o,
                                                   const double n[3], const double vr[3],
                                                   const double vrh[3], double dt, bool history) {
  if (history) {
    const double an = -(vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2]);
    const double ah = -(vrh[0] * n[0] + vrh[1] * n[1] + vrh[2] * n[2]);
    const double vn = an > ah ? an : ah;  // the approach speed (> 0 approaching)
    const double allow = 2 * (vn > 0 ? vn : 0.0) * dt;
    if (g - base < -allow) o += g - base + allow;
  }
  return o > g ? o : g;
}

// theory.md eq. (52a): the normal force magnitude on a slave of mass m at gap g < 0 with
// stiffness k, moving at vr relative to the face (unit normal n): the spring -k g plus viscous
// damping at the fraction o.damping of critical, 2 sqrt(k m), on the normal speed; never pulling.
KOKKOS_INLINE_FUNCTION double normalForce(const PenaltyOptions& o, double k, double g, double m,
                                          const double n[3], const double vr[3]) {
  double fn = -k * g;
  if (o.damping > 0) {
    const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    fn -= o.damping * 2 * kmath::sqrt(k * m) * vn;
    if (fn < 0) fn = 0;
  }
  return fn;
}

// theory.md eq. (53): Coulomb friction on the slave (mass m) sliding at vr against the face;
// adds the tangential force to F, at most the force that stops the sliding in one step.
KOKKOS_INLINE_FUNCTION void addFriction(const PenaltyOptions& o, double fn, const double n[3],
                                        const double vr[3], double m, double dt, double F[3]) {
  if (!(o.mus > 0) || !(dt > 0)) return;
  const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
  const double vt[3] = {vr[0] - vn * n[0], vr[1] - vn * n[1], vr[2] - vn * n[2]};
  const double lt = kmath::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
  if (!(lt > 0)) return;
  const double mu = o.mud + (o.mus - o.mud) * kmath::exp(-o.dc * lt);
  double ft = mu * fn;
  const double stop = m * lt / dt;
  if (stop < ft) ft = stop;
  for (int d = 0; d < 3; ++d) F[d] -= ft * vt[d] / lt;
}

// theory.md eq. (55): the reduced mass of a slave of mass ms and the point Nq of face f (the face
// point's mass 1 / sum N_a^2 / m_a of the nodes' lumped masses; infinite on a rigid face), for
// the soft term, the cap and the damping: a light face under a heavy slave must not make the
// pair's spring faster than the step.
KOKKOS_INLINE_FUNCTION double reducedMass(double ms, const ScalarView& nodeMass, const FaceSet& F,
                                          int f, const double Nq[4]) {
  double inv = 0;
  if (F.bulk(f) > 0)
    for (int q = 0; q < 4; ++q) {
      const double ma = nodeMass(F.nodes(f, q));
      inv += ma > 0 ? Nq[q] * Nq[q] / ma : 0.0;
    }
  return ms / (1 + ms * inv);
}

// The velocity of the slave (vs) relative to the face point with shape functions Nq.
KOKKOS_INLINE_FUNCTION void relativeVelocity(const double vs[3], const Vec3View& nodeV,
                                             const FaceSet& F, int f, const double Nq[4],
                                             double vr[3]) {
  for (int d = 0; d < 3; ++d) vr[d] = vs[d];
  for (int q = 0; q < 4; ++q)
    for (int d = 0; d < 3; ++d) vr[d] -= Nq[q] * nodeV(F.nodes(f, q), d);
}

// theory.md eq. (52): the reaction -N_a F of the force F on a slave, on the face's nodes, into
// the nodes' contact forces (a scatter-view access; the scheduler adds them to the node forces,
// theory.md §6.4).
template <class Access>
KOKKOS_INLINE_FUNCTION void addReaction(Access& contactForce, const FaceSet& F, int f,
                                        const double Nq[4], const double Fs[3]) {
  for (int q = 0; q < 4; ++q)
    for (int d = 0; d < 3; ++d) contactForce(F.nodes(f, q), d) -= Nq[q] * Fs[d];
}

// This step's contact forces on the FE nodes from the slaves' records (theory.md eq. 52, §6.4):
// slave s with face(s) >= 0 puts -N_a F on the face's nodes and, when `slaveNode` is given (FE
// slaves), F on its own node. This rank's load records; gathered to every rank (a Collective),
// they are added on every rank in the order of keys(s), or of s itself without keys
// (Model::addNodeLoads), into the nodes' contact forces.
NodeLoads contactLoads(const Model& model, const FaceSet& F, int n, const IntView& face,
                       const Kokkos::View<double* [4], Layout, MemSpace>& shape,
                       const Vec3View& force, const GidView* keys, const IntView* slaveNode);

// theory.md §5.3: the faces' boxes grown by `margin` binned on a grid; slave i (point pts[3i..],
// active[i]) lists the faces whose grown box holds it and that allow(i, face) accepts (all when
// allow is empty). Only faces reaching the active slaves' box are binned. CSR result.
void bucketCandidates(const FaceSet& F, const Vec3View& nodeX, const std::vector<double>& pts,
                      const std::vector<char>& active, double margin,
                      const std::function<bool(int, int)>& allow, IntView& start, IntView& list);

// The largest speed of the face nodes (search margin).
double largestFaceNodeSpeed(const FaceSet& F, const Vec3View& nodeV);

// Per-interface output (theory.md §5): force on the masters, active contacts, largest
// penetration, contact energy (eq. (54)), all global; only the root's copy enters the summed
// history.
struct Diagnostics {
  ExactSum energy;  // this rank's share: exact sums of the slaves' terms (theory.md §6.4)
  double maxPenetration = 0;
  std::array<double, 3> force{0, 0, 0};  // on every rank
  long long active = 0;
  long long globalActive = 0;  // on every rank
  // After the force kernel: this rank's force on the masters and its share of the contact
  // energy's change over the step (minus the contact forces' work), as exact sums of the
  // slaves' terms, count and largest penetration. declare() appends this rank's values to the
  // sums and maxima of a Collective; apply() reads their combination over the ranks there (from
  // the same positions) and returns how many of each it read.
  void declare(std::vector<ExactSum>& sums, std::vector<double>& maxima, const ExactSum f[3],
               const ExactSum& dEnergy, int count, double maxPen);
  static constexpr size_t kSums = 4, kMaxima = 1;
  void apply(const std::vector<ExactSum>& sums, const std::vector<double>& maxima, bool first);
  // Restart (core/io/Checkpoint.hpp): the energy (this rank's share) and the last values.
  void save(StateWriter& w) const;
  void load(const StateReader& r);
  // The history columns contact_<name>_force_x/y/z, _active, _max_penetration, _energy.
  void addSums(const Model& model, LocalSums& s, const std::string& name) const;
  // At t = 0: slaves already inside a master are reported, or the run stops (Error).
  void reportInitial(const Model& model, const Params& p, const std::string& name,
                     const char* what) const;
};

// The contact phase of an interface in stages (Component::runStage), with the values combined
// over the ranks between them (core/Collective.hpp): the elements eroded on any rank (an
// eroding surface, theory.md §5.5), the search margin's speeds when a search is due (§5.3),
// then the forces' totals, maxima and load records (§5.4). The interface `I` (a friend) has
// initialised_, stepsSinceSearch_, opt_.interval, eroding_, erosion_ and onErosion(model),
// searchSpeeds(model), search(model, maxima), computeForces(model, first, c),
// applyTotals(model, c).
struct ContactStages {
  enum class Step { Erosion, Search, Candidates, Forces, Totals };
  Step next = Step::Erosion;
  bool first = false;         // the first step: no work yet, initial penetrations reported
  bool keepSchedule = false;  // the search after a restart keeps the run's schedule

  template <class I>
  bool run(I& in, int stage, Model& model, Collective& c) {
    if (stage == 0) next = Step::Erosion, first = !in.initialised_;
    for (;;) switch (next) {
        case Step::Erosion:
          next = Step::Search;
          if (in.eroding_) {
            c.gather(in.erosion_.freshlyEroded(model));
            return true;
          }
          break;
        case Step::Search: {
          // The surface follows the elements eroded on any rank, and the candidates follow the
          // surface.
          const bool eroded = in.eroding_ && in.erosion_.add(c.records());
          if (eroded) in.onErosion(model);
          next = Step::Forces;
          const int interval = in.opt_.interval;
          if (model.rebuild || in.stepsSinceSearch_ >= interval || first || eroded) {
            keepSchedule = model.restartRebuild && in.stepsSinceSearch_ < interval;
            c.max(in.searchSpeeds(model));
            next = Step::Candidates;
            return true;
          }
          break;
        }
        case Step::Candidates:
          in.search(model, c.maxima());
          next = Step::Forces;
          break;
        case Step::Forces:
          ++in.stepsSinceSearch_;
          in.computeForces(model, first, c);
          next = Step::Totals;
          return true;
        case Step::Totals:
          in.applyTotals(model, c);
          in.initialised_ = true;
          return false;
      }
  }
};

}  // namespace shrike::contact

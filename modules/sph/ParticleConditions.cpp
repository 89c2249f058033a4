// Boundary conditions on particles (theory.md §2.8): prescribed velocity on a particle set,
// gravity, planar rigid walls with their reaction force.
#include <cmath>
#include <tuple>

#include "core/Component.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "core/Scheduler.hpp"
#include "core/io/Checkpoint.hpp"

namespace shrike {

namespace {

// The bits of a named set among the particle sets and the FE node sets (-1 where it is not
// one), or an InputError listing both kinds.
std::pair<int, int> setBits(const Model& model, const Params& p, const std::string& name) {
  const int pb = model.particleSetBit(name), nb = model.nodeSetBit(name);
  if (pb >= 0 || nb >= 0) return {pb, nb};
  std::vector<std::string> all = model.particleSets;
  all.insert(all.end(), model.nodeSets.begin(), model.nodeSets.end());
  std::string msg = "parameter 'Set' = '" + name + "' names no particle set and no node set.";
  const std::string close = closestMatch(name, all);
  if (!close.empty()) msg += " Did you mean '" + close + "'?";
  p.fail(msg + " Particle sets (SPH parts and node sets holding particles): " +
         (model.particleSets.empty() ? std::string("(none)") : joinQuoted(model.particleSets)) +
         "; FE node sets (FE parts and mesh node sets): " +
         (model.nodeSets.empty() ? std::string("(none)") : joinQuoted(model.nodeSets)) + ".");
}

// The "Point" and unit "Normal" of a plane condition.
Spec planeSpec(const std::string& normalDoc) {
  Spec s;
  s.vec3Required("Point", "mm", "a point of the plane");
  s.vec3Required("Normal", "", normalDoc);
  return s;
}
std::array<double, 3> unitNormal(const Params& p) {
  auto n = p.vec3("Normal");
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(l > 0)) p.fail("'Normal' must be a non-zero vector");
  return {n[0] / l, n[1] / l, n[2] / l};
}

// A particle that would cross the plane (point q, unit normal n towards the particles) in the
// coming step has its normal velocity reduced so that it lands on the plane. Returns the
// normal impulse taken (the wall's reaction times the step).
ExactSum landOnPlane(Model& model, const std::array<double, 3>& point,
                     const std::array<double, 3>& normal, double scale) {
  auto& P = model.particles;
  auto x = P.x;
  auto v = P.v;
  auto m = P.m;
  const double n[3] = {normal[0], normal[1], normal[2]};
  const double q[3] = {point[0], point[1], point[2]};
  const double dt = model.t.dt;
  ExactSum impulse;
  Kokkos::parallel_reduce(
      "shrike::bc_land_on_plane", RangePolicy(0, P.numOwned),
      KOKKOS_LAMBDA(int i, ExactSum& J) {
        const double d =
            (x(i, 0) - q[0]) * n[0] + (x(i, 1) - q[1]) * n[1] + (x(i, 2) - q[2]) * n[2];
        const double vn = v(i, 0) * n[0] + v(i, 1) * n[1] + v(i, 2) * n[2];
        if (d + dt * vn >= 0) return;
        const double dv = -(d > 0 ? d : 0.0) / dt - vn;  // > 0: the velocity that reaches the plane
        for (int k = 0; k < 3; ++k) v(i, k) += dv * n[k];
        J += m(i) * dv * scale;
      },
      ExactReducer<ExactSum>(impulse));
  return impulse;
}

// ---------------------------------------------------------------------------- Velocity ---
class PrescribedVelocity : public BoundaryCondition {
 public:
  static Spec spec() {
    Spec s;
    s.stringRequired("Set", "particle set or FE node set (a part name or an Exodus node set)");
    s.vec3("Velocity", {0, 0, 0}, "mm/ms", "prescribed velocity");
    s.boolean("X", true, "prescribe the x component");
    s.boolean("Y", true, "prescribe the y component");
    s.boolean("Z", true, "prescribe the z component");
    s.boolean("RX", false,
              "FE nodes with rotations (shells): prescribe the x angular velocity (to the x "
              "component of 'Angular Velocity')");
    s.boolean("RY", false, "FE nodes with rotations (shells): prescribe the y angular velocity");
    s.boolean("RZ", false, "FE nodes with rotations (shells): prescribe the z angular velocity");
    s.vec3("Angular Velocity", {0, 0, 0}, "rad/ms",
           "FE nodes with rotations (shells): the angular velocity that RX, RY, RZ prescribe "
           "(0: a clamped edge)");
    return s;
  }
  explicit PrescribedVelocity(const Params& p)
      : p_(p), v_(p.vec3("Velocity")), w_(p.vec3("Angular Velocity")) {
    mask_[0] = p.boolean("X"), mask_[1] = p.boolean("Y"), mask_[2] = p.boolean("Z");
    rot_[0] = p.boolean("RX"), rot_[1] = p.boolean("RY"), rot_[2] = p.boolean("RZ");
    if (!mask_[0] && !mask_[1] && !mask_[2] && !rot_[0] && !rot_[1] && !rot_[2])
      p.fail("X, Y, Z, RX, RY and RZ are all false: nothing to prescribe");
    for (int d = 0; d < 3; ++d)
      if (w_[size_t(d)] != 0 && !rot_[d])
        p.fail(std::string("'Angular Velocity' has a non-zero ") + "xyz"[d] + " component, but 'R" +
               "XYZ"[d] + "' is false: it would not be prescribed");
  }
  void setup(Model& model) override {
    std::tie(bit_, nodeBit_) = setBits(model, p_, p_.string("Set"));
    apply(model);  // the initial velocity too
  }
  std::string name() const override { return "Velocity " + p_.name(); }
  std::vector<Phase> phases() const override { return {Phase::Constraints}; }
  void run(Phase, Model& model) override { apply(model); }
  bool preload() const override { return true; }  // supports of the relaxed parts

  // Public: it holds device kernels (STYLE.md, kernels that nvcc accepts).
  void apply(Model& model) {
    const double val[3] = {v_[0], v_[1], v_[2]};
    const double om[3] = {w_[0], w_[1], w_[2]};
    const bool m[3] = {mask_[0], mask_[1], mask_[2]};
    const bool r[3] = {rot_[0], rot_[1], rot_[2]};
    if (bit_ >= 0) {
      auto& P = model.particles;
      auto v = P.v;
      auto sets = P.sets;
      const std::uint32_t bit = 1u << bit_;
      Kokkos::parallel_for(
          "shrike::bc_velocity", RangePolicy(0, P.numOwned), KOKKOS_LAMBDA(int i) {
            if (!(sets(i) & bit)) return;
            for (int d = 0; d < 3; ++d)
              if (m[d]) v(i, d) = val[d];
          });
    }
    if (nodeBit_ >= 0) {
      auto& N = model.nodes;
      auto v = N.v;
      auto w = N.w;
      auto sets = N.sets;
      const std::uint32_t bit = 1u << nodeBit_;
      Kokkos::parallel_for(
          "shrike::bc_node_velocity", RangePolicy(0, N.count), KOKKOS_LAMBDA(int i) {
            if (!(sets(i) & bit)) return;
            for (int d = 0; d < 3; ++d) {
              if (m[d]) v(i, d) = val[d];
              if (r[d]) w(i, d) = om[d];  // 0: a clamped edge (theory.md §4.3)
            }
          });
    }
  }

 private:
  Params p_;
  std::array<double, 3> v_, w_;
  bool mask_[3], rot_[3];
  int bit_ = -1, nodeBit_ = -1;
};
SHRIKE_REGISTER(BoundaryCondition, PrescribedVelocity, "Velocity",
                "Prescribed velocity components on a particle set or an FE node set (fixed when "
                "zero).")

// ----------------------------------------------------------------------------- Gravity ---
class Gravity : public BoundaryCondition {
 public:
  static Spec spec() {
    Spec s;
    s.vec3Required("Acceleration", "mm/ms^2",
                   "gravitational acceleration (9.81 m/s^2 = 9.81e-3 mm/ms^2)");
    return s;
  }
  explicit Gravity(const Params& p) : g_(p.vec3("Acceleration")) {}
  std::string name() const override { return "Gravity"; }
  std::vector<Phase> phases() const override { return {Phase::Forces, Phase::Update}; }
  void run(Phase phase, Model& model) override {
    auto& P = model.particles;
    auto a = P.a;
    auto v = P.v;
    auto m = P.m;
    auto st = P.status;
    const double g[3] = {g_[0], g_[1], g_[2]};
    if (phase == Phase::Forces) {
      Kokkos::parallel_for(
          "shrike::bc_gravity", RangePolicy(0, P.numOwned), KOKKOS_LAMBDA(int i) {
            if (st(i) != kActive) return;
            for (int d = 0; d < 3; ++d) a(i, d) += g[d];
          });
      // FE nodes: a force m g, in the body-force part fx that the scheduler adds to the
      // assembled node force (theory.md §4.1, §6.4): on every copy of a deformable node (each
      // copy holds the whole mass), on the counted copy of a rigid body's node (the body sums
      // its nodes' forces over the ranks).
      auto& N = model.nodes;
      auto fx = N.fx;
      auto nm = N.m;
      auto counted = N.counted;
      auto body = N.body;
      Kokkos::parallel_for(
          "shrike::bc_gravity_nodes", RangePolicy(0, N.count), KOKKOS_LAMBDA(int i) {
            if (body(i) < 0 || counted(i))
              for (int d = 0; d < 3; ++d) fx(i, d) += nm(i) * g[d];
          });
    } else {
      // Work of gravity over the step just taken, with the half-step velocity: each item's
      // term added exactly (theory.md §6.4).
      const double dt = model.t.dt;
      ExactSum w;
      Kokkos::parallel_reduce(
          "shrike::bc_gravity_work", RangePolicy(0, P.numOwned),
          KOKKOS_LAMBDA(int i, ExactSum& s) {
            if (st(i) == kActive)
              s += m(i) * (g[0] * v(i, 0) + g[1] * v(i, 1) + g[2] * v(i, 2)) * dt;
          },
          ExactReducer<ExactSum>(w));
      auto& N = model.nodes;
      auto nv = N.v;
      auto nm = N.m;
      auto counted = N.counted;
      ExactSum wn;
      Kokkos::parallel_reduce(
          "shrike::bc_gravity_work_nodes", RangePolicy(0, N.count),
          KOKKOS_LAMBDA(int i, ExactSum& s) {
            if (counted(i)) s += nm(i) * (g[0] * nv(i, 0) + g[1] * nv(i, 1) + g[2] * nv(i, 2)) * dt;
          },
          ExactReducer<ExactSum>(wn));
      work_ += w, work_ += wn;
    }
  }
  void addSums(const Model&, LocalSums& s) const override { s.external += work_; }
  // Restart: this rank's share of the work of gravity (its exact sum's words).
  void saveState(StateWriter& w, const Model&) const override {
    w.rankValues("work", work_.words());
  }
  void loadState(const StateReader& r, Model&) override {
    work_ = ExactSum::fromWords(r.rankValues("work"));
  }

 private:
  std::array<double, 3> g_;
  ExactSum work_;
};
SHRIKE_REGISTER(BoundaryCondition, Gravity, "Gravity",
                "Uniform gravitational acceleration on every particle and FE node; its work "
                "enters the energy balance as external work.")

// -------------------------------------------------------------------------- Rigid Wall ---
// A planar stonewall (LS-DYNA *RIGIDWALL_PLANAR): a particle that would cross the plane in
// this step has its normal velocity reduced so that it lands on the plane. The impulse taken
// is the wall's reaction; its rate is the force written to the time history.
class RigidWall : public BoundaryCondition {
 public:
  static Spec spec() {
    return planeSpec("normal of the wall, pointing to the side where particles are");
  }
  explicit RigidWall(const Params& p)
      : name_(p.name()), point_(p.vec3("Point")), normal_(unitNormal(p)) {}
  std::string name() const override { return "Rigid Wall " + name_; }
  std::vector<Phase> phases() const override { return {Phase::Constraints}; }
  void run(Phase, Model& model) override {
    // The impulse taken over the mean of the two half steps: the force, as exact terms.
    const double dtMid = 0.5 * (model.t.dtPrev + model.t.dt);
    force_ = landOnPlane(model, point_, normal_, dtMid > 0 ? 1.0 / dtMid : 0.0);
  }
  void addSums(const Model&, LocalSums& s) const override {
    s.column("wall_" + name_ + "_force", force_);
  }
  // Restart: this rank's share of the last step's wall force (in the history until the next
  // step recomputes it).
  void saveState(StateWriter& w, const Model&) const override {
    w.rankValues("force", force_.words());
  }
  void loadState(const StateReader& r, Model&) override {
    force_ = ExactSum::fromWords(r.rankValues("force"));
  }

 private:
  std::string name_;
  std::array<double, 3> point_, normal_;
  ExactSum force_;
};
SHRIKE_REGISTER(BoundaryCondition, RigidWall, "Rigid Wall",
                "A fixed planar rigid wall (stonewall) for particles; the normal reaction force "
                "(kN) is written to the time history as wall_<name>_force.")

// ---------------------------------------------------------------------- Symmetry Plane ---
// Mirror ghosts behind the plane (built by the scheduler with the halo) give the particles
// near it a full kernel support; a particle that would cross the plane in a step lands on it.
class SymmetryPlane : public BoundaryCondition {
 public:
  static Spec spec() { return planeSpec("normal of the plane, pointing into the material"); }
  explicit SymmetryPlane(const Params& p) : name_(p.name()) {
    plane_.point = p.vec3("Point");
    plane_.normal = unitNormal(p);
  }
  void setup(Model& model) override { model.scheduler->addMirrorPlane(plane_); }
  std::string name() const override { return "Symmetry Plane " + name_; }
  std::vector<Phase> phases() const override { return {Phase::Constraints}; }
  void run(Phase, Model& model) override { landOnPlane(model, plane_.point, plane_.normal, 0.0); }

 private:
  std::string name_;
  MirrorPlane plane_;
};
SHRIKE_REGISTER(BoundaryCondition, SymmetryPlane, "Symmetry Plane",
                "A plane of mirror symmetry for particles: mirror ghosts behind it (theory.md "
                "§2.8); particles cannot cross it.")

}  // namespace
}  // namespace shrike

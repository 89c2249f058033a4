// The blade monitor (theory.md §7.1): per-blade history of a bladed rotor, as an engine
// engineer reads a bird-strike run (LS-DYNA users assemble it from *DATABASE_NODOUT,
// *DATABASE_SECFORC and the element output). The blades are the connected pieces of a part's
// mesh blocks; for each one the history gets
//   tip deflection      the mean displacement of the tip nodes relative to the hub's rigid motion
//                       (theory.md eq. (77)), axial, tangential and radial;
//   root force, moment  the force the blade's root nodes pass to the hub and its moment about the
//                       root's centroid (eq. (78)), in the blade's rotating frame;
//   largest plastic strain and damage over the blade's material points, eroded mass.
// Everything is set up from the mesh as read (the same on every rank) and summed exactly or taken
// as a maximum, so the columns are the same bits on any number of ranks.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <unordered_map>

#include "core/Component.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "modules/fem/RigidBody.hpp"

namespace shrike {
namespace {

using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const V3& a, const V3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 unit(const V3& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

// Union-find over mesh node indices: the connected pieces of a set of elements.
struct Pieces {
  std::vector<int> parent;
  explicit Pieces(int n) : parent(size_t(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[size_t(i)] != i) i = parent[size_t(i)] = parent[size_t(parent[size_t(i)])];
    return i;
  }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[size_t(std::max(a, b))] = std::min(a, b);
  }
};

// The largest value of a per-point field over the elements els(lo) ... els(hi - 1), 0 if none.
double largest(const char* label, const ScalarView& field, const IntView& els, int lo, int hi,
               int ppe) {
  double m = 0;
  Kokkos::parallel_reduce(
      label, RangePolicy(lo, hi),
      KOKKOS_LAMBDA(int j, double& r) {
        for (int q = 0; q < ppe; ++q) {
          const double v = field(els(j) * ppe + q);
          if (v > r) r = v;
        }
      },
      Kokkos::Max<double>(m));
  return m > 0 ? m : 0.0;
}

// What one blade is in the reference configuration (the mesh as read).
struct BladeRef {
  V3 er{0, 0, 0}, et{0, 0, 0};  // radial and tangential unit vectors at its centroid
  V3 rootCentroid{0, 0, 0};
  int tips = 0, roots = 0;
  double angle = 0;  // of the centroid about the axis (deg), for the log
};

class BladeMonitor : public Monitor {
 public:
  static Spec spec() {
    Spec s;
    s.stringRequired("Part",
                     "the solid or shell part holding the blades: each connected piece "
                     "of its elements is one blade, numbered in the order of their "
                     "first nodes (the mesh's node order)");
    s.string("Hub", "",
             "the rigid part the blades turn with (deflections are measured relative to its "
             "motion); default: the part's 'Tied To'");
    s.string("Root Node Set", "",
             "the node set of the blade roots (their forces are what the blades pass to the "
             "hub); default: the part's 'Tied Node Set'");
    s.vec3("Axis", {0, 0, 0}, "",
           "the rotor axis (radial and tangential directions of each blade); default: the hub's "
           "rotation axis");
    s.vec3("Center", {0, 0, 0}, "mm", "a point of the rotor axis; default: the hub's centre");
    s.real("Tip Band", 0.01, "",
           "the tip nodes of a blade: those within this fraction of the blade's radial extent "
           "from its outermost node")
        .min(0, true)
        .max(0.5);
    return s;
  }
  explicit BladeMonitor(const Params& p)
      : p_(p), name_(p.name()), part_(p.string("Part")), band_(p.real("Tip Band")) {}
  std::string name() const override { return "Blade Monitor " + name_; }

  // Before the decomposition (every rank holds every node and element): the blades.
  void prepare(Model& model) override {
    const Params parts = model.input.sublist("Parts");
    if (!parts.hasSublist(part_))
      p_.fail("'Part' = '" + part_ +
              "' is not a part of the model. Parts: " + joinQuoted(parts.sublistNames()));
    const Params part = parts.sublist(part_);
    const std::string hub =
        p_.string("Hub").empty() && part.has("Tied To") ? part.string("Tied To") : p_.string("Hub");
    const std::string rootSet = p_.string("Root Node Set").empty() && part.has("Tied Node Set")
                                    ? part.string("Tied Node Set")
                                    : p_.string("Root Node Set");
    // The frame: the hub's rigid body, its axis and centre unless given.
    bodies_ = &rigidBodies(model);
    std::vector<std::string> rigid;
    for (size_t b = 0; b < bodies_->bodies().size(); ++b) {
      rigid.push_back(bodies_->bodies()[b].name);
      if (bodies_->bodies()[b].name == hub) hub_ = int(b);
    }
    if (!hub.empty() && hub_ < 0)
      p_.fail("'Hub' = '" + hub + "' is not a rigid part" +
              (rigid.empty() ? std::string(" (the model has none)")
                             : ". Rigid parts: " + joinQuoted(rigid)));
    V3 axis = p_.vec3("Axis"), center = p_.vec3("Center");
    if (hub_ >= 0 && bodies_->bodies()[size_t(hub_)].prescribed) {
      const RigidBodyState& b = bodies_->bodies()[size_t(hub_)];
      if (!p_.given("Axis")) axis = b.axis;
      if (!p_.given("Center")) center = b.center;
    }
    if (!(dot(axis, axis) > 0))
      p_.fail(
          "give 'Axis' (the rotor axis): there is no hub with a prescribed rotation to take "
          "it from");
    axis_ = unit(axis);

    // The blades: connected pieces of the part's elements, over the model's nodes as every
    // rank built them (before the decomposition: the same pieces, in the same order, on every
    // rank). Blades are numbered by their first node.
    const auto& N = model.nodes;
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), N.gid);
    auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x0);
    auto sets = Kokkos::create_mirror_view_and_copy(HostSpace(), N.sets);
    Pieces pieces(N.count);
    std::vector<char> inPart(size_t(N.count), 0);
    std::vector<int> elementsAt(size_t(N.count), 0);  // the part's elements at each node
    const int pid = model.partId(part_);
    for (const auto& E : model.elements) {
      if (E.part != pid || E.body >= 0) continue;
      auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
      for (int e = 0; e < E.numElements(); ++e)
        for (int a = 0; a < int(conn.extent(1)); ++a) {
          inPart[size_t(conn(e, a))] = 1, pieces.join(conn(e, 0), conn(e, a));
          ++elementsAt[size_t(conn(e, a))];
        }
    }
    std::vector<int> firsts;
    for (int i = 0; i < N.count; ++i)
      if (inPart[size_t(i)] && pieces.find(i) == i) firsts.push_back(i);
    if (firsts.empty()) p_.fail("part '" + part_ + "' has no deformable elements to monitor");
    blades_ = int(firsts.size());
    std::vector<int> bladeOf(size_t(N.count), -1);
    for (int i = 0; i < N.count; ++i)
      if (inPart[size_t(i)])
        bladeOf[size_t(i)] =
            int(std::lower_bound(firsts.begin(), firsts.end(), pieces.find(i)) - firsts.begin());
    // Reference frame of each blade, its tip and root nodes.
    auto X = [&](int i) { return V3{x0(i, 0), x0(i, 1), x0(i, 2)}; };
    std::vector<V3> sum(size_t(blades_), V3{0, 0, 0});
    std::vector<int> count(size_t(blades_), 0);
    for (int i = 0; i < N.count; ++i) {
      const int b = bladeOf[size_t(i)];
      if (b < 0) continue;
      for (int d = 0; d < 3; ++d) sum[size_t(b)][size_t(d)] += X(i)[size_t(d)];
      ++count[size_t(b)];
    }
    ref_.assign(size_t(blades_), BladeRef{});
    for (int b = 0; b < blades_; ++b) {
      V3 r = sub({sum[size_t(b)][0] / count[size_t(b)], sum[size_t(b)][1] / count[size_t(b)],
                  sum[size_t(b)][2] / count[size_t(b)]},
                 center);
      const double along = dot(r, axis_);
      for (int d = 0; d < 3; ++d) r[size_t(d)] -= along * axis_[size_t(d)];
      if (!(dot(r, r) > 1e-12 * (1 + along * along)))
        p_.fail("blade " + std::to_string(b + 1) + " of part '" + part_ +
                "' has its centroid on the rotor axis: no radial direction");
      BladeRef& B = ref_[size_t(b)];
      B.er = unit(r), B.et = cross(axis_, B.er);
      B.angle = std::atan2(dot(B.er, cross(axis_, perpendicular())), dot(B.er, perpendicular())) *
                180 / M_PI;
      if (std::fabs(B.angle) < 1e-9) B.angle = 0;  // no "-0.0 deg" in the log
    }
    std::vector<double> smin(size_t(blades_), 1e300), smax(size_t(blades_), -1e300);
    for (int i = 0; i < N.count; ++i) {
      const int b = bladeOf[size_t(i)];
      if (b < 0) continue;
      const double s = dot(sub(X(i), center), ref_[size_t(b)].er);
      smin[size_t(b)] = std::min(smin[size_t(b)], s),
      smax[size_t(b)] = std::max(smax[size_t(b)], s);
    }
    int rootBit = -1;
    if (!rootSet.empty()) {
      rootBit = model.nodeSetBit(rootSet);
      if (rootBit < 0)
        p_.fail("'Root Node Set' = '" + rootSet + "' is not a node set of the model" +
                (model.nodeSets.empty() ? std::string(" (it has none)")
                                        : ". Node sets: " + joinQuoted(model.nodeSets)));
    }
    hasRoot_ = rootBit >= 0;
    for (int i = 0; i < N.count; ++i) {
      const int b = bladeOf[size_t(i)];
      if (b < 0) continue;
      BladeRef& B = ref_[size_t(b)];
      const double s = dot(sub(X(i), center), B.er);
      const bool tip = s >= smax[size_t(b)] - band_ * (smax[size_t(b)] - smin[size_t(b)]);
      const bool root = hasRoot_ && (sets(i) & (1u << rootBit));
      if (tip) ++B.tips;
      if (root) {
        for (int d = 0; d < 3; ++d) B.rootCentroid[size_t(d)] += X(i)[size_t(d)];
        ++B.roots;
      }
      items_.emplace(gid(i), Item{b, tip, root, elementsAt[size_t(i)]});
    }
    for (int b = 0; hasRoot_ && b < blades_; ++b) {
      BladeRef& B = ref_[size_t(b)];
      if (B.roots == 0)
        p_.fail("blade " + std::to_string(b + 1) + " of part '" + part_ +
                "' has no node in 'Root Node Set' = '" + rootSet + "'");
      for (int d = 0; d < 3; ++d) B.rootCentroid[size_t(d)] /= B.roots;
    }
    if (model.rootRank()) {
      std::printf(
          "blade monitor '%s': %d blades of part '%s' (blade: angle of its centroid about "
          "the axis, tip nodes, root nodes):",
          name_.c_str(), blades_, part_.c_str());
      for (int b = 0; b < blades_; ++b)
        std::printf(" %d: %.1f deg %d %d;", b + 1, ref_[size_t(b)].angle, ref_[size_t(b)].tips,
                    ref_[size_t(b)].roots);
      std::printf("\n");
    }
  }

  // After the decomposition: this rank's items, grouped by blade.
  void setup(Model& model) override {
    const auto& N = model.nodes;
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), N.gid);
    auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
    std::vector<int> nodeBlade(size_t(N.count), -1);
    std::vector<std::vector<int>> rootNodes(static_cast<size_t>(blades_));
    std::vector<double> tipWeight(size_t(N.count), 0.0);
    for (int i = 0; i < N.count; ++i) {
      auto it = items_.find(gid(i));
      if (it == items_.end()) continue;
      const Item& item = it->second;
      nodeBlade[size_t(i)] = item.blade;
      if (item.tip) tipWeight[size_t(i)] = 1.0 / item.elements;
      if (!counted(i)) continue;
      if (item.root) rootNodes[size_t(item.blade)].push_back(i);
    }
    rootNodes_ = grouped("shrike::blade_monitor.roots", rootNodes, rootOffsets_);
    const int pid = model.partId(part_);
    for (size_t k = 0; k < model.elements.size(); ++k) {
      const ElementBlockData& E = model.elements[k];
      if (E.part != pid || E.body >= 0) continue;
      auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
      std::vector<std::vector<int>> els(static_cast<size_t>(blades_)),
          tipEls(static_cast<size_t>(blades_)), tipNodes(static_cast<size_t>(blades_));
      std::vector<std::vector<double>> tipWeights(static_cast<size_t>(blades_));
      for (int el = 0; el < E.numElements(); ++el) {
        const int b = nodeBlade[size_t(conn(el, 0))];
        if (b < 0) continue;
        els[size_t(b)].push_back(el);
        for (int a = 0; a < int(conn.extent(1)); ++a)
          if (tipWeight[size_t(conn(el, a))] > 0) {
            tipEls[size_t(b)].push_back(el), tipNodes[size_t(b)].push_back(conn(el, a));
            tipWeights[size_t(b)].push_back(tipWeight[size_t(conn(el, a))]);
          }
      }
      ElementGroup g;
      g.block = k;
      g.elements = grouped("shrike::blade_monitor.elements", els, g.offsets);
      g.tipElements = grouped("shrike::blade_monitor.tip_elements", tipEls, g.tipOffsets);
      g.tipNodes = grouped("shrike::blade_monitor.tip_nodes", tipNodes, g.tipOffsets);
      std::vector<double> w;
      for (const auto& l : tipWeights) w.insert(w.end(), l.begin(), l.end());
      g.tipWeights = ScalarView("shrike::blade_monitor.tip_weights", w.size());
      Kokkos::deep_copy(g.tipWeights, Kokkos::View<double*, HostSpace, Kokkos::MemoryUnmanaged>(
                                          w.data(), w.size()));
      groups_.push_back(g);
    }
  }

  void addSums(const Model& model, LocalSums& s) const override {
    const auto& N = model.nodes;
    RigidPose pose;
    if (hub_ >= 0) pose = rigidPose(bodies_->bodies()[size_t(hub_)], model.t.time);
    double R[3][3], c[3], c0[3];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) R[i][j] = pose.R[size_t(i)][size_t(j)];
      c[i] = pose.c[size_t(i)], c0[i] = pose.c0[size_t(i)];
    }
    auto x = N.x;
    auto x0 = N.x0;
    auto f = N.f;
    char col[96];
    for (int b = 0; b < blades_; ++b) {
      const BladeRef& B = ref_[size_t(b)];
      // The blade's reference directions: axial, tangential, radial.
      const double e[3][3] = {
          {axis_[0], axis_[1], axis_[2]}, {B.et[0], B.et[1], B.et[2]}, {B.er[0], B.er[1], B.er[2]}};
      const std::string pre = columnPrefix(b);
      // theory.md eq. (77): u = R^T (x - c) - (X - c0), the displacement in the hub's frame,
      // averaged over the tip nodes through their live elements: each element adds its tip
      // nodes with the weight 1 / (the node's elements), so an intact tip is the plain mean
      // and nodes freed by erosion drop out.
      ExactSums<4> tipSum;
      for (const auto& grp : groups_) {
        const int lo = grp.tipOffsets[size_t(b)], hi = grp.tipOffsets[size_t(b) + 1];
        if (hi == lo) continue;
        auto st = model.elements[grp.block].status;
        auto tel = grp.tipElements;
        auto tnd = grp.tipNodes;
        auto tw = grp.tipWeights;
        ExactSums<4> part;
        Kokkos::parallel_reduce(
            "shrike::blade_monitor_tip", RangePolicy(lo, hi),
            KOKKOS_LAMBDA(int j, ExactSums<4>& q) {
              if (st(tel(j)) != 0) return;
              const int i = tnd(j);
              double u[3];
              for (int a = 0; a < 3; ++a) {
                u[a] = -(x0(i, a) - c0[a]);
                for (int d = 0; d < 3; ++d) u[a] += R[d][a] * (x(i, d) - c[d]);
              }
              for (int k = 0; k < 3; ++k)
                q[k] += tw(j) * (u[0] * e[k][0] + u[1] * e[k][1] + u[2] * e[k][2]);
              q[3] += tw(j);
            },
            ExactReducer<ExactSums<4>>(part));
        tipSum += part;
      }
      s.ratio(pre + "tip_axial", tipSum[0], tipSum[3]);
      s.ratio(pre + "tip_tangential", tipSum[1], tipSum[3]);
      s.ratio(pre + "tip_radial", tipSum[2], tipSum[3]);
      if (hasRoot_) {
        // theory.md eq. (78): F = sum f_i, M = sum (x_i - x_c) x f_i over the root nodes, x_c the
        // root centroid on the hub's motion; components along the blade's turned directions.
        double xc[3], g[3][3];
        for (int a = 0; a < 3; ++a) {
          xc[a] = c[a];
          for (int d = 0; d < 3; ++d) xc[a] += R[a][d] * (B.rootCentroid[size_t(d)] - c0[d]);
        }
        for (int k = 0; k < 3; ++k)
          for (int a = 0; a < 3; ++a)
            g[k][a] = R[a][0] * e[k][0] + R[a][1] * e[k][1] + R[a][2] * e[k][2];
        ExactSums<6> rootSum;
        auto rootNodes = rootNodes_;
        Kokkos::parallel_reduce(
            "shrike::blade_monitor_root",
            RangePolicy(rootOffsets_[size_t(b)], rootOffsets_[size_t(b) + 1]),
            KOKKOS_LAMBDA(int j, ExactSums<6>& q) {
              const int i = rootNodes(j);
              const double r[3] = {x(i, 0) - xc[0], x(i, 1) - xc[1], x(i, 2) - xc[2]};
              const double m[3] = {r[1] * f(i, 2) - r[2] * f(i, 1), r[2] * f(i, 0) - r[0] * f(i, 2),
                                   r[0] * f(i, 1) - r[1] * f(i, 0)};
              for (int k = 0; k < 3; ++k) {
                q[k] += f(i, 0) * g[k][0] + f(i, 1) * g[k][1] + f(i, 2) * g[k][2];
                q[3 + k] += m[0] * g[k][0] + m[1] * g[k][1] + m[2] * g[k][2];
              }
            },
            ExactReducer<ExactSums<6>>(rootSum));
        const char* dir[3] = {"axial", "tangential", "radial"};
        for (int k = 0; k < 3; ++k) {
          std::snprintf(col, sizeof col, "root_force_%s", dir[k]);
          s.column(pre + col, rootSum[k]);
        }
        for (int k = 0; k < 3; ++k) {
          std::snprintf(col, sizeof col, "root_moment_%s", dir[k]);
          s.column(pre + col, rootSum[3 + k]);
        }
      }
      // Material state over the blade's elements on this rank: largest plastic strain and
      // damage of any point (eroded elements included), the eroded elements' mass.
      double epMax = 0, dMax = 0;
      ExactSum eroded;
      for (const auto& grp : groups_) {
        const ElementBlockData& E = model.elements[grp.block];
        const int lo = grp.offsets[size_t(b)], hi = grp.offsets[size_t(b) + 1];
        if (hi == lo) continue;
        auto els = grp.elements;
        const auto& epsp = E.epsp;
        const auto& damage = E.damage;
        auto mass = E.mass;
        auto st = E.status;
        const int ppe = E.pointsPerElement();
        const double ep = largest("shrike::blade_monitor_plastic_strain", epsp, els, lo, hi, ppe);
        const double dm = largest("shrike::blade_monitor_damage", damage, els, lo, hi, ppe);
        ExactSum em;
        Kokkos::parallel_reduce(
            "shrike::blade_monitor_eroded_mass", RangePolicy(lo, hi),
            KOKKOS_LAMBDA(int j, ExactSum& u) {
              if (st(els(j)) != 0) u += mass(els(j));
            },
            ExactReducer<ExactSum>(em));
        epMax = std::max(epMax, ep), dMax = std::max(dMax, dm), eroded += em;
      }
      s.maximum(pre + "max_plastic_strain", epMax);
      s.maximum(pre + "max_damage", dMax);
      s.column(pre + "eroded_mass", eroded);
    }
  }

 private:
  struct Item {
    int blade = -1;
    bool tip = false, root = false;
    int elements = 0;  // of the part at the node
  };
  struct ElementGroup {
    size_t block = 0;
    IntView elements;          // the block's elements of blade b at offsets[b] ... offsets[b+1]
    std::vector<int> offsets;  // blades + 1
    // (element, tip node, weight) entries of blade b at tipOffsets[b] ... tipOffsets[b+1].
    IntView tipElements, tipNodes;
    ScalarView tipWeights;
    std::vector<int> tipOffsets;
  };
  // Lists of items per blade in one view, with the offsets of each blade's range.
  static IntView grouped(const std::string& label, const std::vector<std::vector<int>>& lists,
                         std::vector<int>& offsets) {
    offsets.assign(1, 0);
    for (const auto& l : lists) offsets.push_back(offsets.back() + int(l.size()));
    IntView v(label, size_t(offsets.back()));
    auto h = Kokkos::create_mirror_view(v);
    int k = 0;
    for (const auto& l : lists)
      for (const int i : l) h(k++) = i;
    Kokkos::deep_copy(v, h);
    return v;
  }
  std::string columnPrefix(int b) const {
    char pre[64];
    std::snprintf(pre, sizeof pre, "_%0*d_", blades_ >= 100 ? 3 : 2, b + 1);
    return name_ + pre;
  }
  // A fixed direction normal to the axis: where blade angles are counted from.
  V3 perpendicular() const {
    const V3 t = std::fabs(axis_[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
    return unit(
        sub(t, {dot(t, axis_) * axis_[0], dot(t, axis_) * axis_[1], dot(t, axis_) * axis_[2]}));
  }

  Params p_;
  std::string name_, part_;
  double band_;
  const RigidBodies* bodies_ = nullptr;
  int hub_ = -1, blades_ = 0;
  bool hasRoot_ = false;
  V3 axis_{1, 0, 0};
  std::vector<BladeRef> ref_;
  std::unordered_map<GlobalId, Item> items_;  // mesh node id -> its blade and role
  IntView rootNodes_;
  std::vector<int> rootOffsets_;
  std::vector<ElementGroup> groups_;
};

}  // namespace

SHRIKE_REGISTER(Monitor, BladeMonitor, "Blades",
                "Per-blade time history of a bladed rotor (theory.md §7.1): for each connected "
                "piece of a part, the tip deflection relative to the hub (axial, tangential, "
                "radial; mm), the force (kN) and moment (kN mm) its root passes to the hub, its "
                "largest plastic strain and damage, its eroded mass (kg). Columns "
                "<name>_<blade>_tip_axial, ..., _root_force_radial, _root_moment_radial, "
                "_max_plastic_strain, _max_damage, _eroded_mass.")

}  // namespace shrike

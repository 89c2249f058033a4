#include "modules/fem/FeParts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/Error.hpp"
#include "core/InitialState.hpp"
#include "core/Preload.hpp"
#include "core/meshgen/Generators.hpp"
#include "modules/fem/Hex8.hpp"
#include "modules/fem/RigidBody.hpp"
#include "modules/materials/Material.hpp"

namespace shrike {

namespace {
std::string formatNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
}  // namespace

FeNodeMap& feNodeMap(Model& model) {
  return model.service<FeNodeMap>([] { return std::make_shared<FeNodeMap>(); });
}

int addFeBlock(Model& model, const MeshData& mesh, int blockIndex, const std::string& name,
               const FeBlockOptions& o, const Params& where) {
  const MeshBlock& mb = mesh.blocks[size_t(blockIndex)];
  FeNodeMap& map = feNodeMap(model);
  const Material& mat = materials(model)[o.material];
  const int npe = nodesPerElement(mb.type);
  const int ne = mb.numElements();
  // A generated block is numbered after every node and element id in use: those of the parts
  // built so far and those of the model's mesh, whose blocks may be built later (a generated
  // part listed before the mesh parts must not share their ids, hence nodes).
  long long meshNodes = 0, meshElements = 0;
  if (o.shiftIds && &mesh != &model.mesh) {
    for (const auto id : model.mesh.nodeIds) meshNodes = std::max(meshNodes, (long long)id);
    for (const auto& b : model.mesh.blocks) {
      for (const auto id : b.elementIds) meshElements = std::max(meshElements, (long long)id);
      if (b.elementIds.empty()) meshElements += b.numElements();
    }
  }
  const long long nodeShift = o.shiftIds ? std::max(map.maxNodeId, meshNodes) : 0;
  const long long elemShift = o.shiftIds ? std::max(map.maxElementId, meshElements) : 0;

  // Nodes: new ones appended, known ones (same id) shared.
  NodeData& N = model.nodes;
  std::vector<int> local(size_t(mesh.numNodes()), -1);
  std::vector<int> fresh;
  for (int k = 0; k < ne * npe; ++k) {
    const int nd = mb.connectivity[size_t(k)];
    if (local[size_t(nd)] >= 0) continue;
    const long long id = mesh.nodeIds[size_t(nd)] + nodeShift;
    auto it = map.index.find(id);
    if (it != map.index.end()) {
      local[size_t(nd)] = it->second;
    } else {
      local[size_t(nd)] = N.count + int(fresh.size());
      map.index.emplace(id, local[size_t(nd)]);
      fresh.push_back(nd);
    }
  }
  const int first = N.count;
  N.resize(first + int(fresh.size()));
  N.count = first + int(fresh.size());
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), N.v);
  auto hm = Kokkos::create_mirror_view_and_copy(HostSpace(), N.m);
  auto hg = Kokkos::create_mirror_view_and_copy(HostSpace(), N.gid);
  auto hc = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
  auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), N.body);
  auto hp = Kokkos::create_mirror_view_and_copy(HostSpace(), N.part);
  auto hs = Kokkos::create_mirror_view_and_copy(HostSpace(), N.sets);
  auto hw = Kokkos::create_mirror_view_and_copy(HostSpace(), N.w);
  auto hI = Kokkos::create_mirror_view_and_copy(HostSpace(), N.Im);
  for (size_t k = 0; k < fresh.size(); ++k) {
    const int i = first + int(k), nd = fresh[k];
    const double X[3] = {mesh.x[size_t(nd)], mesh.y[size_t(nd)], mesh.z[size_t(nd)]};
    for (int d = 0; d < 3; ++d) hx(i, d) = X[d];
    // v = v0 + omega x (X - c): initial translation and rotation.
    const double r[3] = {X[0] - o.center[0], X[1] - o.center[1], X[2] - o.center[2]};
    const double w[3] = {o.omega[0], o.omega[1], o.omega[2]};
    hv(i, 0) = o.velocity[0] + w[1] * r[2] - w[2] * r[1];
    hv(i, 1) = o.velocity[1] + w[2] * r[0] - w[0] * r[2];
    hv(i, 2) = o.velocity[2] + w[0] * r[1] - w[1] * r[0];
    if (o.field && o.field->active()) {
      const auto vf = o.field->at({X[0], X[1], X[2]}, &mesh == &model.mesh ? nd : -1);
      for (int d = 0; d < 3; ++d) hv(i, d) += vf[size_t(d)];
    }
    hm(i) = 0;
    hI(i) = 0;
    // Shells: the nodes turn with the body, and with the field's spin (its rotation, or the
    // antisymmetric part of its gradient).
    const auto spin = o.field ? o.field->spin() : std::array<double, 3>{0, 0, 0};
    for (int d = 0; d < 3; ++d) hw(i, d) = o.omega[size_t(d)] + spin[size_t(d)];
    hg(i) = mesh.nodeIds[size_t(nd)] + nodeShift;
    map.maxNodeId = std::max(map.maxNodeId, (long long)hg(i));
    hc(i) = 1;
    hb(i) = o.body;
    hp(i) = o.part;
    hs(i) = 0;
  }
  // Node sets: the part, and every mesh node set touching this block.
  {
    std::vector<char> inBlock(size_t(mesh.numNodes()), 0);
    for (int k = 0; k < ne * npe; ++k) inBlock[size_t(mb.connectivity[size_t(k)])] = 1;
    const std::uint32_t partBit = 1u << model.addNodeSet(model.partNames[size_t(o.part)]);
    for (int nd = 0; nd < mesh.numNodes(); ++nd)
      if (inBlock[size_t(nd)]) hs(local[size_t(nd)]) |= partBit;
    for (const auto& ns : mesh.nodeSets) {
      bool any = false;
      for (int nd : ns.nodes) any = any || inBlock[size_t(nd)];
      if (!any) continue;
      const std::uint32_t bit = 1u << model.addNodeSet(ns.name);
      for (int nd : ns.nodes)
        if (inBlock[size_t(nd)]) hs(local[size_t(nd)]) |= bit;
    }
  }

  // Elements, their volume and mass lumped equally to the nodes (theory.md eq. (30)).
  ElementBlockData E;
  E.name = name;
  E.meshBlock = &mesh == &model.mesh ? blockIndex : -1;  // -1: a generated block
  E.type = mb.type;
  E.material = o.material;
  E.part = o.part;
  E.body = o.body;
  E.hourglass = o.hourglass;
  E.hourglassType = o.hourglassType;
  E.thickness = o.thickness;
  E.layers = o.layers;
  E.failedLayers = o.failedLayers;
  E.erosionStepRatio = o.erosionStepRatio;
  E.erosionJacobian = o.erosionJacobian;
  const int points = mb.type == ElementType::Shell4 ? std::max(1, o.layers) : 1;
  E.allocate(ne, npe, points);
  auto hconn = Kokkos::create_mirror_view(E.connectivity);
  auto hgid = Kokkos::create_mirror_view(E.gid);
  auto hmass = Kokkos::create_mirror_view(E.mass);
  auto hvol = Kokkos::create_mirror_view(E.volume);
  const double rho0 = mat.density();
  E.density = rho0;
  for (int e = 0; e < ne; ++e) {
    double x[8], y[8], z[8];
    for (int a = 0; a < npe; ++a) {
      const int nd = mb.connectivity[size_t(e * npe + a)];
      hconn(e, a) = local[size_t(nd)];
      x[a] = mesh.x[size_t(nd)], y[a] = mesh.y[size_t(nd)], z[a] = mesh.z[size_t(nd)];
    }
    hgid(e) = (mb.elementIds.empty() ? e + 1 : mb.elementIds[size_t(e)]) + elemShift;
    map.maxElementId = std::max(map.maxElementId, (long long)hgid(e));
    double vol = 0;
    if (mb.type == ElementType::Hex8) {
      double bx[8], by[8], bz[8];
      vol = hex8::volumeGradient(x, y, z, bx, by, bz);
      if (!(vol > 0))
        where.fail("element " + std::to_string(hgid(e)) + " of block '" + mb.name +
                   "' has a non-positive volume (" + std::to_string(vol) +
                   "): inverted or degenerate; check its node order");
    } else {  // shell: area of the two triangles
      auto area = [&](int a, int b, int c) {
        const double p[3] = {x[b] - x[a], y[b] - y[a], z[b] - z[a]};
        const double q[3] = {x[c] - x[a], y[c] - y[a], z[c] - z[a]};
        const double n[3] = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2],
                             p[0] * q[1] - p[1] * q[0]};
        return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      };
      vol = (area(0, 1, 2) + area(0, 2, 3)) * o.thickness;
      if (!(vol > 0))
        where.fail("shell element " + std::to_string(hgid(e)) + " of block '" + mb.name +
                   "' has zero area");
    }
    hvol(e) = vol;
    hmass(e) = rho0 * vol;
    for (int a = 0; a < npe; ++a) hm(hconn(e, a)) += hmass(e) / npe;
    // Deformable shells: the lumped rotational inertia m_a (t^2 + A) / 8 (theory.md eq. (44)).
    if (mb.type == ElementType::Shell4 && o.body < 0) {
      const double A = vol / o.thickness;
      for (int a = 0; a < npe; ++a)
        hI(hconn(e, a)) += hmass(e) / npe * (o.thickness * o.thickness + A) / 8;
    }
  }
  // Exterior faces (theory.md §5.1).
  {
    std::vector<std::array<int, 4>> faces;
    std::vector<double> fvol;
    if (mb.type == ElementType::Shell4) {
      for (int e = 0; e < ne; ++e) {
        faces.push_back({hconn(e, 0), hconn(e, 1), hconn(e, 2), hconn(e, 3)});
        fvol.push_back(hvol(e));
        E.allFaces.push_back(faces.back());
        E.allFaceElements.push_back({(long long)hgid(e), -1});
        E.allFaceVolumes.push_back({hvol(e), 0.0});
      }
    } else {
      constexpr int side[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6},
                                  {3, 0, 4, 7}, {0, 3, 2, 1}, {4, 5, 6, 7}};
      struct Hash {
        size_t operator()(const std::array<int, 4>& k) const {
          size_t h = 1469598103934665603ull;
          for (int v : k) h = (h ^ size_t(v)) * 1099511628211ull;
          return h;
        }
      };
      std::unordered_map<std::array<int, 4>, int, Hash> uses;
      auto key = [&](int e, int s) {
        std::array<int, 4> k{hconn(e, side[s][0]), hconn(e, side[s][1]), hconn(e, side[s][2]),
                             hconn(e, side[s][3])};
        std::sort(k.begin(), k.end());
        return k;
      };
      for (int e = 0; e < ne; ++e)
        for (int s = 0; s < 6; ++s) ++uses[key(e, s)];
      // Every face once (the eroding surface, theory.md §5.5): outward for the first element
      // that has it, with the second one.
      std::unordered_map<std::array<int, 4>, int, Hash> index;
      for (int e = 0; e < ne; ++e)
        for (int s = 0; s < 6; ++s) {
          const auto [it, isNew] = index.emplace(key(e, s), int(E.allFaces.size()));
          if (isNew) {
            E.allFaces.push_back({hconn(e, side[s][0]), hconn(e, side[s][1]), hconn(e, side[s][2]),
                                  hconn(e, side[s][3])});
            E.allFaceElements.push_back({(long long)hgid(e), -1});
            E.allFaceVolumes.push_back({hvol(e), 0.0});
          } else {
            E.allFaceElements[size_t(it->second)][1] = (long long)hgid(e);
            E.allFaceVolumes[size_t(it->second)][1] = hvol(e);
          }
        }
      for (int e = 0; e < ne; ++e)
        for (int s = 0; s < 6; ++s)
          if (uses[key(e, s)] == 1) {
            faces.push_back({hconn(e, side[s][0]), hconn(e, side[s][1]), hconn(e, side[s][2]),
                             hconn(e, side[s][3])});
            fvol.push_back(hvol(e));
          }
    }
    E.faces = Int2DView(name + ".faces", faces.size(), 4);
    E.faceVolume = ScalarView(name + ".face_volume", faces.size());
    auto hf = Kokkos::create_mirror_view(E.faces);
    auto hfv = Kokkos::create_mirror_view(E.faceVolume);
    for (size_t f = 0; f < faces.size(); ++f) {
      for (int a = 0; a < 4; ++a) hf(f, a) = faces[f][size_t(a)];
      hfv(f) = fvol[f];
    }
    Kokkos::deep_copy(E.faces, hf), Kokkos::deep_copy(E.faceVolume, hfv);
  }
  Kokkos::deep_copy(E.connectivity, hconn), Kokkos::deep_copy(E.gid, hgid);
  Kokkos::deep_copy(E.mass, hmass), Kokkos::deep_copy(E.volume, hvol);
  Kokkos::deep_copy(E.pointMaterial, o.material);
  Kokkos::deep_copy(E.rho, rho0);
  Kokkos::deep_copy(E.e, mat.eos().initialEnergy());
  Kokkos::deep_copy(E.temperature, mat.initialTemperature());  // theory.md eq. (26b)
  // 'Initial State Fields': each element's energy and plastic strain (all its layers).
  const InitialStateFields state(where, model, E.meshBlock, o.body >= 0);
  if (state.active()) {
    auto he = Kokkos::create_mirror_view_and_copy(HostSpace(), E.e);
    auto hep = Kokkos::create_mirror_view_and_copy(HostSpace(), E.epsp);
    const int pts = E.pointsPerElement();
    for (int e = 0; e < ne; ++e)
      for (int q = e * pts; q < (e + 1) * pts; ++q) {
        if (state.hasEnergy()) he(q) = state.energy(e);
        if (state.hasPlasticStrain()) hep(q) = state.plasticStrain(e);
      }
    Kokkos::deep_copy(E.e, he), Kokkos::deep_copy(E.epsp, hep);
  }
  Kokkos::deep_copy(N.x, hx), Kokkos::deep_copy(N.v, hv), Kokkos::deep_copy(N.m, hm);
  Kokkos::deep_copy(N.gid, hg), Kokkos::deep_copy(N.counted, hc), Kokkos::deep_copy(N.body, hb);
  Kokkos::deep_copy(N.part, hp), Kokkos::deep_copy(N.sets, hs);
  Kokkos::deep_copy(N.w, hw), Kokkos::deep_copy(N.Im, hI);
  Kokkos::deep_copy(N.ws, N.w);
  Kokkos::deep_copy(N.x0, N.x);
  Kokkos::deep_copy(N.vs, N.v);
  model.elements.push_back(E);
  return int(model.elements.size()) - 1;
}

namespace {
std::array<double, 3> unit(const Params& p, const std::string& name) {
  auto a = p.vec3(name);
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  if (!(n > 0)) p.fail("'" + name + "' must be a non-zero vector");
  return {a[0] / n, a[1] / n, a[2] / n};
}
}  // namespace

Spec rigidBodySpec() {
  Spec s("Motion of a part whose material is Rigid.");
  s.string("Motion", "Prescribed",
           "'Prescribed': translation and rotation about an axis as given here; 'Free': 6 "
           "degrees of freedom driven by the forces on the body (mass and inertia from the "
           "elements), starting from the part's initial velocity and angular velocity")
      .oneOf({"Prescribed", "Free"});
  s.vec3("Velocity", {0, 0, 0}, "mm/ms", "Prescribed: translation velocity");
  s.real("RPM", 0, "1/min",
         "Prescribed: rotation rate about 'Axis' (right-handed), in revolutions per minute of "
         "60,000 ms (for models in ms)");
  s.real("Angular Velocity", 0, "rad/ms",
         "Prescribed: the rotation rate about 'Axis' in radians per the model's time unit, "
         "instead of 'RPM' (whatever the time unit; LS-DYNA decks give it so)");
  s.vec3("Axis", {1, 0, 0}, "", "Prescribed: rotation axis direction");
  s.vec3("Center", {0, 0, 0}, "mm", "Prescribed: a point of the rotation axis at t = 0");
  s.real("Ramp Time", 0, "ms", "Prescribed: the rotation rate grows linearly from 0 over this time")
      .nonNegative();
  s.strings("Constrained Translations", {},
            "Free: the global directions ('X', 'Y', 'Z') in which the centre of mass does not "
            "move (LS-DYNA *MAT_RIGID CON1); a reaction cancels the force along them");
  s.strings("Constrained Rotations", {},
            "Free: the global axes ('X', 'Y', 'Z') about which the body does not turn (LS-DYNA "
            "*MAT_RIGID CON2); a reaction moment about them keeps those components of its "
            "angular velocity 0 (theory.md eq. (48b))");
  return s;
}

void addTieSpec(Spec& s) {
  s.string("Tied Node Set", "",
           "a node set of this part whose nodes move with the rigid part 'Tied To' (e.g. the "
           "blade roots on the hub: shrike-mesh's fan node set <name>_blades_root)");
  s.string("Tied To", "",
           "the rigid part (prescribed motion, listed before this part in 'Parts') that "
           "carries the 'Tied Node Set'");
}

// 'Tied Node Set' / 'Tied To': the set's nodes join the rigid body of the named part, which
// then moves them (exactly on its rigid motion) and takes the forces on them into its
// resultant and its drive work. Done before the decomposition, so that every rank holds them
// as rigid-body nodes.
void tieNodeSet(Model& model, const Params& p, bool rigid) {
  const std::string set = p.string("Tied Node Set"), to = p.string("Tied To");
  if (set.empty() != to.empty())
    p.fail(std::string("give both 'Tied Node Set' and 'Tied To', or neither ('") +
           (set.empty() ? "Tied To" : "Tied Node Set") + "' is given alone)");
  if (set.empty()) return;
  if (rigid) p.fail("'Tied Node Set' is for a deformable part; this part is rigid");
  const auto& bodies = rigidBodies(model).bodies();
  int body = -1;
  std::vector<std::string> names;
  for (size_t b = 0; b < bodies.size(); ++b) {
    names.push_back(bodies[b].name);
    if (bodies[b].name == to) body = int(b);
  }
  if (body < 0)
    p.fail("'Tied To' = '" + to + "' is not a rigid part built before this one" +
           (names.empty() ? std::string(" (there is none)")
                          : ". Rigid parts so far: " + joinQuoted(names)));
  if (!bodies[size_t(body)].prescribed)
    p.fail("'Tied To' = '" + to +
           "' has Motion = 'Free': nodes can only be tied to a "
           "prescribed motion (a free body's mass and inertia would not include them)");
  // A part relaxed by the pre-load (theory.md §4.5) starts at the full speed of its rotor: the
  // rigid part it is tied to must turn at the pre-load's rotation from t = 0.
  // The pre-load's own reading of its rotation (omega, unit axis; InputError for a missing RPM).
  const PreloadOptions pre = PreloadOptions::read(model.input, model.inputFile, "");
  if (std::find(pre.parts.begin(), pre.parts.end(), p.name()) != pre.parts.end()) {
    const RigidBodyState& b = bodies[size_t(body)];
    bool same = std::fabs(b.omega - pre.omega) <= 1e-9 * pre.omega && b.ramp == 0;
    double dc[3], along = 0, off = 0;
    for (int d = 0; d < 3; ++d) {
      same = same && std::fabs(b.axis[d] - pre.axis[d]) <= 1e-9;
      dc[d] = b.center[d] - pre.center[d];
      along += dc[d] * pre.axis[d];
    }
    // The two axes are the same line when the centres differ only along it.
    for (int d = 0; d < 3; ++d)
      off += (dc[d] - along * pre.axis[d]) * (dc[d] - along * pre.axis[d]);
    same = same && std::sqrt(off) <= 1e-9 * (1 + std::fabs(along));
    if (!same)
      p.fail("this part is relaxed by 'Preload' (RPM " +
             formatNumber(pre.omega * 60000 / (2 * M_PI)) + "), so 'Tied To' = '" + to +
             "' must rotate at the same RPM about the same axis from t = 0 ('Ramp Time' = 0): "
             "its rigid body turns at " +
             formatNumber(b.omega * 60000 / (2 * M_PI)) + " rpm about (" + formatNumber(b.axis[0]) +
             ", " + formatNumber(b.axis[1]) + ", " + formatNumber(b.axis[2]) +
             ") with 'Ramp Time' " + formatNumber(b.ramp) + " ms");
  }
  const int bit = model.nodeSetBit(set);
  if (bit < 0)
    p.fail(
        "'Tied Node Set' = '" + set + "' is not a node set of the model" +
        (model.nodeSets.empty() ? std::string("") : ". Node sets: " + joinQuoted(model.nodeSets)));
  auto& N = model.nodes;
  auto sets = Kokkos::create_mirror_view_and_copy(HostSpace(), N.sets);
  auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), N.body);
  auto hp = Kokkos::create_mirror_view_and_copy(HostSpace(), N.part);
  const int part = model.partId(p.name());
  int tied = 0;
  for (int i = 0; i < N.count; ++i) {
    if (!(sets(i) & (1u << bit)) || hp(i) != part) continue;
    hb(i) = body;
    ++tied;
  }
  if (tied == 0) p.fail("'Tied Node Set' = '" + set + "' holds no node of this part");
  Kokkos::deep_copy(N.body, hb);
}

void addInitialMotionSpec(Spec& s) {
  addInitialVelocityFieldSpec(s);
  s.vec3("Initial Velocity", {0, 0, 0}, "mm/ms", "initial velocity of every node");
  s.vec3("Initial Angular Velocity", {0, 0, 0}, "rad/ms",
         "initial rotation: v = v0 + omega x (x - Rotation Center)");
  s.vec3("Rotation Center", {0, 0, 0}, "mm", "centre of the initial rotation");
  s.sublist("Rigid Body", rigidBodySpec());
}

void addHourglassSpec(Spec& s, const std::string& viscous, const std::string& stiffness) {
  s.string("Hourglass Type", "Viscous",
           "'Viscous': " + viscous + " (LS-DYNA IHQ = 1); 'Stiffness': " + stiffness +
               " (LS-DYNA IHQ = 4), elastic forces from the accumulated hourglass deformation, "
               "whose work is given back")
      .oneOf({"Viscous", "Stiffness"});
  s.real("Hourglass Coefficient", 0.1, "",
         "hourglass coefficient Q_h of the 'Hourglass Type' (LS-DYNA QM): 0 to 0.5 for "
         "'Viscous', above 0 and at most 0.15 for 'Stiffness' (typically 0.03-0.1)")
      .nonNegative()
      .max(0.5);
}

FeBlockOptions feBlockOptions(Model& model, const Params& p) {
  FeBlockOptions o;
  o.material = materials(model).id(p.string("Material"), p);
  o.part = model.partId(p.name());
  o.hourglass = p.real("Hourglass Coefficient");
  o.hourglassType =
      p.string("Hourglass Type") == "Stiffness" ? HourglassType::Stiffness : HourglassType::Viscous;
  if (o.hourglassType == HourglassType::Stiffness &&
      !(o.hourglass > 0 && o.hourglass <= kStiffnessHourglassMax)) {
    std::ostringstream m;
    m << "parameter 'Hourglass Coefficient' = " << o.hourglass
      << " is out of range for Hourglass Type = 'Stiffness': allowed (0, " << kStiffnessHourglassMax
      << "] (a stiffer hourglass would set the time step; theory.md eq. (65))";
    p.fail(m.str());
  }
  o.velocity = p.vec3("Initial Velocity");
  o.omega = p.vec3("Initial Angular Velocity");
  o.center = p.vec3("Rotation Center");
  o.field = std::make_shared<const InitialVelocityField>(p, model, p.string("Generate") == "None");
  return o;
}

void beginRigidPart(Model& model, const Params& p, const Material& mat, FeBlockOptions& o) {
  const bool rigid = mat.rigid();
  if (!rigid && p.hasSublist("Rigid Body")) {
    const Params r = p.sublist("Rigid Body");
    for (const char* k : {"Motion", "Velocity", "RPM", "Angular Velocity", "Axis", "Center",
                          "Ramp Time", "Constrained Translations", "Constrained Rotations"})
      if (r.given(k))
        r.fail(std::string("'") + k + "' is given but the part's material '" + mat.name() +
               "' is not Rigid: only rigid parts have a rigid-body motion");
  }
  RigidBodyState body;
  if (rigid && o.field && o.field->active())
    p.sublist("Initial Velocity Field")
        .fail(
            "a rigid part moves as one body: give its motion by 'Initial Velocity' and "
            "'Initial Angular Velocity' (or its 'Rigid Body' list), not by a field");
  if (rigid) {
    const Params r = p.sublist("Rigid Body");
    body.name = p.name();
    body.prescribed = r.string("Motion") == "Prescribed";
    body.velocity = r.vec3("Velocity");
    body.axis = unit(r, "Axis");
    body.center = r.vec3("Center");
    if (r.given("RPM") && r.given("Angular Velocity"))
      r.fail("give the rotation rate once: 'RPM' or 'Angular Velocity', not both");
    body.omega = r.given("Angular Velocity") ? r.real("Angular Velocity")
                                             : r.real("RPM") * 2 * M_PI / 60000.0;  // rad/ms
    body.ramp = r.real("Ramp Time");
    // Held directions of a free body: 'X', 'Y', 'Z', each once.
    for (const char* k : {"Constrained Translations", "Constrained Rotations"}) {
      auto& held =
          std::string(k) == "Constrained Translations" ? body.fixedTranslation : body.fixedRotation;
      for (const std::string& a : r.strings(k)) {
        const int d = a == "X" ? 0 : a == "Y" ? 1 : a == "Z" ? 2 : -1;
        if (d < 0)
          r.fail(std::string("'") + k + "' holds '" + a + "': the global axes are 'X', 'Y', 'Z'");
        if (held[size_t(d)]) r.fail(std::string("'") + k + "' names '" + a + "' twice");
        held[size_t(d)] = true;
      }
      if (body.prescribed && !r.strings(k).empty())
        r.fail(std::string("'") + k +
               "' is for Motion = 'Free': a prescribed body's motion is given whole");
    }
    o.body = rigidBodies(model).add(body);
    if (body.prescribed) {
      // The nodes start with the prescribed motion (zero rate at t = 0 with a ramp).
      o.velocity = body.velocity;
      const double w = body.ramp > 0 ? 0.0 : body.omega;
      o.omega = {w * body.axis[0], w * body.axis[1], w * body.axis[2]};
      o.center = body.center;
    }
  }
}

void finishRigidPart(Model& model, const Params& p, FeBlockOptions& o) {
  RigidBodies& rb = rigidBodies(model);
  rb.computeMassProperties(model, o.body);
  RigidBodyState& b = rb.body(o.body);
  if (!b.prescribed) {
    // v_c = v0 + omega x (c - Rotation Center), L = I omega.
    const auto& w = o.omega;
    const std::array<double, 3> r{b.com0[0] - o.center[0], b.com0[1] - o.center[1],
                                  b.com0[2] - o.center[2]};
    b.vcom = {o.velocity[0] + w[1] * r[2] - w[2] * r[1], o.velocity[1] + w[2] * r[0] - w[0] * r[2],
              o.velocity[2] + w[0] * r[1] - w[1] * r[0]};
    for (int i = 0; i < 3; ++i) {
      b.L[size_t(i)] = 0;
      for (int j = 0; j < 3; ++j) b.L[size_t(i)] += b.inertia0[size_t(i)][size_t(j)] * w[size_t(j)];
    }
    for (int d = 0; d < 3; ++d) b.momentum[size_t(d)] = b.mass * b.vcom[size_t(d)];
    b.kinetic =
        0.5 * b.mass * (b.vcom[0] * b.vcom[0] + b.vcom[1] * b.vcom[1] + b.vcom[2] * b.vcom[2]) +
        0.5 * (w[0] * b.L[0] + w[1] * b.L[1] + w[2] * b.L[2]);
    // A held direction must start at rest.
    const char* axis[3] = {"X", "Y", "Z"};
    for (int d = 0; d < 3; ++d) {
      if (b.fixedTranslation[size_t(d)] && b.vcom[size_t(d)] != 0)
        p.fail("the centre of mass starts with the velocity " + std::to_string(b.vcom[size_t(d)]) +
               " mm/ms along " + axis[d] +
               " (from 'Initial Velocity' and 'Initial Angular "
               "Velocity'), but 'Rigid Body'/'Constrained Translations' holds " +
               axis[d]);
      if (b.fixedRotation[size_t(d)] && w[size_t(d)] != 0)
        p.fail("'Initial Angular Velocity' turns the body about " + std::string(axis[d]) +
               ", but 'Rigid Body'/'Constrained Rotations' holds " + axis[d]);
    }
  }
}

}  // namespace shrike

#include "modules/contact/ContactCommon.hpp"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <utility>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "core/Error.hpp"
#include "core/io/Checkpoint.hpp"
#include "modules/materials/Material.hpp"

namespace shrike::contact {

int partIndex(const Model& model, const std::string& n, const Params& p, const char* param) {
  for (size_t i = 0; i < model.partNames.size(); ++i)
    if (model.partNames[i] == n) return int(i);
  std::string msg =
      std::string("parameter '") + param + "' names '" + n + "', which is not a part.";
  const std::string close = closestMatch(n, model.partNames);
  if (!close.empty()) msg += " Did you mean '" + close + "'?";
  p.fail(msg + " Parts: " + joinQuoted(model.partNames) + ".");
}

std::vector<FaceRef> partFaces(Model& model, const std::vector<int>& parts, const Params& p,
                               const char* param) {
  std::vector<FaceRef> out;
  for (int m : parts) {
    bool found = false;
    for (size_t b = 0; b < model.elements.size(); ++b) {
      const auto& E = model.elements[b];
      if (E.part != m) continue;
      found = true;
      for (int k = 0; k < E.numFaces(); ++k) out.push_back({int(b), k});
    }
    if (!found)
      p.fail(std::string("'") + param + "' names '" + model.partNames[size_t(m)] +
             "', which is not an FE part (it has no elements)");
  }
  return out;
}

namespace {

// The mesh set called `n`, or whose id is the number n; null if none.
template <class Set>
const Set* findSet(const std::vector<Set>& sets, const std::string& n) {
  for (const auto& s : sets)
    if (s.name == n) return &s;
  char* end = nullptr;
  const long v = std::strtol(n.c_str(), &end, 10);
  if (!n.empty() && end && *end == 0)
    for (const auto& s : sets)
      if (s.id == v) return &s;
  return nullptr;
}

template <class Set>
[[noreturn]] void unknownSet(const Model& model, const std::vector<Set>& sets, const std::string& n,
                             const Params& p, const char* param, const std::string& what) {
  std::vector<std::string> names;
  std::string list;
  for (const auto& s : sets) {
    names.push_back(s.name);
    list += (list.empty() ? "'" : ", '") + s.name + "' (id " + std::to_string(s.id) + ")";
  }
  std::string msg = std::string("parameter '") + param + "' names '" + n + "', which is not a " +
                    what + " of the mesh (by name or id)";
  if (model.mesh.numNodes() == 0) msg += " (no mesh was given: set Mesh/File)";
  const std::string close = closestMatch(n, names);
  if (!close.empty()) msg += ". Did you mean '" + close + "'?";
  std::string title = what + "s";
  title[0] = char(std::toupper(title[0]));
  p.fail(msg +
         (sets.empty() ? ". The mesh has no " + what + "s." : ". " + title + ": " + list + "."));
}

// The FE block (index into model.elements) made of mesh block b by a part, or -1: a block of
// the mesh file claimed by a part that made elements of it (not a generated box).
int feBlockOf(const Model& model, int b) {
  const std::string& name = model.mesh.blocks[size_t(b)].name;
  for (size_t k = 0; k < model.elements.size(); ++k) {
    const auto& E = model.elements[k];
    if (E.meshBlock != b || E.name != name) continue;
    for (const auto& [block, part] : model.blockParts)
      if (block == name && part == model.partNames[size_t(E.part)]) return int(k);
  }
  return -1;
}

using Key = std::array<int, 4>;
struct KeyHash {
  size_t operator()(const Key& k) const {
    size_t h = 1469598103934665603ull;
    for (int v : k) h = (h ^ size_t(v)) * 1099511628211ull;
    return h;
  }
};

// Mesh node ids -> this rank's node index (every node of an exterior face is on every rank).
std::unordered_map<long long, int> nodeByGid(const Model& model) {
  auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.gid);
  std::unordered_map<long long, int> m;
  for (int i = 0; i < model.nodes.count; ++i) m.emplace((long long)gid(i), i);
  return m;
}

}  // namespace

std::vector<FaceRef> sideSetFaces(Model& model, const std::vector<std::string>& sets,
                                  const Params& p, const char* param) {
  const MeshData& mesh = model.mesh;
  // Exodus side numbers of a hex8 (1-based) -> its nodes, as the exterior faces (§5.1).
  constexpr int hexSide[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6},
                                 {3, 0, 4, 7}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  std::vector<int> offset(mesh.blocks.size() + 1, 0);
  for (size_t b = 0; b < mesh.blocks.size(); ++b)
    offset[b + 1] = offset[b] + mesh.blocks[b].numElements();
  const auto byGid = nodeByGid(model);
  std::map<int, std::unordered_map<Key, int, KeyHash>> faceOf;  // FE block -> face by its nodes
  auto facesOfBlock = [&](int k) -> const std::unordered_map<Key, int, KeyHash>& {
    auto it = faceOf.find(k);
    if (it != faceOf.end()) return it->second;
    auto& m = faceOf[k];
    auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), model.elements[size_t(k)].faces);
    for (size_t j = 0; j < f.extent(0); ++j) {
      Key key{f(j, 0), f(j, 1), f(j, 2), f(j, 3)};
      std::sort(key.begin(), key.end());
      m.emplace(key, int(j));
    }
    return m;
  };
  std::set<FaceRef> seen;
  for (const auto& n : sets) {
    const SideSetData* ss = findSet(mesh.sideSets, n);
    if (!ss) unknownSet(model, mesh.sideSets, n, p, param, "side set");
    const std::string where = "side set '" + ss->name + "' (id " + std::to_string(ss->id) + ")";
    if (ss->elements.empty()) p.fail(std::string("'") + param + "': " + where + " is empty");
    for (size_t j = 0; j < ss->elements.size(); ++j) {
      const int ge = ss->elements[j], side = ss->sides[j];
      const int b = int(std::upper_bound(offset.begin(), offset.end(), ge) - offset.begin()) - 1;
      const MeshBlock& mb = mesh.blocks[size_t(b)];
      const int e = ge - offset[size_t(b)];
      const std::string elem =
          "element " + std::to_string(mb.elementIds.empty() ? e + 1 : mb.elementIds[size_t(e)]) +
          " side " + std::to_string(side);
      const int k = feBlockOf(model, b);
      if (k < 0)
        p.fail(std::string("'") + param + "': " + where + " holds " + elem + " of block '" +
               mb.name +
               "', which is not the block of an FE part (Solid or Shell): contact surfaces are FE "
               "faces");
      Key mk{};
      if (mb.type == ElementType::Hex8) {
        for (int a = 0; a < 4; ++a)
          mk[size_t(a)] = mb.connectivity[size_t(8 * e + hexSide[side - 1][a])];
      } else if (mb.type == ElementType::Shell4) {
        if (side > 2)
          p.fail(std::string("'") + param + "': " + where + " holds " + elem + " of block '" +
                 mb.name +
                 "', an edge of a shell (sides 3-6): contact surfaces are faces (a shell's side 1 "
                 "or 2, both the same two-sided face)");
        for (int a = 0; a < 4; ++a) mk[size_t(a)] = mb.connectivity[size_t(4 * e + a)];
      }
      Key key;
      bool known = true;
      for (int a = 0; a < 4; ++a) {
        auto it = byGid.find(mesh.nodeIds[size_t(mk[size_t(a)])]);
        known = known && it != byGid.end();
        key[size_t(a)] = known ? it->second : -1;
      }
      std::sort(key.begin(), key.end());
      const auto& faces = facesOfBlock(k);
      auto it = known ? faces.find(key) : faces.end();
      if (it == faces.end())
        p.fail(std::string("'") + param + "': " + where + " holds " + elem + " of block '" +
               mb.name +
               "', which is not an exterior face of the block (a face between two of its "
               "elements): contact surfaces lie on the boundary");
      seen.insert(FaceRef{k, it->second});
    }
  }
  // In the order of the blocks' exterior faces: a side set covering the touched faces then
  // lists them, to every slave, in the order the whole part does.
  return {seen.begin(), seen.end()};
}

std::vector<int> nodeSetNodes(Model& model, const std::vector<std::string>& sets, const Params& p,
                              const char* param) {
  const MeshData& mesh = model.mesh;
  // The nodes of the exterior faces of the FE parts' mesh blocks, by id.
  auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.gid);
  std::unordered_map<long long, int> exterior;
  for (size_t b = 0; b < mesh.blocks.size(); ++b) {
    const int k = feBlockOf(model, int(b));
    if (k < 0) continue;
    auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), model.elements[size_t(k)].faces);
    for (size_t j = 0; j < f.extent(0); ++j)
      for (int a = 0; a < 4; ++a) exterior.emplace((long long)gid(f(j, a)), f(j, a));
  }
  std::set<int> out;
  for (const auto& n : sets) {
    const NodeSetData* ns = findSet(mesh.nodeSets, n);
    if (!ns) unknownSet(model, mesh.nodeSets, n, p, param, "node set");
    const std::string where = "node set '" + ns->name + "' (id " + std::to_string(ns->id) + ")";
    if (ns->nodes.empty()) p.fail(std::string("'") + param + "': " + where + " is empty");
    for (int nd : ns->nodes) {
      auto it = exterior.find(mesh.nodeIds[size_t(nd)]);
      if (it == exterior.end())
        p.fail(std::string("'") + param + "': " + where + " holds node " +
               std::to_string(mesh.nodeIds[size_t(nd)]) +
               ", which is not a node of an exterior face of an FE part's block: slave nodes "
               "lie on the boundary");
      out.insert(it->second);
    }
  }
  return {out.begin(), out.end()};
}

std::vector<FaceRef> masterFaces(Model& model, const Params& p,
                                 const std::vector<int>& masterParts) {
  std::vector<FaceRef> a = partFaces(model, masterParts, p, "Master Parts");
  const std::vector<FaceRef> b =
      sideSetFaces(model, p.strings("Master Side Sets"), p, "Master Side Sets");
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
  return a;
}

FaceSet gatherFaces(Model& model, const std::vector<int>& parts, const Params& p,
                    const char* param) {
  return makeFaceSet(model, partFaces(model, parts, p, param));
}

namespace {
FaceSet buildFaceSet(Model& model, const std::vector<std::array<int, 4>>& nodes,
                     const std::vector<double>& vol, const std::vector<double>& bulk,
                     const std::vector<double>& half, const std::vector<int>& two,
                     const std::vector<int>& part);
}  // namespace

FaceSet makeFaceSet(Model& model, const std::vector<FaceRef>& refs) {
  MaterialLibrary& lib = materials(model);
  std::vector<std::array<int, 4>> nodes;
  std::vector<double> vol, bulk, half;
  std::vector<int> two, part;
  using FacesHost =
      decltype(Kokkos::create_mirror_view_and_copy(HostSpace(), std::declval<Int2DView>()));
  using VolumeHost =
      decltype(Kokkos::create_mirror_view_and_copy(HostSpace(), std::declval<ScalarView>()));
  std::map<int, std::pair<FacesHost, VolumeHost>> host;
  for (const FaceRef& r : refs) {
    const auto& E = model.elements[size_t(r.block)];
    auto it = host.find(r.block);
    if (it == host.end())
      it = host.emplace(
                   r.block,
                   std::make_pair(Kokkos::create_mirror_view_and_copy(HostSpace(), E.faces),
                                  Kokkos::create_mirror_view_and_copy(HostSpace(), E.faceVolume)))
               .first;
    const auto& f = it->second.first;
    const auto& fv = it->second.second;
    const int k = r.face;
    const Material& mat = lib[E.material];
    nodes.push_back({f(k, 0), f(k, 1), f(k, 2), f(k, 3)});
    vol.push_back(fv(k));
    bulk.push_back(E.body >= 0 ? 0.0 : mat.bulkModulus());
    half.push_back(E.type == ElementType::Shell4 ? 0.5 * E.thickness : 0.0);
    two.push_back(E.type == ElementType::Shell4 ? 1 : 0);
    part.push_back(E.part);
  }
  return buildFaceSet(model, nodes, vol, bulk, half, two, part);
}

namespace {
FaceSet buildFaceSet(Model& model, const std::vector<std::array<int, 4>>& nodes,
                     const std::vector<double>& vol, const std::vector<double>& bulk,
                     const std::vector<double>& half, const std::vector<int>& two,
                     const std::vector<int>& part) {
  FaceSet F;
  F.count = int(nodes.size());
  F.nodes = Int2DView("contact.faces", nodes.size(), 4);
  F.volume = ScalarView("contact.volume", nodes.size());
  F.area = ScalarView("contact.area", nodes.size());
  F.bulk = ScalarView("contact.bulk", nodes.size());
  F.halfThickness = ScalarView("contact.half", nodes.size());
  F.twoSided = IntView("contact.two", nodes.size());
  F.part = IntView("contact.part", nodes.size());
  auto hn = Kokkos::create_mirror_view(F.nodes);
  auto hv = Kokkos::create_mirror_view(F.volume);
  auto hb = Kokkos::create_mirror_view(F.bulk);
  auto hh = Kokkos::create_mirror_view(F.halfThickness);
  auto ht = Kokkos::create_mirror_view(F.twoSided);
  auto hp = Kokkos::create_mirror_view(F.part);
  for (size_t k = 0; k < nodes.size(); ++k) {
    for (int a = 0; a < 4; ++a) hn(k, a) = nodes[k][size_t(a)];
    hv(k) = vol[k], hb(k) = bulk[k], hh(k) = half[k], ht(k) = two[k], hp(k) = part[k];
  }
  Kokkos::deep_copy(F.nodes, hn), Kokkos::deep_copy(F.volume, hv);
  Kokkos::deep_copy(F.bulk, hb), Kokkos::deep_copy(F.halfThickness, hh);
  Kokkos::deep_copy(F.twoSided, ht), Kokkos::deep_copy(F.part, hp);
  // The reference area of each face (theory.md eq. (51)), from the positions x0 its element's
  // volume was taken at.
  {
    auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x0);
    auto ha = Kokkos::create_mirror_view(F.area);
    for (size_t k = 0; k < nodes.size(); ++k) {
      double X[4][3], cr[3];
      for (int a = 0; a < 4; ++a)
        for (int c = 0; c < 3; ++c) X[a][c] = x0(nodes[k][size_t(a)], c);
      faceCross(X, cr);
      ha(k) = 0.5 * std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
    }
    Kokkos::deep_copy(F.area, ha);
  }
  // The largest face size bounds how deep a penetration can be told from the far side.
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
  for (size_t k = 0; k < nodes.size(); ++k)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        double d2 = 0;
        for (int c = 0; c < 3; ++c) {
          const double d = x(nodes[k][size_t(a)], c) - x(nodes[k][size_t(b)], c);
          d2 += d * d;
        }
        F.size = std::max(F.size, std::sqrt(d2));
      }
  return F;
}
}  // namespace

void ErodingSurface::prepare(Model& model, const std::vector<int>& parts) {
  for (auto& E : model.elements)
    if (E.body < 0 && std::find(parts.begin(), parts.end(), E.part) != parts.end())
      E.allFaceNodesEverywhere = true;
}

void ErodingSurface::setup(Model& model, const std::vector<int>& parts,
                           const std::vector<int>& surfaceParts) {
  const std::vector<int>& surface = surfaceParts.empty() ? parts : surfaceParts;
  blocks_.clear(), surfaceBlocks_.clear();
  for (size_t b = 0; b < model.elements.size(); ++b) {
    const int part = model.elements[b].part;
    if (std::find(parts.begin(), parts.end(), part) != parts.end()) blocks_.push_back(int(b));
    if (std::find(surface.begin(), surface.end(), part) != surface.end())
      surfaceBlocks_.push_back(int(b));
  }
  known_.assign(model.elements.size(), {});
  for (int b : blocks_)
    known_[size_t(b)].assign(size_t(model.elements[size_t(b)].numElements()), 0);
}

std::vector<double> ErodingSurface::freshlyEroded(const Model& model) {
  std::vector<double> fresh;  // (block, gid) of this rank's newly eroded elements
  for (int b : blocks_) {
    const auto& E = model.elements[size_t(b)];
    if (E.body >= 0) continue;  // rigid: never erodes
    auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
    auto& k = known_[size_t(b)];
    for (int e = 0; e < E.numElements(); ++e)
      if (st(e) != 0 && !k[size_t(e)]) {
        k[size_t(e)] = 1;
        fresh.push_back(double(b)), fresh.push_back(double(gid(e)));
      }
  }
  return fresh;
}

bool ErodingSurface::add(const std::vector<double>& all) {
  for (size_t i = 0; i + 1 < all.size(); i += 2)
    eroded_.emplace(int(all[i]), (long long)all[i + 1]);
  return !all.empty();
}

// theory.md eq. (71): face f of a block with elements (a, b) is a master face outward for a
// when a is live and b eroded or absent, reversed (outward for b) when a is eroded and b live.
FaceSet ErodingSurface::faces(Model& model) {
  MaterialLibrary& lib = materials(model);
  std::vector<std::array<int, 4>> nodes;
  std::vector<double> vol, bulk, half;
  std::vector<int> two, part;
  std::set<std::pair<int, long long>> keys;
  exposed_.clear();
  keyList_.clear();
  auto mark = [&](int b, long long key) {
    keys.emplace(b, key);
    keyList_.emplace_back(b, key);
    exposed_.push_back(built_ && !initialKeys_.count({b, key}) ? 1 : 0);
  };
  for (int b : surfaceBlocks_) {
    const auto& E = model.elements[size_t(b)];
    const bool shell = E.type == ElementType::Shell4;
    auto add = [&](const std::array<int, 4>& n, double v) {
      nodes.push_back(n);
      vol.push_back(v);
      bulk.push_back(E.body >= 0 ? 0.0 : lib[E.material].bulkModulus());
      half.push_back(shell ? 0.5 * E.thickness : 0.0);
      two.push_back(shell ? 1 : 0);
      part.push_back(E.part);
    };
    if (E.body >= 0) {  // rigid: the exterior faces
      auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), E.faces);
      auto fv = Kokkos::create_mirror_view_and_copy(HostSpace(), E.faceVolume);
      for (int k = 0; k < E.numFaces(); ++k)
        add({f(k, 0), f(k, 1), f(k, 2), f(k, 3)}, fv(k)), mark(b, 2 * k);
      continue;
    }
    for (size_t k = 0; k < E.allFaces.size(); ++k) {
      const auto& el = E.allFaceElements[k];
      const bool liveA = !eroded_.count({b, el[0]});
      const bool liveB = el[1] >= 0 && !eroded_.count({b, el[1]});
      const auto& n = E.allFaces[k];
      if (liveA && !liveB) {
        add(n, E.allFaceVolumes[k][0]), mark(b, 2 * (long long)k);
      } else if (!liveA && liveB) {  // eq. (72): the exposed face, outward for the live element
        add({n[0], n[3], n[2], n[1]}, E.allFaceVolumes[k][1]), mark(b, 2 * (long long)k + 1);
      }
    }
  }
  if (!built_) initialKeys_ = keys;
  built_ = true;
  return buildFaceSet(model, nodes, vol, bulk, half, two, part);
}

// theory.md eq. (75): every node of a followed deformable block is on one of its faces (every
// rank holds them all, ErodingSurface::prepare), and a face lists its elements, so a node is
// live while one face of it has a live element; the same on every rank.
std::vector<char> ErodingSurface::liveNodes(const Model& model) const {
  std::vector<char> live(size_t(model.nodes.count), 1), followed(size_t(model.nodes.count), 0);
  std::vector<char> held(size_t(model.nodes.count), 0);
  for (int b : blocks_) {
    const auto& E = model.elements[size_t(b)];
    if (E.body >= 0) continue;  // rigid: never erodes
    for (size_t k = 0; k < E.allFaces.size(); ++k) {
      const auto& el = E.allFaceElements[k];
      const bool any = !eroded_.count({b, el[0]}) || (el[1] >= 0 && !eroded_.count({b, el[1]}));
      for (int a = 0; a < 4; ++a) {
        const size_t i = size_t(E.allFaces[k][size_t(a)]);
        followed[i] = 1;
        held[i] = held[i] || any;
      }
    }
  }
  for (size_t i = 0; i < live.size(); ++i)
    if (followed[i]) live[i] = held[i];
  return live;
}

std::vector<double> ErodingSurface::save() const {
  std::vector<double> v;
  for (const auto& [b, g] : eroded_) v.push_back(double(b)), v.push_back(double(g));
  return v;
}

void ErodingSurface::load(Model& model, const std::vector<double>& v) {
  eroded_.clear();
  for (size_t i = 0; i + 1 < v.size(); i += 2) eroded_.emplace(int(v[i]), (long long)v[i + 1]);
  markKnown(model);
}

void ErodingSurface::markKnown(Model& model) {
  for (int b : blocks_) {
    const auto& E = model.elements[size_t(b)];
    auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
    auto& k = known_[size_t(b)];
    for (int e = 0; e < E.numElements(); ++e)
      k[size_t(e)] = eroded_.count({b, (long long)gid(e)}) ? 1 : 0;
  }
}

void addPenaltySpec(Spec& s, const char* softDoc) {
  s.real("Penalty Scale", 0.1, "", "f_s of the segment stiffness f_s K A^2 / V (LS-DYNA SFS)")
      .nonNegative();
  s.real("Soft Scale", 0.1, "", softDoc).positive().max(1);
  s.real("Stability Cap", 1.0, "",
         "upper bound on the stiffness as a multiple of m / dt^2 (the explicit limit is 4): "
         "keeps a light slave on a stiff face stable")
      .positive()
      .max(4, true);
  s.real("Damping", 0, "",
         "viscous damping of the normal contact force as a fraction of critical, "
         "2 sqrt(k m) (LS-DYNA VDC / 100): damps the ringing of the penalty spring; the "
         "dissipated work is in the contact energy")
      .nonNegative()
      .max(1);
  s.real("Static Friction", 0, "", "Coulomb static friction coefficient").nonNegative();
  s.real("Dynamic Friction", 0, "", "Coulomb dynamic friction coefficient").nonNegative();
  s.real("Decay Coefficient", 0, "ms/mm",
         "exponential decay from static to dynamic friction with the sliding speed (LS-DYNA DC)")
      .nonNegative();
  s.integer("Search Interval", 10, "steps between bucket searches").min(1);
}

PenaltyOptions penaltyOptions(const Params& p) {
  PenaltyOptions o;
  o.fs = p.real("Penalty Scale"), o.soft = p.real("Soft Scale"), o.cap = p.real("Stability Cap");
  o.mus = p.real("Static Friction"), o.mud = p.real("Dynamic Friction");
  o.damping = p.real("Damping");
  o.dc = p.real("Decay Coefficient"), o.interval = p.integer("Search Interval");
  if (o.mud > o.mus && o.mus > 0) p.fail("'Dynamic Friction' must not exceed 'Static Friction'");
  if (o.mus == 0) o.mus = o.mud;
  return o;
}

double largestFaceNodeSpeed(const FaceSet& F, const Vec3View& nodeV) {
  auto fn = Kokkos::create_mirror_view_and_copy(HostSpace(), F.nodes);
  auto nv = Kokkos::create_mirror_view_and_copy(HostSpace(), nodeV);
  double vnode = 0;
  for (int k = 0; k < F.count; ++k)
    for (int a = 0; a < 4; ++a) {
      const int j = fn(k, a);
      vnode = std::max(vnode,
                       std::sqrt(nv(j, 0) * nv(j, 0) + nv(j, 1) * nv(j, 1) + nv(j, 2) * nv(j, 2)));
    }
  return vnode;
}

void bucketCandidates(const FaceSet& F, const Vec3View& nodeX, const std::vector<double>& pts,
                      const std::vector<char>& active, double margin,
                      const std::function<bool(int, int)>& allow, IntView& candStart,
                      IntView& candFace) {
  const int n = int(active.size());
  auto nx = Kokkos::create_mirror_view_and_copy(HostSpace(), nodeX);
  auto fn = Kokkos::create_mirror_view_and_copy(HostSpace(), F.nodes);
  // Only faces that can reach this rank's slaves are binned: the slaves' box grown by the
  // margin.
  double plo[3] = {1e300, 1e300, 1e300}, phi[3] = {-1e300, -1e300, -1e300};
  for (int i = 0; i < n; ++i) {
    if (!active[size_t(i)]) continue;
    for (int d = 0; d < 3; ++d)
      plo[d] = std::min(plo[d], pts[3 * size_t(i) + size_t(d)]),
      phi[d] = std::max(phi[d], pts[3 * size_t(i) + size_t(d)]);
  }
  // Bin the faces' grown boxes, into the cells that hold a slave only: with the bird spread
  // over the fan, binning every face into every cell of its box (8 cells each, 177,000 faces)
  // was most of the contact phase. The cells holding slaves are marked in a dense grid over
  // the slaves' box (or a hash set if that grid would be large); a cell without slaves is
  // never looked up, so the candidate lists are those of binning every face.
  const double cell = std::max(F.size + 2 * margin, 1e-12);
  std::unordered_map<long long, std::vector<int>> bins;
  auto key = [](long long i, long long j, long long k) {
    return ((i + (1 << 20)) << 42) ^ ((j + (1 << 20)) << 21) ^ (k + (1 << 20));
  };
  long long c0[3] = {0, 0, 0}, nc[3] = {0, 0, 0};
  const bool any = plo[0] <= phi[0];  // some slave is active
  double cells = 1;
  for (int d = 0; d < 3; ++d) {
    if (!any) break;
    c0[d] = (long long)std::floor(plo[d] / cell);
    nc[d] = (long long)std::floor(phi[d] / cell) - c0[d] + 1;
    cells *= double(nc[d]);
  }
  const bool dense = any && cells <= 8e6;
  std::vector<char> occupied(dense ? size_t(cells) : 0, 0);
  std::unordered_set<long long> occupiedSet;
  for (int i = 0; i < n; ++i) {
    if (!active[size_t(i)]) continue;
    const double* p = &pts[3 * size_t(i)];
    long long c[3];
    for (int d = 0; d < 3; ++d) c[d] = (long long)std::floor(p[d] / cell);
    if (dense)
      occupied[size_t(((c[2] - c0[2]) * nc[1] + (c[1] - c0[1])) * nc[0] + (c[0] - c0[0]))] = 1;
    else
      occupiedSet.insert(key(c[0], c[1], c[2]));
  }
  auto holdsSlave = [&](long long i, long long j, long long l) {
    if (!dense) return occupiedSet.count(key(i, j, l)) > 0;
    if (i < c0[0] || j < c0[1] || l < c0[2] || i >= c0[0] + nc[0] || j >= c0[1] + nc[1] ||
        l >= c0[2] + nc[2])
      return false;
    return occupied[size_t(((l - c0[2]) * nc[1] + (j - c0[1])) * nc[0] + (i - c0[0]))] != 0;
  };
  std::vector<double> boxes(6 * size_t(F.count));
  for (int k = 0; k < F.count; ++k) {
    double* lo = &boxes[6 * size_t(k)];
    double* hi = lo + 3;
    for (int d = 0; d < 3; ++d) lo[d] = 1e300, hi[d] = -1e300;
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d)
        lo[d] = std::min(lo[d], nx(fn(k, a), d)), hi[d] = std::max(hi[d], nx(fn(k, a), d));
    bool reach = true;
    for (int d = 0; d < 3; ++d)
      reach = reach && hi[d] + margin >= plo[d] && lo[d] - margin <= phi[d];
    if (!reach) continue;
    long long a0[3], a1[3];
    for (int d = 0; d < 3; ++d)
      a0[d] = (long long)std::floor((lo[d] - margin) / cell),
      a1[d] = (long long)std::floor((hi[d] + margin) / cell);
    for (long long i = a0[0]; i <= a1[0]; ++i)
      for (long long j = a0[1]; j <= a1[1]; ++j)
        for (long long l = a0[2]; l <= a1[2]; ++l)
          if (holdsSlave(i, j, l)) bins[key(i, j, l)].push_back(k);
  }
  // Candidates of each slave: the faces of its bin whose grown box holds it.
  std::vector<int> start(size_t(n) + 1, 0), list;
  for (int i = 0; i < n; ++i) {
    start[size_t(i)] = int(list.size());
    if (!active[size_t(i)]) continue;
    const double* p = &pts[3 * size_t(i)];
    auto it = bins.find(key((long long)std::floor(p[0] / cell), (long long)std::floor(p[1] / cell),
                            (long long)std::floor(p[2] / cell)));
    if (it == bins.end()) continue;
    for (int k : it->second) {
      const double* lo = &boxes[6 * size_t(k)];
      const double* hi = lo + 3;
      bool inside = true;
      for (int d = 0; d < 3 && inside; ++d)
        inside = p[d] >= lo[d] - margin && p[d] <= hi[d] + margin;
      if (inside && (!allow || allow(i, k))) list.push_back(k);
    }
  }
  start[size_t(n)] = int(list.size());
  candStart = IntView("contact.start", size_t(n) + 1);
  candFace = IntView("contact.candidates", std::max<size_t>(list.size(), 1));
  auto hs = Kokkos::create_mirror_view(candStart);
  auto hc = Kokkos::create_mirror_view(candFace);
  for (int i = 0; i <= n; ++i) hs(i) = start[size_t(i)];
  for (size_t k = 0; k < list.size(); ++k) hc(k) = list[k];
  Kokkos::deep_copy(candStart, hs), Kokkos::deep_copy(candFace, hc);
}

NodeLoads contactLoads(const Model& model, const FaceSet& F, int n, const IntView& face,
                       const Kokkos::View<double* [4], Layout, MemSpace>& shape,
                       const Vec3View& force, const GidView* keys, const IntView* slaveNode) {
  NodeLoads loads;
  if (n > 0) {
    auto fc = Kokkos::create_mirror_view_and_copy(HostSpace(), face);
    auto N = Kokkos::create_mirror_view_and_copy(HostSpace(), shape);
    auto Fs = Kokkos::create_mirror_view_and_copy(HostSpace(), force);
    HostMirror<GidView> key;
    if (keys) key = Kokkos::create_mirror_view_and_copy(HostSpace(), *keys);
    auto ngid = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.gid);
    auto faceNodes = Kokkos::create_mirror_view_and_copy(HostSpace(), F.nodes);
    HostMirror<IntView> sn;
    if (slaveNode) sn = Kokkos::create_mirror_view_and_copy(HostSpace(), *slaveNode);
    for (int s = 0; s < n; ++s) {
      const int f = fc(s);
      if (f < 0) continue;
      GlobalId node[NodeLoads::kMaxNodes];
      double w[NodeLoads::kMaxNodes];
      int c = 0;
      if (slaveNode) node[c] = ngid(sn(s)), w[c++] = 1;
      for (int q = 0; q < 4; ++q) node[c] = ngid(faceNodes(f, q)), w[c++] = -N(s, q);
      const double Fv[3] = {Fs(s, 0), Fs(s, 1), Fs(s, 2)};
      loads.add(keys ? key(s) : GlobalId(s), c, node, w, Fv);
    }
  }
  return loads;
}

void Diagnostics::declare(std::vector<ExactSum>& sums, std::vector<double>& maxima,
                          const ExactSum f[3], const ExactSum& dEnergy, int count, double maxPen) {
  energy += dEnergy;
  sums.insert(sums.end(), {f[0], f[1], f[2], ExactSum(double(count))});
  maxima.push_back(maxPen);
}

void Diagnostics::apply(const std::vector<ExactSum>& sums, const std::vector<double>& maxima,
                        bool first) {
  force = {sums[0].value(), sums[1].value(), sums[2].value()};
  globalActive = (long long)sums[3].value();
  active = globalActive;
  maxPenetration = maxima[0];
  if (first) energy = ExactSum();  // no work at t = 0
}

void Diagnostics::save(StateWriter& w) const {
  w.rankValues("diagnostics energy", energy.words());
  w.values("diagnostics global",
           {maxPenetration, double(globalActive), force[0], force[1], force[2]});
}

void Diagnostics::load(const StateReader& r) {
  const auto g = r.values("diagnostics global");
  if (g.size() != 5) r.fail("contact: malformed diagnostics");
  energy = ExactSum::fromWords(r.rankValues("diagnostics energy"));
  maxPenetration = g[0], globalActive = (long long)g[1], force = {g[2], g[3], g[4]};
  active = globalActive;
}

void Diagnostics::addSums(const Model& model, LocalSums& s, const std::string& name) const {
  s.contact += energy;
  // The global values, once (on the root).
  const double w = model.rootRank() ? 1.0 : 0.0;
  const char* c[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) s.column("contact_" + name + "_force_" + c[d], w * force[size_t(d)]);
  s.column("contact_" + name + "_active", w * double(active));
  s.column("contact_" + name + "_max_penetration", w * maxPenetration);
  s.column("contact_" + name + "_energy", energy);
}

void Diagnostics::reportInitial(const Model& model, const Params& p, const std::string& name,
                                const char* what) const {
  if (globalActive == 0) return;
  std::ostringstream s;
  s << "contact '" << name << "': " << globalActive << " " << what
    << " inside the master surface at t = 0, largest depth " << maxPenetration << " mm";
  if (p.string("Initial Penetration") == "Error")
    p.fail(s.str() + " (Initial Penetration = 'Error')");
  if (model.rootRank()) std::cout << s.str() << " (the penalty pushes them out)" << std::endl;
}

}  // namespace shrike::contact

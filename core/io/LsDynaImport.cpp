#include "core/io/LsDynaImport.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <unordered_map>

#include "core/Error.hpp"
#include "core/io/Exodus.hpp"
#include "core/io/KeywordDeck.hpp"
#include "core/io/LsDynaModel.hpp"

namespace shrike {

namespace lsdyna {

void unsupported(Model& s, const DeckCard& c, int i, double def, const std::string& why) {
  if (c.blank(i)) return;
  if (c.real(i, def) == def) return;
  s.errors.push_back(c.where(i) + ": given, but Shrike has no counterpart (" + why + ")");
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace lsdyna

namespace {

using namespace lsdyna;

const std::vector<KeywordHandler>& handlers() {
  static const std::vector<KeywordHandler> h = [] {
    std::vector<KeywordHandler> all;
    for (auto group : {meshKeywords, materialKeywords, controlKeywords, contactKeywords})
      for (auto& k : group()) all.push_back(std::move(k));
    return all;
  }();
  return h;
}

const Handler* handlerFor(const std::string& name) {
  for (const auto& k : handlers()) {
    if (k.doc.keyword == name) return &k.read;
    for (const auto& a : k.aliases)
      if (a == name) return &k.read;
  }
  return nullptr;
}

std::string sanitized(const std::string& title) {
  std::string s;
  for (char c : title) s += std::isalnum((unsigned char)c) || c == '-' ? c : '_';
  while (!s.empty() && s.back() == '_') s.pop_back();
  while (!s.empty() && s.front() == '_') s.erase(s.begin());
  return s;
}

// The nodes of a hex8's side k + 1 (Exodus numbering), sorted: the face's key.
std::array<int, 4> hexFace(const int* c, int k) {
  static const int sides[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6},
                                  {0, 4, 7, 3}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  std::array<int, 4> f{c[sides[k][0]], c[sides[k][1]], c[sides[k][2]], c[sides[k][3]]};
  std::sort(f.begin(), f.end());
  return f;
}

Teuchos::Array<double> vec(const double v[3]) {
  Teuchos::Array<double> a;
  for (int d = 0; d < 3; ++d) a.push_back(v[d]);
  return a;
}

}  // namespace

const std::vector<ImportedKeyword>& importedKeywords() {
  static const std::vector<ImportedKeyword> list = [] {
    std::vector<ImportedKeyword> l;
    for (const auto& k : handlers()) {
      ImportedKeyword d = k.doc;
      for (const auto& a : k.aliases) d.becomes += " (also *" + a + ")";
      l.push_back(d);
    }
    return l;
  }();
  return list;
}

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Reads every keyword of the deck into the model; a malformed card stops its keyword, the
// others are still read, so that one run lists every problem.
void readKeywords(Model& s, const Deck& deck, const ImportOptions& options) {
  for (const auto& k : deck.keywords) {
    std::string name = k.name;
    size_t first = 0;
    std::string title;
    const bool contact = name.rfind("CONTACT_", 0) == 0;
    for (const std::string suffix : {"_TITLE", "_ID"}) {
      if (!endsWith(name, suffix) || (suffix == "_ID" && !contact)) continue;
      name = name.substr(0, name.size() - suffix.size());
      if (k.cards.empty())
        throw InputError(k.where() + ": the " + suffix + " variant needs its " +
                         (contact ? "CID HEADING" : "title") + " card");
      first = 1;
      title = k.cards[0].text;
      if (contact) {  // CID (10 columns) HEADING
        const DeckCard c(deck, k, 0, {10, 70}, {"CID", "HEADING"});
        title = c.text(1).empty() && c.integer(0, 0) > 0
                    ? "contact_" + std::to_string(c.integer(0, 0))
                    : c.text(1);
      }
      break;
    }
    const Handler* h = handlerFor(name);
    if (!h) {
      (options.ignoreUnknown ? s.warnings : s.errors)
          .push_back(k.where() + ": not understood" + (options.ignoreUnknown ? " (ignored)" : ""));
      continue;
    }
    s.title = sanitized(title);
    try {
      (*h)(s, k, first);
    } catch (const InputError& e) {
      s.errors.push_back(e.what());
    }
  }
}

}  // namespace

namespace {

// A velocity curve as Shrike's prescribed motion takes it: constant (value, ramp 0), or rising
// linearly from 0 at t = 0 to its value at the ramp time and constant after. False otherwise.
bool rampOf(const Curve& c, double& value, double& ramp) {
  const size_t n = c.x.size();
  value = c.y[n - 1], ramp = 0;
  bool constant = true;
  for (double y : c.y) constant = constant && y == value;
  if (constant) return true;
  if (c.x[0] != 0 || c.y[0] != 0 || n < 2) return false;
  for (size_t i = 2; i < n; ++i)
    if (c.y[i] != value) return false;
  ramp = c.x[1];
  return c.y[1] == value;
}

// The centre of mass of a part's elements (hex8: six tetrahedra about the 1-7 diagonal; shells:
// two triangles times the thickness), uniform density.
std::array<double, 3> centreOfMass(const Model& s, const std::vector<const Elem*>& elems,
                                   double thickness) {
  double m = 0, c[3] = {0, 0, 0};
  auto at = [&](long long id) {
    const int i = s.nodeIndex.at(id);
    return std::array<double, 3>{s.x[size_t(i)], s.y[size_t(i)], s.z[size_t(i)]};
  };
  auto sub = [](std::array<double, 3> a, std::array<double, 3> b) {
    return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  };
  auto cross = [](std::array<double, 3> a, std::array<double, 3> b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                 a[0] * b[1] - a[1] * b[0]};
  };
  auto add = [&](double w, const std::vector<std::array<double, 3>>& pts) {
    m += w;
    for (const auto& p : pts)
      for (int d = 0; d < 3; ++d) c[d] += w * p[d] / double(pts.size());
  };
  for (const Elem* e : elems) {
    for (long long n : e->nodes)
      if (!s.nodeIndex.count(n)) return {0, 0, 0};  // reported elsewhere
    std::vector<std::array<double, 3>> x;
    for (long long n : e->nodes) x.push_back(at(n));
    if (x.size() == 8) {
      static const int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                                     {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
      for (const auto& t : tets) {
        const auto a = sub(x[t[1]], x[t[0]]), b = sub(x[t[2]], x[t[0]]), d = sub(x[t[3]], x[t[0]]);
        const auto ab = cross(a, b);
        add(std::fabs(ab[0] * d[0] + ab[1] * d[1] + ab[2] * d[2]) / 6,
            {x[t[0]], x[t[1]], x[t[2]], x[t[3]]});
      }
    } else if (x.size() == 4) {
      for (const auto& t : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        const auto n = cross(sub(x[t[1]], x[t[0]]), sub(x[t[2]], x[t[0]]));
        add(0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * thickness,
            {x[t[0]], x[t[1]], x[t[2]]});
      }
    }
  }
  if (!(m > 0)) return {0, 0, 0};
  return {c[0] / m, c[1] / m, c[2] / m};
}

// A rigid part's 'Rigid Body' list from its *MAT_RIGID constraints and its
// *BOUNDARY_PRESCRIBED_MOTION_RIGID cards: Free when none is prescribed (the constraints its held
// directions) unless all six are constrained, or Prescribed when every degree of freedom is
// constrained (at rest) or given. True when Prescribed.
bool rigidMotion(Model& s, const PartRec& p, const MaterialRec& mr,
                 const std::vector<const Elem*>& elems, const Section& sec,
                 Teuchos::ParameterList& rb) {
  bool given[6] = {false, false, false, false, false, false}, any = false, fixed = false;
  for (int d = 0; d < 6; ++d) fixed = fixed || mr.fixed[d];
  Teuchos::Array<double> velocity(3, 0.0);
  for (const auto& r : s.prescribed) {
    if (r.pid != p.pid) continue;
    const int d = r.dof <= 3 ? r.dof - 1 : r.dof - 2;  // 0-2 translations, 3-5 rotations
    if (mr.fixed[d]) {
      s.errors.push_back(r.where + ": DOF " + std::to_string(r.dof) + " of part " +
                         std::to_string(p.pid) + " is also constrained by its *MAT_RIGID (" +
                         mr.where + ")");
      continue;
    }
    const auto curve = s.curves.find(r.lcid);
    if (curve == s.curves.end()) {
      s.errors.push_back(r.where + ": curve " + std::to_string(r.lcid) +
                         " is not defined (*DEFINE_CURVE)");
      continue;
    }
    double value = 0, ramp = 0;
    if (!rampOf(curve->second, value, ramp) || (ramp > 0 && d < 3)) {
      s.errors.push_back(r.where + ": curve " + std::to_string(r.lcid) + " (" +
                         curve->second.where + ") is not a shape Shrike's prescribed motion " +
                         "takes: a constant, or (rotations) a ramp from 0 at t = 0 to the value " +
                         "then constant");
      continue;
    }
    given[d] = any = true;
    if (d < 3) {
      velocity[d] = r.sf * value;
      continue;
    }
    bool second = false;
    for (int e = 3; e < 6; ++e) second = second || (e != d && given[e]);
    if (second) {
      s.errors.push_back(r.where + ": part " + std::to_string(p.pid) +
                         " is given two rotations: Shrike's prescribed body turns about one axis");
      continue;
    }
    Teuchos::Array<double> axis(3, 0.0);
    axis[d - 3] = 1;
    // LS-DYNA turns a rigid body about the axis through its centre of mass; Shrike takes a
    // point of the axis: the one nearest the origin (the same line). A centre within 1e-9 of
    // the part's size of the parallel axis through the origin is on it: that much is the
    // round-off of the sum (a symmetric fan's centre comes out 1e-12 mm off its axis).
    std::array<double, 3> c = centreOfMass(s, elems, sec.thickness);
    c[size_t(d - 3)] = 0;
    double size = 0, off = 0;
    for (const Elem* e : elems)
      for (long long n : e->nodes) {
        const auto it = s.nodeIndex.find(n);
        if (it == s.nodeIndex.end()) continue;
        const double q[3] = {s.x[size_t(it->second)], s.y[size_t(it->second)],
                             s.z[size_t(it->second)]};
        for (int a = 0; a < 3; ++a) size = std::max(size, std::fabs(q[a]));
      }
    for (int a = 0; a < 3; ++a) off = std::max(off, std::fabs(c[size_t(a)]));
    if (off <= 1e-9 * size) c = {0, 0, 0};
    rb.set("Axis", axis);
    rb.set("Center", Teuchos::Array<double>(c.begin(), c.end()));
    rb.set("Angular Velocity", r.sf * value);
    if (ramp > 0) rb.set("Ramp Time", ramp);
  }
  bool all = true;
  for (int d = 0; d < 6; ++d) all = all && mr.fixed[d];
  if (!any && !all) {  // free, with the *MAT_RIGID's constraints as held directions
    rb.set("Motion", std::string("Free"));
    Teuchos::Array<std::string> held[2];
    for (int d = 0; d < 6; ++d)
      if (mr.fixed[d]) held[d / 3].push_back(std::string(1, "XYZ"[d % 3]));
    if (!held[0].empty()) rb.set("Constrained Translations", held[0]);
    if (!held[1].empty()) rb.set("Constrained Rotations", held[1]);
    return false;
  }
  std::string open;
  for (int d = 0; d < 6; ++d)
    if (!mr.fixed[d] && !given[d])
      open += std::string(open.empty() ? "" : ", ") + (d < 3 ? "" : "r") + "xyz"[d % 3];
  if (!open.empty())
    s.errors.push_back(p.where + ": rigid part " + std::to_string(p.pid) +
                       " has degrees of freedom neither constrained (its *MAT_RIGID's CON1, "
                       "CON2) nor prescribed (*BOUNDARY_PRESCRIBED_MOTION_RIGID): " +
                       open + "; Shrike's prescribed rigid body has its whole motion given");
  rb.set("Motion", std::string("Prescribed"));
  if (velocity[0] != 0 || velocity[1] != 0 || velocity[2] != 0) rb.set("Velocity", velocity);
  return true;
}

}  // namespace

ImportedDeck importKeywordDeck(const std::string& deckFile, const ImportOptions& options) {
  const Deck deck = readKeywordDeck(deckFile);
  Model s;
  s.deck = &deck;
  s.warnings = deck.warnings;
  readKeywords(s, deck, options);

  // The model: parts by their elements.
  ImportedDeck out;
  std::map<long long, std::string> partName;
  std::set<std::string> used;
  for (const auto& p : s.parts) {
    std::string n = sanitized(p.title);
    if (n.empty() || used.count(n)) n = (n.empty() ? "part" : n) + "_" + std::to_string(p.pid);
    used.insert(n);
    partName[p.pid] = n;
  }
  struct Block {
    ElementType type;
    std::vector<const Elem*> elems;
  };
  std::map<long long, Block> blocks;
  auto collect = [&](const std::vector<Elem>& list, ElementType t) {
    for (const auto& e : list) {
      if (!partName.count(e.pid)) {
        s.errors.push_back(e.where + ": part " + std::to_string(e.pid) + " is not defined (*PART)");
        continue;
      }
      auto it = blocks.find(e.pid);
      if (it == blocks.end()) it = blocks.emplace(e.pid, Block{t, {}}).first;
      if (it->second.type != t) {
        s.errors.push_back(e.where + ": part " + std::to_string(e.pid) +
                           " mixes element types: a Shrike part holds one kind");
        continue;
      }
      for (long long n : e.nodes)
        if (!s.nodeIndex.count(n)) {
          s.errors.push_back(e.where + ": node " + std::to_string(n) + " is not defined (*NODE)");
          break;
        }
      it->second.elems.push_back(&e);
    }
  };
  collect(s.solids, ElementType::Hex8);
  collect(s.shells, ElementType::Shell4);
  collect(s.sph, ElementType::Sphere);
  if (s.endTime < 0)
    s.errors.push_back(deckFile + ": no *CONTROL_TERMINATION: its ENDTIM is the end time");

  Teuchos::ParameterList root("Shrike");
  root.set("Title", deck.title.empty() ? std::string("imported from ") + deckFile : deck.title);
  root.sublist("Mesh").set("File", options.meshFile);
  Teuchos::ParameterList& mats = root.sublist("Materials");
  Teuchos::ParameterList& partsList = root.sublist("Parts");
  MeshData& mesh = out.mesh;
  mesh.title = root.get<std::string>("Title").substr(0, 80);
  mesh.x = s.x, mesh.y = s.y, mesh.z = s.z;
  mesh.nodeIds.assign(s.nodeIds.begin(), s.nodeIds.end());
  // A Shrike material for each (MID, EOSID) the parts use: LS-DYNA gives the EOS to the part.
  std::map<std::pair<long long, long long>, std::string> materialNames;
  std::vector<std::pair<long long, long long>> materialOrder;
  std::map<long long, int> eosVariants;
  for (const auto& p : s.parts)
    if (blocks.count(p.pid) && s.materials.count(p.mid) && !materialNames.count({p.mid, p.eosid})) {
      materialNames[{p.mid, p.eosid}] = "";
      materialOrder.push_back({p.mid, p.eosid});
      ++eosVariants[p.mid];
    }
  for (auto& [key, name] : materialNames) {
    const MaterialRec& m = s.materials.at(key.first);
    name = m.title.empty() ? "mat_" + std::to_string(key.first) : m.title;
    if (eosVariants[key.first] > 1 && key.second > 0) name += "_eos_" + std::to_string(key.second);
  }
  // Whether a velocity generation applies to part pid (STYP 2: its id; STYP 1: its part set).
  auto inGeneration = [&](const VelocityGeneration& g, long long pid) {
    if (g.styp == 2) return g.id == pid;
    const auto set = s.partSets.find(g.id);
    return set != s.partSets.end() &&
           std::find(set->second.ids.begin(), set->second.ids.end(), pid) != set->second.ids.end();
  };
  // Initial velocities by node (*INITIAL_VELOCITY, *INITIAL_VELOCITY_NODE): nodal variables of
  // the mesh. A node given two different velocities is an error.
  std::vector<char> nodeMoving;
  if (!s.nodeVelocities.empty()) {
    const size_t nn = s.nodeIds.size();
    out.nodalNames = {"VX0", "VY0", "VZ0"};
    out.nodal.assign(3, std::vector<double>(nn, 0.0));
    nodeMoving.assign(nn, 0);
    std::vector<const NodeVelocity*> by(nn, nullptr);
    for (const NodeVelocity& nv : s.nodeVelocities) {
      std::vector<int> idx;
      if (nv.node > 0) {
        const auto it = s.nodeIndex.find(nv.node);
        if (it == s.nodeIndex.end())
          s.errors.push_back(nv.where + ": node " + std::to_string(nv.node) +
                             " is not defined (*NODE)");
        else
          idx = {it->second};
      } else if (nv.set == 0) {
        for (size_t i = 0; i < nn; ++i) idx.push_back(int(i));
      } else {
        const auto set = s.nodeSets.find(nv.set);
        if (set == s.nodeSets.end())
          s.errors.push_back(nv.where + ": node set " + std::to_string(nv.set) +
                             " is not defined (*SET_NODE_LIST)");
        else
          for (long long id : set->second.ids)
            if (s.nodeIndex.count(id)) idx.push_back(s.nodeIndex.at(id));
      }
      for (int i : idx) {
        const NodeVelocity* q = by[size_t(i)];
        if (q && (q->v[0] != nv.v[0] || q->v[1] != nv.v[1] || q->v[2] != nv.v[2])) {
          s.errors.push_back(nv.where + ": node " + std::to_string(s.nodeIds[size_t(i)]) +
                             " already has another initial velocity (" + q->where + ")");
          break;
        }
        by[size_t(i)] = &nv;
        nodeMoving[size_t(i)] = 1;
        for (int d = 0; d < 3; ++d) out.nodal[size_t(d)][size_t(i)] = nv.v[d];
      }
    }
  }
  std::map<long long, ElementType> partType;  // the parts in the model
  // A part's hourglass control and bulk viscosity (its HGID's, else the controls'). Shrike has
  // one artificial viscosity for all SPH parts and one bulk viscosity for all hex8 parts: the
  // parts of each kind must agree.
  std::map<std::pair<double, double>, std::string> sphQ, feQ;  // (Q1, Q2) -> the first part
  auto viscosity = [&](const PartRec& p, bool sph) {
    Hourglass hg = s.defaultHourglass;
    if (p.hgid > 0) {
      const auto h = s.hourglass.find(p.hgid);
      if (h == s.hourglass.end())
        s.errors.push_back(p.where + ": hourglass " + std::to_string(p.hgid) +
                           " is not defined (*HOURGLASS)");
      else
        hg = h->second;
    }
    if (hg.q1 < 0) hg.q1 = s.bulkQ1;
    if (hg.q2 < 0) hg.q2 = s.bulkQ2;
    auto& seen = sph ? sphQ : feQ;
    if (seen.empty() || seen.count({hg.q1, hg.q2})) {
      seen.emplace(std::make_pair(hg.q1, hg.q2), p.where);
    } else {
      s.errors.push_back(p.where + ": part " + std::to_string(p.pid) +
                         "'s bulk viscosity Q1 = " + number(hg.q1) + ", Q2 = " + number(hg.q2) +
                         " differs from that of " + seen.begin()->second + ": Shrike has one " +
                         (sph ? "SPH artificial viscosity" : "hex8 bulk viscosity") +
                         " for all such parts");
    }
    return hg;
  };
  for (const auto& p : s.parts) {
    const auto b = blocks.find(p.pid);
    if (b == blocks.end()) {
      s.warnings.push_back(p.where + ": part " + std::to_string(p.pid) +
                           " has no elements (left out)");
      continue;
    }
    const auto sec = s.sections.find(p.secid);
    const auto mat = s.materials.find(p.mid);
    if (sec == s.sections.end())
      s.errors.push_back(p.where + ": section " + std::to_string(p.secid) +
                         " is not defined (*SECTION_...)");
    if (mat == s.materials.end())
      s.errors.push_back(p.where + ": material " + std::to_string(p.mid) +
                         " is not defined (*MAT_...)");
    const EosRec* eos = nullptr;
    if (p.eosid > 0) {
      const auto e = s.eos.find(p.eosid);
      if (e == s.eos.end())
        s.errors.push_back(p.where + ": EOS " + std::to_string(p.eosid) +
                           " is not defined (*EOS_...)");
      else
        eos = &e->second;
    }
    if (sec == s.sections.end() || mat == s.materials.end()) continue;
    const MaterialRec& mr = mat->second;
    if (mr.needsEos && p.eosid == 0)
      s.errors.push_back(p.where + ": part " + std::to_string(p.pid) + "'s material " +
                         std::to_string(p.mid) + " (" + mr.where +
                         ") takes its pressure from an equation of state: give the part's EOSID");
    if (p.eosid > 0 && mr.type == "Rigid")
      s.errors.push_back(p.where + ": part " + std::to_string(p.pid) +
                         " is rigid: an EOSID has no meaning for it");
    const ElementType t = b->second.type;
    const char* want = t == ElementType::Hex8     ? "SOLID"
                       : t == ElementType::Shell4 ? "SHELL"
                                                  : "SPH";
    if (sec->second.kind != want) {
      s.errors.push_back(p.where + ": part " + std::to_string(p.pid) + " has " + exodusName(t) +
                         " elements but section " + std::to_string(p.secid) + " is a *SECTION_" +
                         sec->second.kind);
      continue;
    }
    partType[p.pid] = t;
    const std::string name = partName[p.pid];
    MeshBlock blk;
    blk.id = int(p.pid), blk.name = name, blk.type = t;
    for (const Elem* e : b->second.elems) {
      blk.elementIds.push_back(e->id);
      for (long long n : e->nodes)
        blk.connectivity.push_back(s.nodeIndex.count(n) ? s.nodeIndex[n] : 0);
      if (t == ElementType::Sphere) {
        const double vol = e->mass / mr.density;
        blk.attributes.push_back(0.5 * std::cbrt(vol));
        blk.attributes.push_back(vol);
      }
    }
    if (t == ElementType::Sphere) blk.attributeNames = {"radius", "volume"};
    mesh.blocks.push_back(std::move(blk));
    Teuchos::ParameterList& pl = partsList.sublist(name);
    pl.set("Type", std::string(t == ElementType::Hex8     ? "Solid"
                               : t == ElementType::Shell4 ? "Shell"
                                                          : "SPH"));
    pl.set("Material", materialNames[{p.mid, p.eosid}]);
    pl.set("Block", name);
    if (t == ElementType::Shell4) {
      pl.set("Thickness", sec->second.thickness);
      pl.set("Integration Points", sec->second.nip);
      if (mr.failedLayers > 0) {
        if (mr.failedLayers > sec->second.nip)
          s.errors.push_back(mr.where + ": NUMINT = " + std::to_string(mr.failedLayers) +
                             " exceeds the " + std::to_string(sec->second.nip) +
                             " integration points of part " + std::to_string(p.pid) +
                             "'s section " + std::to_string(p.secid));
        pl.set("Failed Layers", mr.failedLayers);
      }
    }
    if (t == ElementType::Sphere) {
      pl.set("CSLH", sec->second.cslh);
      pl.set("HMIN", sec->second.hmin);
      pl.set("HMAX", sec->second.hmax);
      if (s.sphMaxVelocity > 0) pl.set("Max Velocity", s.sphMaxVelocity);
      viscosity(p, true);
      if (eos && eos->type == "Linear Polynomial" && eos->e0 != 0)
        pl.set("Initial Specific Energy", eos->e0 / mr.density);
    } else {
      if (eos && eos->type == "Linear Polynomial" && eos->e0 != 0)
        s.errors.push_back(eos->where + ": E0 is given, but FE part " + std::to_string(p.pid) +
                           " has no initial internal energy in Shrike (SPH parts only)");
      if (mr.type != "Rigid") {
        const Hourglass hg = viscosity(p, false);
        if (hg.type != "Viscous") pl.set("Hourglass Type", hg.type);
        if (hg.coefficient != 0.1) pl.set("Hourglass Coefficient", hg.coefficient);
      }
    }
    const bool prescribed =
        mr.type == "Rigid" &&
        rigidMotion(s, p, mr, b->second.elems, sec->second, pl.sublist("Rigid Body"));
    bool moving = false;
    for (const Elem* e : b->second.elems)
      for (long long n : e->nodes) {
        const auto it = s.nodeIndex.find(n);
        moving = moving ||
                 (it != s.nodeIndex.end() && !nodeMoving.empty() && nodeMoving[size_t(it->second)]);
      }
    if (moving) {
      if (mr.type == "Rigid")
        s.errors.push_back(p.where + ": rigid part " + std::to_string(p.pid) +
                           " has nodes with an *INITIAL_VELOCITY(_NODE): a rigid body moves as "
                           "one (*INITIAL_VELOCITY_GENERATION)");
      for (const auto& g : s.velocities)
        if (inGeneration(g, p.pid))
          s.errors.push_back(g.where + ": part " + std::to_string(p.pid) +
                             " also has nodes with an *INITIAL_VELOCITY(_NODE): give one of "
                             "the two");
      Teuchos::ParameterList& f = pl.sublist("Initial Velocity Field");
      f.set("Type", std::string("Variables"));
      Teuchos::Array<std::string> names;
      for (const auto& v : out.nodalNames) names.push_back(v);
      f.set("Variables", names);
    }
    for (const auto& g : s.velocities) {
      if (!inGeneration(g, p.pid)) continue;
      if (prescribed) {
        s.errors.push_back(g.where + ": part " + std::to_string(p.pid) +
                           " is a rigid body whose motion is prescribed (its *MAT_RIGID's "
                           "constraints, *BOUNDARY_PRESCRIBED_MOTION_RIGID): it cannot have an "
                           "initial velocity");
        continue;
      }
      pl.set("Initial Velocity", vec(g.v));
      if (g.omega != 0) {
        const double w[3] = {g.omega * g.n[0], g.omega * g.n[1], g.omega * g.n[2]};
        if (t == ElementType::Sphere) {
          Teuchos::ParameterList& f = pl.sublist("Initial Velocity Field");
          f.set("Type", std::string("Rotation"));
          f.set("Center", vec(g.c));
          f.set("Angular Velocity", vec(w));
        } else {
          pl.set("Initial Angular Velocity", vec(w));
          pl.set("Rotation Center", vec(g.c));
        }
      }
    }
  }
  for (const auto& g : s.velocities) {
    if (g.styp == 2 && !partName.count(g.id))
      s.errors.push_back(g.where + ": part " + std::to_string(g.id) + " is not defined (*PART)");
    if (g.styp == 1 && !s.partSets.count(g.id))
      s.errors.push_back(g.where + ": part set " + std::to_string(g.id) +
                         " is not defined (*SET_PART_LIST)");
  }
  for (const auto& [sid, set] : s.partSets)
    for (long long pid : set.ids)
      if (!partName.count(pid))
        s.errors.push_back(set.where + ": part " + std::to_string(pid) + " of part set " +
                           std::to_string(sid) + " is not defined (*PART)");
  // Node sets into the mesh (the deck's ids; a *BOUNDARY_SPC_NODE's own set after them).
  std::map<long long, std::string> nodeSetName;
  {
    int nextId = 0;
    for (const auto& [sid, nodeSet] : s.nodeSets)
      nextId = std::max(nextId, int(std::min(sid, 1LL << 30)));
    std::set<std::string> names;
    for (const auto& [sid, set] : s.nodeSets) {
      NodeSetData ns;
      ns.id = sid > 0 ? int(sid) : ++nextId;
      ns.name = set.name;
      if (names.count(ns.name)) ns.name += "_" + std::to_string(ns.id);
      names.insert(ns.name);
      for (long long id : set.ids) {
        const auto it = s.nodeIndex.find(id);
        if (it == s.nodeIndex.end()) {
          s.errors.push_back(set.where + ": node " + std::to_string(id) +
                             " of the set is not defined (*NODE)");
          continue;
        }
        ns.nodes.push_back(it->second);
      }
      nodeSetName[sid] = ns.name;
      mesh.nodeSets.push_back(std::move(ns));
    }
  }
  // Constraints: a 'Velocity' condition fixing the flagged components.
  for (size_t k = 0; k < s.spcs.size(); ++k) {
    const Spc& b = s.spcs[k];
    const auto n = nodeSetName.find(b.set);
    if (n == nodeSetName.end()) {
      s.errors.push_back(b.where + ": node set " + std::to_string(b.set) +
                         " is not defined (*SET_NODE_LIST)");
      continue;
    }
    Teuchos::ParameterList& bc =
        root.sublist("Boundary Conditions").sublist("spc_" + std::to_string(k + 1));
    bc.set("Type", std::string("Velocity"));
    bc.set("Set", n->second);
    const char* dof[6] = {"X", "Y", "Z", "RX", "RY", "RZ"};
    for (int d = 0; d < 6; ++d) bc.set(dof[d], b.dof[d]);
  }
  // Segment sets into side sets: each segment is the face of a mesh element with its four
  // nodes (Exodus side numbering: HEX8 1-6, SHELL4 1 its front).
  std::map<long long, std::string> sideSetName;
  if (!s.segmentSets.empty()) {
    std::map<std::array<int, 4>, std::pair<int, int>> faces;  // sorted nodes -> (element, side)
    int base = 0;
    for (const MeshBlock& blk : mesh.blocks) {
      const int per = nodesPerElement(blk.type);
      for (int e = 0; e < blk.numElements(); ++e) {
        const int* c = &blk.connectivity[size_t(e * per)];
        auto put = [&](std::array<int, 4> f, int side) {
          std::sort(f.begin(), f.end());
          faces.emplace(f, std::make_pair(base + e, side));
        };
        if (blk.type == ElementType::Hex8)
          for (int k = 0; k < 6; ++k) put(hexFace(c, k), k + 1);
        else if (blk.type == ElementType::Shell4)
          put({c[0], c[1], c[2], c[3]}, 1);
      }
      base += blk.numElements();
    }
    for (const auto& [sid, set] : s.segmentSets) {
      SideSetData ss;
      ss.id = int(sid), ss.name = set.name;
      for (size_t q = 0; q + 3 < set.ids.size(); q += 4) {
        std::array<int, 4> f{};
        bool known = true;
        for (int a = 0; a < 4; ++a) {
          const auto it = s.nodeIndex.find(set.ids[q + size_t(a)]);
          known = known && it != s.nodeIndex.end();
          f[size_t(a)] = known ? it->second : 0;
        }
        std::sort(f.begin(), f.end());
        const auto face = known ? faces.find(f) : faces.end();
        if (face == faces.end()) {
          s.errors.push_back(set.where + ": segment " + std::to_string(q / 4 + 1) + " (nodes " +
                             std::to_string(set.ids[q]) + " " + std::to_string(set.ids[q + 1]) +
                             " " + std::to_string(set.ids[q + 2]) + " " +
                             std::to_string(set.ids[q + 3]) +
                             ") is not the face of a solid or shell element of the deck");
          continue;
        }
        ss.elements.push_back(face->second.first);
        ss.sides.push_back(face->second.second);
      }
      sideSetName[sid] = ss.name;
      mesh.sideSets.push_back(std::move(ss));
    }
  }
  // Element sets that contacts use (STYP 1) into side sets: a *SET_SHELL_LIST's shells by
  // their side 1, a *SET_SOLID's solids by their faces on the exterior of their part (LS-DYNA
  // reads STYP 1 as a shell set only; a solid set when no shell set has the id is Shrike's).
  std::map<long long, std::string> elementSetSide;
  {
    std::set<long long> contactSets;
    for (const ContactRec& c : s.contacts) {
      if (c.sstyp == 1) contactSets.insert(c.ssid);
      if (c.mstyp == 1) contactSets.insert(c.msid);
    }
    for (const auto* sets : {&s.shellSets, &s.solidSets})
      for (const auto& [sid, set] : *sets)
        if (!contactSets.count(sid) || (sets == &s.solidSets && s.shellSets.count(sid)))
          s.warnings.push_back(set.where + ": " + (sets == &s.shellSets ? "shell" : "solid") +
                               " set " + std::to_string(sid) +
                               " is not a contact's surface (STYP 1): not used");
    std::set<int> sideIds;
    for (const SideSetData& ss : mesh.sideSets) sideIds.insert(ss.id);
    // Each element of the deck by its id: (block, element in the block).
    std::unordered_map<long long, std::pair<int, int>> shellAt, solidAt;
    std::vector<int> blockBase;
    std::vector<std::map<std::array<int, 4>, int>> faceCount(mesh.blocks.size());
    int base = 0;
    for (size_t b = 0; b < mesh.blocks.size(); ++b) {
      const MeshBlock& blk = mesh.blocks[b];
      blockBase.push_back(base);
      base += blk.numElements();
      if (blk.type == ElementType::Sphere) continue;
      auto& at = blk.type == ElementType::Hex8 ? solidAt : shellAt;
      for (int e = 0; e < blk.numElements(); ++e) at[blk.elementIds[size_t(e)]] = {int(b), e};
    }
    for (long long sid : contactSets) {
      const bool shell = s.shellSets.count(sid) > 0;
      if (!shell && !s.solidSets.count(sid)) continue;  // the contact names the missing set
      const Set& set = shell ? s.shellSets.at(sid) : s.solidSets.at(sid);
      SideSetData ss;
      ss.id = int(sid);
      while (sideIds.count(ss.id)) ++ss.id;  // a segment set has the id
      sideIds.insert(ss.id);
      ss.name = set.name;
      for (long long eid : set.ids) {
        const auto& at = shell ? shellAt : solidAt;
        const auto it = at.find(eid);
        if (it == at.end()) {
          s.errors.push_back(set.where + ": " + (shell ? "shell " : "solid ") +
                             std::to_string(eid) + " is not an element of the deck (" +
                             (shell ? "*ELEMENT_SHELL" : "*ELEMENT_SOLID") + ")");
          continue;
        }
        const auto [b, e] = it->second;
        if (shell) {
          ss.elements.push_back(blockBase[size_t(b)] + e), ss.sides.push_back(1);
          continue;
        }
        const MeshBlock& blk = mesh.blocks[size_t(b)];
        auto& count = faceCount[size_t(b)];
        if (count.empty())
          for (int q = 0; q < blk.numElements(); ++q)
            for (int k = 0; k < 6; ++k) ++count[hexFace(&blk.connectivity[size_t(q * 8)], k)];
        for (int k = 0; k < 6; ++k)
          if (count[hexFace(&blk.connectivity[size_t(e * 8)], k)] == 1)
            ss.elements.push_back(blockBase[size_t(b)] + e), ss.sides.push_back(k + 1);
      }
      if (ss.elements.empty()) {
        s.errors.push_back(set.where + ": the " + (shell ? "shell" : "solid") + " set " +
                           std::to_string(sid) + " has no " +
                           (shell ? "elements" : "faces on the exterior of its part") +
                           ": a contact surface needs faces");
        continue;
      }
      elementSetSide[sid] = ss.name;
      mesh.sideSets.push_back(std::move(ss));
    }
  }
  // Contacts: the slaves' kind chooses Shrike's contact.
  for (const ContactRec& c : s.contacts) {
    auto partsOf = [&](long long id, int typ, const char* role) {
      std::vector<long long> ids;
      if (typ == 3) {
        ids = {id};
      } else if (typ == 2) {
        const auto set = s.partSets.find(id);
        if (set == s.partSets.end())
          s.errors.push_back(c.where + ": " + role + " part set " + std::to_string(id) +
                             " is not defined (*SET_PART_LIST)");
        else
          ids = set->second.ids;
      }
      Teuchos::Array<std::string> names;
      for (long long pid : ids) {
        if (!partType.count(pid)) {
          if (partName.count(pid) || typ == 3)
            s.errors.push_back(
                c.where + ": " + role + " part " + std::to_string(pid) +
                (partName.count(pid) ? " has no elements" : " is not defined (*PART)"));
          continue;
        }
        names.push_back(partName[pid]);
      }
      return std::make_pair(ids, names);
    };
    const auto [slaveIds, slaves] = partsOf(c.ssid, c.sstyp, "slave");
    const auto [masterIds, masters] = partsOf(c.msid, c.mstyp, "master");
    int sph = 0, fe = 0;
    for (long long pid : slaveIds)
      if (partType.count(pid)) (partType[pid] == ElementType::Sphere ? sph : fe)++;
    for (long long pid : masterIds)
      if (partType.count(pid) && partType[pid] == ElementType::Sphere)
        s.errors.push_back(c.where + ": master part " + std::to_string(pid) +
                           " is SPH: the masters are FE parts' faces");
    if (sph > 0 && fe > 0) {
      s.errors.push_back(c.where +
                         ": the slaves mix SPH and FE parts: split the contact (Shrike's "
                         "'Particles to Surface' and 'Nodes to Surface')");
      continue;
    }
    Teuchos::ParameterList& cl = root.sublist("Contacts").sublist(c.name);
    const bool particles = sph > 0;
    cl.set("Type", std::string(particles ? "Particles to Surface" : "Nodes to Surface"));
    auto sideSet = [&](long long id, int typ, const char* role, const char* param) {
      const auto& names = typ == 0 ? sideSetName : elementSetSide;
      const auto n = names.find(id);
      if (n != names.end())
        cl.set(param, Teuchos::Array<std::string>(1, n->second));
      else if (typ == 0)
        s.errors.push_back(c.where + ": " + role + " segment set " + std::to_string(id) +
                           " is not defined (*SET_SEGMENT)");
      else if (!s.shellSets.count(id) && !s.solidSets.count(id))
        s.errors.push_back(c.where + ": " + role + " shell set " + std::to_string(id) +
                           " is not defined (*SET_SHELL_LIST, or *SET_SOLID)");
    };
    if (c.sstyp == 4) {
      const auto n = nodeSetName.find(c.ssid);
      if (n == nodeSetName.end())
        s.errors.push_back(c.where + ": slave node set " + std::to_string(c.ssid) +
                           " is not defined (*SET_NODE_LIST)");
      else
        cl.set("Slave Node Sets", Teuchos::Array<std::string>(1, n->second));
    } else if (c.sstyp == 0 || c.sstyp == 1) {
      sideSet(c.ssid, c.sstyp, "slave", "Slave Side Sets");
    } else {
      cl.set("Slave Parts", slaves);
    }
    if (c.mstyp == 0 || c.mstyp == 1)
      sideSet(c.msid, c.mstyp, "master", "Master Side Sets");
    else
      cl.set("Master Parts", masters);
    if (c.surfaceToSurface && !particles) cl.set("Symmetric", true);
    if (c.fs > 0) cl.set("Static Friction", c.fs);
    if (c.fd > 0) cl.set("Dynamic Friction", c.fd);
    if (c.dc > 0) cl.set("Decay Coefficient", c.dc);
    if (c.vdc > 0) cl.set("Damping", c.vdc / 100);
    if (c.sfs != 1) cl.set("Penalty Scale", 0.1 * c.sfs);  // LS-DYNA's SLSFAC 0.1 times SFS
    if (c.sofscl != 0.1) cl.set("Soft Scale", c.sofscl);
  }
  std::set<long long> curvesUsed;
  for (const auto& key : materialOrder) {
    const MaterialRec& m = s.materials.at(key.first);
    Teuchos::ParameterList& ml = mats.sublist(materialNames[key]);
    ml.set("Type", m.type);
    for (const auto& [k, v] : m.values) ml.set(k, v);
    if (m.type == "Piecewise-Linear Plastic") {
      // The hardening curve, checked here so that its errors name the deck.
      std::vector<double> ep = m.hardeningStrains, sy = m.hardeningStresses;
      if (m.hardeningCurve > 0) {
        curvesUsed.insert(m.hardeningCurve);
        const auto cv = s.curves.find(m.hardeningCurve);
        if (cv == s.curves.end()) {
          s.errors.push_back(m.curveWhere + ": curve " + std::to_string(m.hardeningCurve) +
                             " is not defined (*DEFINE_CURVE)");
          continue;
        }
        ep = cv->second.x, sy = cv->second.y;
      }
      std::string bad;
      if (ep.size() < 2 || ep.size() > 64)
        bad = "it has " + std::to_string(ep.size()) + " points (2 to 64)";
      else if (ep[0] != 0)
        bad = "its first plastic strain is " + number(ep[0]) + ", not 0";
      for (size_t k = 1; k < ep.size() && bad.empty(); ++k) {
        if (!(ep[k] > ep[k - 1]))
          bad = "its plastic strains do not increase (point " + std::to_string(k + 1) + ")";
        else if (sy[k] < sy[k - 1])
          bad = "its yield stress falls at point " + std::to_string(k + 1) +
                " (softening is not supported)";
      }
      for (size_t k = 0; k < sy.size() && bad.empty(); ++k)
        if (!(sy[k] > 0))
          bad = "its yield stress at point " + std::to_string(k + 1) + " is not positive";
      if (!bad.empty()) {
        s.errors.push_back(m.curveWhere + ": the hardening curve cannot be used: " + bad);
        continue;
      }
      ml.set("Plastic Strains", Teuchos::Array<double>(ep.begin(), ep.end()));
      ml.set("Yield Stresses", Teuchos::Array<double>(sy.begin(), sy.end()));
    }
    const auto e = key.second > 0 ? s.eos.find(key.second) : s.eos.end();
    if (e != s.eos.end() && m.type != "Rigid") {
      Teuchos::ParameterList& el = ml.sublist("EOS");
      el.set("Type", e->second.type);
      for (const auto& [k, v] : e->second.values) el.set(k, v);
      for (const auto& [k, v] : e->second.tables)
        el.set(k, Teuchos::Array<double>(v.begin(), v.end()));
      if ((e->second.type == "Mie-Gruneisen" || e->second.type == "Tabulated") && e->second.e0 != 0)
        el.set("E0", e->second.e0 / m.density);
    }
    if (m.type == "Johnson-Cook" && !m.elasticGiven) {
      // E and PR from G and the EOS's bulk modulus K: E = 9KG/(3K+G), nu = (3K-2G)/(2(3K+G)).
      if (e == s.eos.end()) {
        s.errors.push_back(m.where +
                           ": E is blank and the part has no EOS: Shrike needs E and PR "
                           "(or an EOS whose bulk modulus gives them with G)");
        continue;
      }
      const double K = e->second.bulkModulus(m.density);
      const double G = m.shearModulus;
      ml.set("Young's Modulus", 9 * K * G / (3 * K + G));
      ml.set("Poisson's Ratio", (3 * K - 2 * G) / (2 * (3 * K + G)));
    }
  }
  for (const auto& r : s.prescribed) {
    curvesUsed.insert(r.lcid);
    const auto q = std::find_if(s.parts.begin(), s.parts.end(),
                                [&](const PartRec& x) { return x.pid == r.pid; });
    if (q == s.parts.end())
      s.errors.push_back(r.where + ": part " + std::to_string(r.pid) + " is not defined (*PART)");
    else if (s.materials.count(q->mid) && s.materials.at(q->mid).type != "Rigid")
      s.errors.push_back(r.where + ": part " + std::to_string(r.pid) +
                         " is not rigid (*MAT_RIGID): Shrike prescribes the motion of rigid "
                         "parts only");
  }
  for (const auto& [id, curve] : s.curves)
    if (!curvesUsed.count(id))
      s.warnings.push_back(curve.where + ": curve " + std::to_string(id) +
                           " is not used by any keyword Shrike reads (ignored)");
  root.sublist("Time").set("End Time", s.endTime);
  if (s.timeStepScale > 0) root.sublist("Time").set("Time Step Scale", s.timeStepScale);
  for (const auto& [k, v] : s.feOptions) root.sublist("FE").set(k, v);
  // Bulk viscosity: only when it is not Shrike's default (which is LS-DYNA's).
  if (!feQ.empty() && feQ.begin()->first != std::make_pair(1.5, 0.06)) {
    root.sublist("FE").set("Bulk Viscosity Quadratic", feQ.begin()->first.first);
    root.sublist("FE").set("Bulk Viscosity Linear", feQ.begin()->first.second);
  }
  if (!s.sphForm.empty()) root.sublist("SPH").set("Form", s.sphForm);
  if (!sphQ.empty()) {
    // LS-DYNA's SPH takes Q1 and Q2 as its Monaghan viscosity's quadratic and linear
    // coefficients (the names say which; LS-DYNA's manual recommends Q1 = Q2 = 1 for SPH).
    const auto [q1, q2] = sphQ.begin()->first;
    root.sublist("SPH").set("Linear Viscosity", q2);
    root.sublist("SPH").set("Quadratic Viscosity", q1);
    s.warnings.push_back(
        "the SPH artificial viscosity is Monaghan's with the quadratic "
        "coefficient b = Q1 = " +
        number(q1) + " and the linear a = Q2 = " + number(q2) +
        (s.bulkWhere.empty() && sphQ.begin()->first == std::make_pair(1.5, 0.06)
             ? " (LS-DYNA's defaults: no *CONTROL_BULK_VISCOSITY)"
             : "") +
        "; Shrike's own defaults are b = 2, a = 1 (theory.md eq. 17)");
  }
  if (s.plotInterval > 0) root.sublist("Output").set("Interval", s.plotInterval);
  double history = s.historyInterval;
  if (s.forceInterval > 0 && (history <= 0 || s.forceInterval < history)) {
    if (history > 0)
      s.warnings.push_back("*DATABASE_RCFORC's DT " + number(s.forceInterval) +
                           " is below *DATABASE_GLSTAT's " + number(history) +
                           ": Shrike's one time history is written at the smaller");
    history = s.forceInterval;
  }
  if (history > 0) root.sublist("Output").set("History Interval", history);

  if (!s.errors.empty()) {
    std::string msg =
        "keyword deck '" + deckFile + "': " + std::to_string(s.errors.size()) + " problem(s):";
    for (const auto& e : s.errors) msg += "\n  " + e;
    throw InputError(msg);
  }
  std::ostringstream xml;
  Teuchos::writeParameterListToXmlOStream(root, xml);
  // Teuchos' bookkeeping attributes (ids, used flags, empty doc strings, the validator list)
  // mean nothing to a reader of the input: left out, as in the inputs written by hand.
  out.xml = std::regex_replace(
      xml.str(), std::regex(R"( (docString=""|id="[0-9]+"|isDefault="false"|isUsed="true"))"), "");
  out.xml = std::regex_replace(out.xml, std::regex(R"(\n *<Validators/>)"), "");
  out.warnings = s.warnings;
  return out;
}

bool isKeywordDeck(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = char(std::tolower((unsigned char)c));
  return ext == ".k" || ext == ".key" || ext == ".dyn" || ext == ".kw";
}

std::string writeImportedDeck(const std::string& deckFile, const std::string& prefix,
                              bool ignoreUnknown) {
  ImportOptions o;
  o.ignoreUnknown = ignoreUnknown;
  o.meshFile = std::filesystem::path(prefix + ".e").filename().string();
  const ImportedDeck d = importKeywordDeck(deckFile, o);
  for (const auto& w : d.warnings) std::printf("warning: %s\n", w.c_str());
  const std::filesystem::path dir = std::filesystem::path(prefix).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("cannot create the directory '" + dir.string() + "': " + ec.message());
  if (d.nodal.empty()) {
    writeExodusMesh(prefix + ".e", d.mesh);
  } else {
    ExodusLayout layout;
    layout.nodal = d.nodalNames;
    ExodusWriter w(prefix + ".e", d.mesh, layout);
    w.writeStep(0.0, d.nodal, {}, {});
  }
  const std::string xml = prefix + ".xml";
  std::ofstream f(xml);
  f << d.xml;
  if (!f.good()) throw InputError("cannot write '" + xml + "'");
  return xml;
}

}  // namespace shrike

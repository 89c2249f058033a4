#include "core/io/LsDynaImport.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>

#include <algorithm>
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

namespace shrike {

namespace {

struct Elem {
  long long id = 0, pid = 0;
  std::vector<long long> nodes;
  double mass = 0;  // SPH
  std::string where;
};

struct PartRec {
  long long pid = 0, secid = 0, mid = 0;
  std::string title, where;
};

struct Section {
  std::string kind;  // "SOLID", "SHELL", "SPH"
  double cslh = 1.2, hmin = 0.2, hmax = 2.0, thickness = 0;
  int nip = 2;
  std::string where;
};

struct MaterialRec {
  std::string type;  // Shrike's material Type
  std::string title, where;
  std::vector<std::pair<std::string, double>> values;  // Shrike parameter -> value
  double density = 0;
  std::string rigidMotion;  // Rigid: "Prescribed" (fixed) or "Free"
};

struct VelocityGeneration {
  long long id = 0;
  int styp = 0;
  double omega = 0, v[3] = {0, 0, 0}, c[3] = {0, 0, 0}, n[3] = {0, 0, 0};
  std::string where;
};

struct State {
  const Deck* deck = nullptr;
  std::vector<std::string> errors, warnings;
  std::vector<long long> nodeIds;
  std::vector<double> x, y, z;
  std::unordered_map<long long, int> nodeIndex;
  std::vector<Elem> solids, shells, sph;
  std::vector<PartRec> parts;
  std::map<long long, Section> sections;
  std::map<long long, MaterialRec> materials;
  std::vector<VelocityGeneration> velocities;
  struct Set {
    std::string name, where;
    std::vector<long long> ids;
  };
  std::map<long long, Set> nodeSets, partSets;
  struct Spc {
    long long set = 0;  // node set id
    bool dof[6] = {false, false, false, false, false, false};
    std::string where;
  };
  std::vector<Spc> spcs;
  double endTime = -1, plotInterval = 0, historyInterval = 0;
  std::string endWhere;
  std::string title;  // the _TITLE card of the keyword being read (sanitized)
};

using Handler = std::function<void(State&, const DeckKeyword&, size_t first)>;

// A field Shrike has no counterpart for: an error when it holds anything but its default.
void unsupported(State& s, const DeckCard& c, int i, double def, const std::string& why) {
  if (c.blank(i)) return;
  if (c.real(i, def) == def) return;
  s.errors.push_back(c.where(i) + ": given, but Shrike has no counterpart (" + why + ")");
}

void nodes(State& s, const DeckKeyword& k, size_t first) {
  for (size_t i = first; i < k.cards.size(); ++i) {
    const DeckCard c(*s.deck, k, i, {8, 16, 16, 16, 8, 8}, {"NID", "X", "Y", "Z", "TC", "RC"});
    const long long id = c.integer(0, 0);
    if (id <= 0) c.fail(0, "a node id must be a positive integer");
    if (s.nodeIndex.count(id)) c.fail(0, "node " + std::to_string(id) + " is defined twice");
    s.nodeIndex[id] = int(s.nodeIds.size());
    s.nodeIds.push_back(id);
    s.x.push_back(c.real(1, 0)), s.y.push_back(c.real(2, 0)), s.z.push_back(c.real(3, 0));
    unsupported(s, c, 4, 0, "translational constraints: use a Velocity condition");
    unsupported(s, c, 5, 0, "rotational constraints");
  }
}

void elements(State& s, const DeckKeyword& k, size_t first, int nodesPer, std::vector<Elem>& out) {
  std::vector<int> w(size_t(2 + nodesPer), 8);
  std::vector<std::string> names = {"EID", "PID"};
  for (int a = 1; a <= nodesPer; ++a) names.push_back("N" + std::to_string(a));
  if (nodesPer == 4)  // shells: N5-N8 (mid-side nodes) must stay blank
    for (int a = 5; a <= 8; ++a) w.push_back(8), names.push_back("N" + std::to_string(a));
  for (size_t i = first; i < k.cards.size(); ++i) {
    const DeckCard c(*s.deck, k, i, w, names);
    Elem e;
    e.id = c.integer(0, 0), e.pid = c.integer(1, 0);
    e.where = c.where(1);
    if (e.id <= 0) c.fail(0, "an element id must be a positive integer");
    if (e.pid <= 0) c.fail(1, "a part id must be a positive integer");
    for (int a = 0; a < nodesPer; ++a) {
      const long long n = c.integer(2 + a, 0);
      if (n <= 0)
        c.fail(2 + a, "a node id must be a positive integer (the element needs " +
                          std::to_string(nodesPer) + " nodes)");
      e.nodes.push_back(n);
    }
    for (int a = nodesPer; a < int(w.size()) - 2; ++a)
      if (!c.blank(2 + a) && c.integer(2 + a, 0) != 0)
        c.fail(2 + a, "higher-order shells are not supported (4-node SHELL4 only)");
    if (nodesPer == 4 && e.nodes[2] == e.nodes[3])
      c.fail(5, "a triangle (N3 = N4) is not supported: Shrike's shells are 4-node quads");
    out.push_back(std::move(e));
  }
}

void sphElements(State& s, const DeckKeyword& k, size_t first) {
  for (size_t i = first; i < k.cards.size(); ++i) {
    const DeckCard c(*s.deck, k, i, {8, 8, 16}, {"NID", "PID", "MASS"});
    Elem e;
    e.id = c.integer(0, 0), e.pid = c.integer(1, 0), e.mass = c.real(2, 0);
    e.where = c.where(1);
    if (e.id <= 0) c.fail(0, "a node id must be a positive integer");
    if (e.pid <= 0) c.fail(1, "a part id must be a positive integer");
    if (!(e.mass > 0)) c.fail(2, "a particle's mass must be positive");
    e.nodes = {e.id};
    s.sph.push_back(std::move(e));
  }
}

void parts(State& s, const DeckKeyword& k, size_t first) {
  if ((k.cards.size() - first) % 2 != 0)
    throw InputError(k.where() + ": " + std::to_string(k.cards.size() - first) +
                     " card(s): each part has two (its heading, then PID SECID MID ...)");
  for (size_t i = first; i < k.cards.size(); i += 2) {
    PartRec p;
    std::string t = k.cards[i].text;
    while (!t.empty() && std::isspace((unsigned char)t.back())) t.pop_back();
    size_t a = 0;
    while (a < t.size() && std::isspace((unsigned char)t[a])) ++a;
    p.title = t.substr(a);
    const DeckCard c(*s.deck, k, i + 1, {10, 10, 10, 10, 10, 10, 10, 10},
                     {"PID", "SECID", "MID", "EOSID", "HGID", "GRAV", "ADPOPT", "TMID"});
    p.pid = c.integer(0, 0), p.secid = c.integer(1, 0), p.mid = c.integer(2, 0);
    p.where = c.where(0);
    if (p.pid <= 0) c.fail(0, "a part id must be a positive integer");
    for (const auto& q : s.parts)
      if (q.pid == p.pid) c.fail(0, "part " + std::to_string(p.pid) + " is defined twice");
    unsupported(s, c, 3, 0, "equations of state are not imported yet");
    unsupported(s, c, 4, 0, "*HOURGLASS is not imported yet: the part keeps Shrike's default");
    unsupported(s, c, 5, 0, "gravity initialisation");
    unsupported(s, c, 6, 0, "adaptivity");
    unsupported(s, c, 7, 0, "thermal materials");
    s.parts.push_back(p);
  }
}

// A section's ELFORM, which must be Shrike's element (0: the default); then the section
// stored under its SECID (positive, once).
void checkElform(const DeckCard& c, long long want, const std::string& element) {
  const long long elform = c.integer(1, want);
  if (elform != want && elform != 0)
    c.fail(1, "ELFORM = " + std::to_string(elform) + " is not supported: Shrike's " + element +
                  ", ELFORM = " + std::to_string(want));
}

void addSection(State& s, const DeckCard& c, Section sec) {
  const long long id = c.integer(0, 0);
  if (id <= 0) c.fail(0, "a section id must be a positive integer");
  if (s.sections.count(id)) c.fail(0, "section " + std::to_string(id) + " is defined twice");
  sec.where = c.where(0);
  s.sections[id] = sec;
}

void sectionSolid(State& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10}, {"SECID", "ELFORM", "AET"});
  Section sec;
  sec.kind = "SOLID";
  checkElform(c, 1, "hex8 is the one-point element");
  unsupported(s, c, 2, 0, "ambient element types");
  addSection(s, c, sec);
}

void sectionShell(State& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10, 10, 10, 10, 10},
                   {"SECID", "ELFORM", "SHRF", "NIP", "PROPT", "QR/IRID", "ICOMP", "SETYP"});
  Section sec;
  sec.kind = "SHELL";
  checkElform(c, 2, "shell is Belytschko-Lin-Tsay");
  unsupported(s, c, 2, 1.0, "the shear factor is fixed at 5/6");
  sec.nip = int(c.integer(3, 2));
  if (sec.nip < 1 || sec.nip > 10) c.fail(3, "NIP must be 1 to 10");
  unsupported(s, c, 4, 1, "printout options");
  unsupported(s, c, 5, 0, "other quadrature rules");
  unsupported(s, c, 6, 0, "composites");
  unsupported(s, c, 7, 1, "other shell geometries");
  const DeckCard t(*s.deck, k, first + 1, {10, 10, 10, 10, 10, 10, 10, 10},
                   {"T1", "T2", "T3", "T4", "NLOC", "MAREA", "IDOF", "EDGSET"});
  sec.thickness = t.real(0, 0);
  if (!(sec.thickness > 0)) t.fail(0, "the shell thickness must be positive");
  for (int a = 1; a < 4; ++a)
    if (!t.blank(a) && t.real(a, sec.thickness) != sec.thickness)
      t.fail(a, "thicknesses that vary over the element are not supported (T1 = T2 = T3 = T4)");
  for (int a = 4; a < 8; ++a) unsupported(s, t, a, 0, "shell offsets and extra mass");
  addSection(s, c, sec);
}

void sectionSph(State& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10, 10, 10, 10, 10},
                   {"SECID", "CSLH", "HMIN", "HMAX", "SPHINI", "DEATH", "START", "SPHKERN"});
  Section sec;
  sec.kind = "SPH";
  sec.cslh = c.real(1, 1.2), sec.hmin = c.real(2, 0.2), sec.hmax = c.real(3, 2.0);
  unsupported(s, c, 4, 0, "h0 is CSLH x the particle's spacing");
  unsupported(s, c, 5, 1e20, "particles live to the end");
  unsupported(s, c, 6, 0, "particles live from the start");
  unsupported(s, c, 7, 0, "Shrike's kernel is the cubic spline");
  addSection(s, c, sec);
}

MaterialRec& material(State& s, const DeckCard& c, const std::string& type) {
  const long long mid = c.integer(0, 0);
  if (mid <= 0) c.fail(0, "a material id must be a positive integer");
  if (s.materials.count(mid)) c.fail(0, "material " + std::to_string(mid) + " is defined twice");
  MaterialRec& m = s.materials[mid];
  m.type = type, m.where = c.where(0), m.title = s.title;
  m.density = c.real(1, 0);
  if (!(m.density > 0)) c.fail(1, "the density RO must be positive");
  m.values.emplace_back("Density", m.density);
  return m;
}

void matElastic(State& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10, 10, 10, 10},
                   {"MID", "RO", "E", "PR", "DA", "DB", "K"});
  MaterialRec& m = material(s, c, "Elastic");
  m.values.emplace_back("Young's Modulus", c.real(2, 0));
  m.values.emplace_back("Poisson's Ratio", c.real(3, 0));
  unsupported(s, c, 4, 0, "axial damping (beams)");
  unsupported(s, c, 5, 0, "bending damping (beams)");
  unsupported(s, c, 6, 0, "the bulk modulus follows from E and PR");
}

void matPlasticKinematic(State& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10, 10, 10, 10},
                   {"MID", "RO", "E", "PR", "SIGY", "ETAN", "BETA"});
  MaterialRec& m = material(s, c, "Elastic-Plastic");
  m.values.emplace_back("Young's Modulus", c.real(2, 0));
  m.values.emplace_back("Poisson's Ratio", c.real(3, 0));
  m.values.emplace_back("Yield Stress", c.real(4, 0));
  m.values.emplace_back("Tangent Modulus", c.real(5, 0));
  const double beta = c.real(6, 0);
  if (beta != 1)
    c.fail(6, "BETA = " + std::to_string(beta) +
                  ": Shrike's J2 plasticity hardens isotropically, BETA = 1 (kinematic "
                  "hardening, BETA < 1, is not supported)");
  if (first + 1 < k.cards.size()) {
    const DeckCard d(*s.deck, k, first + 1, {10, 10, 10, 10}, {"SRC", "SRP", "FS", "VP"});
    unsupported(s, d, 0, 0, "Cowper-Symonds strain-rate scaling");
    unsupported(s, d, 1, 0, "Cowper-Symonds strain-rate scaling");
    if (!d.blank(2) && d.real(2, 0) > 0)
      m.values.emplace_back("Erosion Plastic Strain", d.real(2, 0));
    unsupported(s, d, 3, 0, "viscoplastic rate formulation");
  }
}

void termination(State& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10, 10, 10},
                   {"ENDTIM", "ENDCYC", "DTMIN", "ENDENG", "ENDMAS", "NOSOL"});
  s.endTime = c.real(0, 0), s.endWhere = c.where(0);
  if (!(s.endTime > 0)) c.fail(0, "the end time must be positive");
  unsupported(s, c, 1, 0, "a step limit");
  unsupported(s, c, 2, 0, "a time-step floor relative to the first step");
  unsupported(s, c, 3, 0, "an energy-change stop");
  unsupported(s, c, 4, 0, "a mass-change stop");
  unsupported(s, c, 5, 0, "a run without solution");
}

void d3plot(State& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10, 10},
                   {"DT", "LCDT", "BEAM", "NPLTC", "PSETID"});
  s.plotInterval = c.real(0, 0);
  if (s.plotInterval < 0) c.fail(0, "the output interval must not be negative");
  for (int a = 1; a < 5; ++a) unsupported(s, c, a, 0, "output curves, beams and part sets");
}

void velocityGeneration(State& s, const DeckKeyword& k, size_t first) {
  for (size_t i = first; i < k.cards.size(); i += 2) {
    const DeckCard c(*s.deck, k, i, {10, 10, 10, 10, 10, 10, 10, 10},
                     {"ID", "STYP", "OMEGA", "VX", "VY", "VZ", "IVATN", "ICID"});
    VelocityGeneration g;
    g.id = c.integer(0, 0), g.styp = int(c.integer(1, 0)), g.omega = c.real(2, 0);
    g.where = c.where(0);
    for (int d = 0; d < 3; ++d) g.v[d] = c.real(3 + d, 0);
    if (g.styp != 1 && g.styp != 2)
      c.fail(1, "STYP = " + std::to_string(g.styp) +
                    " is not supported yet: STYP = 1 (ID is a *SET_PART) or 2 (ID is a part id)");
    unsupported(s, c, 6, 0, "slave-part velocities");
    unsupported(s, c, 7, 0, "local coordinate systems");
    const DeckCard d(*s.deck, k, i + 1, {10, 10, 10, 10, 10, 10, 10, 10},
                     {"XC", "YC", "ZC", "NX", "NY", "NZ", "PHASE", "IRIGID"});
    for (int a = 0; a < 3; ++a) g.c[a] = d.real(a, 0), g.n[a] = d.real(3 + a, 0);
    const double ln = std::sqrt(g.n[0] * g.n[0] + g.n[1] * g.n[1] + g.n[2] * g.n[2]);
    if (g.omega != 0 && !(ln > 0)) d.fail(3, "OMEGA is given but the axis NX, NY, NZ is zero");
    for (auto& a : g.n) a = ln > 0 ? a / ln : 0.0;
    unsupported(s, d, 6, 0, "a phased initialisation");
    unsupported(s, d, 7, 0, "rigid-body overrides");
    s.velocities.push_back(g);
  }
}

// *SET_NODE_LIST / *SET_PART_LIST: SID (DA1-DA4: 0) then ids, 8 a card (0 or blank: none).
void setList(State& s, const DeckKeyword& k, size_t first, std::map<long long, State::Set>& sets,
             const std::string& what) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10, 10, 10},
                   {"SID", "DA1", "DA2", "DA3", "DA4", "SOLVER"});
  const long long sid = c.integer(0, 0);
  if (sid <= 0) c.fail(0, "a set id must be a positive integer");
  if (sets.count(sid)) c.fail(0, what + " set " + std::to_string(sid) + " is defined twice");
  for (int a = 1; a < 5; ++a) unsupported(s, c, a, 0, "set attributes");
  State::Set set;
  set.name = s.title.empty() ? what + "_set_" + std::to_string(sid) : s.title;
  set.where = c.where(0);
  for (size_t i = first + 1; i < k.cards.size(); ++i) {
    const DeckCard d(*s.deck, k, i, std::vector<int>(8, 10),
                     {"ID1", "ID2", "ID3", "ID4", "ID5", "ID6", "ID7", "ID8"});
    for (int a = 0; a < 8; ++a) {
      const long long id = d.integer(a, 0);
      if (id < 0) d.fail(a, "an id must be positive");
      if (id > 0) set.ids.push_back(id);
    }
  }
  sets[sid] = set;
}

// *BOUNDARY_SPC_SET (NSID) / *BOUNDARY_SPC_NODE (NID): CID (0), DOFX ... DOFRZ (0 or 1).
void spc(State& s, const DeckKeyword& k, size_t first, bool node) {
  for (size_t i = first; i < k.cards.size(); ++i) {
    const DeckCard c(
        *s.deck, k, i, std::vector<int>(8, 10),
        {node ? "NID" : "NSID", "CID", "DOFX", "DOFY", "DOFZ", "DOFRX", "DOFRY", "DOFRZ"});
    State::Spc b;
    b.where = c.where(0);
    const long long id = c.integer(0, 0);
    if (id <= 0)
      c.fail(0, std::string("a ") + (node ? "node" : "node set") + " id must be positive");
    unsupported(s, c, 1, 0, "local coordinate systems");
    for (int d = 0; d < 6; ++d) {
      const long long f = c.integer(2 + d, 0);
      if (f != 0 && f != 1) c.fail(2 + d, "a constraint flag is 0 (free) or 1 (fixed)");
      b.dof[d] = f == 1;
    }
    if (node) {
      // One node: a set of its own.
      State::Set set;
      set.name = "spc_node_" + std::to_string(id);
      set.where = b.where;
      set.ids = {id};
      long long sid = -id;  // negative keys: the generated sets, apart from the deck's
      s.nodeSets[sid] = set;
      b.set = sid;
    } else {
      b.set = id;
    }
    s.spcs.push_back(b);
  }
}

void glstat(State& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10}, {"DT", "BINARY", "LCUR", "IOOPT"});
  s.historyInterval = c.real(0, 0);
  if (s.historyInterval < 0) c.fail(0, "the history interval must not be negative");
  unsupported(s, c, 2, 0, "output curves");
  unsupported(s, c, 3, 0, "output curve options");
}

// *MAT_RIGID: MID RO E PR (N COUPLE M ALIAS: 0); CMO CON1 CON2: none (free) or all fixed.
void matRigid(State& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, std::vector<int>(8, 10),
                   {"MID", "RO", "E", "PR", "N", "COUPLE", "M", "ALIAS"});
  MaterialRec& m = material(s, c, "Rigid");
  if (!c.blank(2)) m.values.emplace_back("Young's Modulus", c.real(2, 0));
  if (!c.blank(3)) m.values.emplace_back("Poisson's Ratio", c.real(3, 0));
  for (int a = 4; a < 7; ++a) unsupported(s, c, a, 0, "coupling with other codes");
  m.rigidMotion = "Free";
  if (first + 1 < k.cards.size()) {
    const DeckCard d(*s.deck, k, first + 1, {10, 10, 10}, {"CMO", "CON1", "CON2"});
    const double cmo = d.real(0, 0);
    const long long con1 = d.integer(1, 0), con2 = d.integer(2, 0);
    if (cmo == 1 && con1 == 7 && con2 == 7)
      m.rigidMotion = "Prescribed";  // fixed in space
    else if (cmo != 0 || con1 != 0 || con2 != 0)
      d.fail(0, "CMO = " + std::to_string(cmo) + ", CON1 = " + std::to_string(con1) +
                    ", CON2 = " + std::to_string(con2) +
                    ": only a free rigid body (CMO = 0) or one fixed in space (CMO = 1, CON1 = 7, "
                    "CON2 = 7) is supported");
  }
  if (first + 2 < k.cards.size())
    throw InputError(k.where() + ": card 3 (local constraints or alias) is not supported");
}

const std::vector<std::pair<ImportedKeyword, Handler>>& handlers() {
  static const std::vector<std::pair<ImportedKeyword, Handler>> h = {
      {{"KEYWORD", "long=y or long=s", "the deck's format"},
       [](State&, const DeckKeyword&, size_t) {}},
      {{"COMMENT", "", "nothing"}, [](State&, const DeckKeyword&, size_t) {}},
      {{"NODE", "NID X Y Z (TC RC: 0)", "the mesh's nodes, ids kept"}, nodes},
      {{"ELEMENT_SOLID", "EID PID N1-N8", "HEX8 elements of block PID"},
       [](State& s, const DeckKeyword& k, size_t f) { elements(s, k, f, 8, s.solids); }},
      {{"ELEMENT_SHELL", "EID PID N1-N4", "SHELL4 elements of block PID"},
       [](State& s, const DeckKeyword& k, size_t f) { elements(s, k, f, 4, s.shells); }},
      {{"ELEMENT_SPH", "NID PID MASS", "particles of SPHERE block PID (volume MASS / RO)"},
       sphElements},
      {{"PART", "heading; PID SECID MID", "a part (Solid, Shell or SPH by its section)"}, parts},
      {{"SECTION_SOLID", "SECID ELFORM (1)", "Solid parts"}, sectionSolid},
      {{"SECTION_SHELL", "SECID ELFORM (2) NIP; T1 (= T2 = T3 = T4)",
        "Shell parts: 'Integration Points', 'Thickness'"},
       sectionShell},
      {{"SECTION_SPH", "SECID CSLH HMIN HMAX", "SPH parts: CSLH, HMIN, HMAX"}, sectionSph},
      {{"MAT_ELASTIC", "MID RO E PR", "Type Elastic (also *MAT_001)"}, matElastic},
      {{"MAT_PLASTIC_KINEMATIC", "MID RO E PR SIGY ETAN BETA (1); FS",
        "Type Elastic-Plastic, FS as 'Erosion Plastic Strain' (also *MAT_003)"},
       matPlasticKinematic},
      {{"MAT_RIGID", "MID RO E PR; CMO CON1 CON2 (0 0 0: free; 1 7 7: fixed)",
        "Type Rigid, its part's 'Rigid Body' Motion Free or Prescribed at rest (also *MAT_020)"},
       matRigid},
      {{"SET_NODE_LIST", "SID; NID1-NID8 ...", "a node set of the mesh (id SID)"},
       [](State& s, const DeckKeyword& k, size_t f) { setList(s, k, f, s.nodeSets, "node"); }},
      {{"SET_PART_LIST", "SID; PID1-PID8 ...", "a part set (for STYP = 1)"},
       [](State& s, const DeckKeyword& k, size_t f) { setList(s, k, f, s.partSets, "part"); }},
      {{"BOUNDARY_SPC_SET", "NSID CID (0) DOFX DOFY DOFZ DOFRX DOFRY DOFRZ",
        "a 'Velocity' condition fixing those components of the set"},
       [](State& s, const DeckKeyword& k, size_t f) { spc(s, k, f, false); }},
      {{"BOUNDARY_SPC_NODE", "NID CID (0) DOFX DOFY DOFZ DOFRX DOFRY DOFRZ",
        "a 'Velocity' condition on a node set of that node"},
       [](State& s, const DeckKeyword& k, size_t f) { spc(s, k, f, true); }},
      {{"CONTROL_TERMINATION", "ENDTIM", "Time/End Time"}, termination},
      {{"DATABASE_GLSTAT", "DT", "Output/History Interval"}, glstat},
      {{"DATABASE_BINARY_D3PLOT", "DT", "Output/Interval"}, d3plot},
      {{"INITIAL_VELOCITY_GENERATION", "ID STYP (2) OMEGA VX VY VZ; XC YC ZC NX NY NZ",
        "the part's 'Initial Velocity' and rotation"},
       velocityGeneration},
  };
  return h;
}

const Handler* handlerFor(const std::string& name) {
  static const std::map<std::string, std::string> aliases = {
      {"MAT_001", "MAT_ELASTIC"}, {"MAT_003", "MAT_PLASTIC_KINEMATIC"}, {"MAT_020", "MAT_RIGID"}};
  const auto a = aliases.find(name);
  const std::string key = a == aliases.end() ? name : a->second;
  for (const auto& [k, h] : handlers())
    if (k.keyword == key) return &h;
  return nullptr;
}

std::string sanitized(const std::string& title) {
  std::string s;
  for (char c : title) s += std::isalnum((unsigned char)c) || c == '-' ? c : '_';
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s;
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
    for (const auto& [k, h] : handlers()) l.push_back(k);
    return l;
  }();
  return list;
}

ImportedDeck importKeywordDeck(const std::string& deckFile, const ImportOptions& options) {
  const Deck deck = readKeywordDeck(deckFile);
  State s;
  s.deck = &deck;
  for (const auto& k : deck.keywords) {
    std::string name = k.name;
    size_t first = 0;
    std::string title;
    const std::string suffix = "_TITLE";
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      name = name.substr(0, name.size() - suffix.size());
      if (k.cards.empty())
        throw InputError(k.where() + ": the _TITLE variant needs its title card");
      first = 1;
      title = k.cards[0].text;
    }
    const Handler* h = handlerFor(name);
    if (!h) {
      (options.ignoreUnknown ? s.warnings : s.errors)
          .push_back(k.where() + ": not understood" + (options.ignoreUnknown ? " (ignored)" : ""));
      continue;
    }
    s.title = sanitized(title);
    // A malformed card stops its keyword; the others are still read, so that one run lists
    // every problem.
    try {
      (*h)(s, k, first);
    } catch (const InputError& e) {
      s.errors.push_back(e.what());
    }
  }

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
  std::set<long long> materialsUsed;
  MeshData& mesh = out.mesh;
  mesh.title = root.get<std::string>("Title").substr(0, 80);
  mesh.x = s.x, mesh.y = s.y, mesh.z = s.z;
  mesh.nodeIds.assign(s.nodeIds.begin(), s.nodeIds.end());
  auto materialName = [&](long long mid) {
    const MaterialRec& m = s.materials.at(mid);
    return m.title.empty() ? "mat_" + std::to_string(mid) : m.title;
  };
  // Whether a velocity generation applies to part pid (STYP 2: its id; STYP 1: its part set).
  auto inGeneration = [&](const VelocityGeneration& g, long long pid) {
    if (g.styp == 2) return g.id == pid;
    const auto set = s.partSets.find(g.id);
    return set != s.partSets.end() &&
           std::find(set->second.ids.begin(), set->second.ids.end(), pid) != set->second.ids.end();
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
    if (sec == s.sections.end() || mat == s.materials.end()) continue;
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
    const std::string name = partName[p.pid];
    MeshBlock blk;
    blk.id = int(p.pid), blk.name = name, blk.type = t;
    for (const Elem* e : b->second.elems) {
      blk.elementIds.push_back(e->id);
      for (long long n : e->nodes)
        blk.connectivity.push_back(s.nodeIndex.count(n) ? s.nodeIndex[n] : 0);
      if (t == ElementType::Sphere) {
        const double vol = e->mass / mat->second.density;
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
    pl.set("Material", materialName(p.mid));
    pl.set("Block", name);
    materialsUsed.insert(p.mid);
    if (t == ElementType::Shell4) {
      pl.set("Thickness", sec->second.thickness);
      pl.set("Integration Points", sec->second.nip);
    }
    if (t == ElementType::Sphere) {
      pl.set("CSLH", sec->second.cslh);
      pl.set("HMIN", sec->second.hmin);
      pl.set("HMAX", sec->second.hmax);
    }
    const MaterialRec& mr = mat->second;
    if (mr.type == "Rigid") pl.sublist("Rigid Body").set("Motion", mr.rigidMotion);
    for (const auto& g : s.velocities) {
      if (!inGeneration(g, p.pid)) continue;
      if (mr.type == "Rigid" && mr.rigidMotion == "Prescribed") {
        s.errors.push_back(g.where + ": part " + std::to_string(p.pid) +
                           " is a rigid body fixed in space (its *MAT_RIGID's CMO, CON1, CON2): "
                           "it cannot have an initial velocity");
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
    for (const auto& [sid, set] : s.nodeSets)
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
                             " of the set is not "
                             "defined (*NODE)");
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
    const State::Spc& b = s.spcs[k];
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
  for (long long mid : materialsUsed) {
    const MaterialRec& m = s.materials.at(mid);
    Teuchos::ParameterList& ml = mats.sublist(materialName(mid));
    ml.set("Type", m.type);
    for (const auto& [k, v] : m.values) ml.set(k, v);
  }
  root.sublist("Time").set("End Time", s.endTime);
  if (s.plotInterval > 0) root.sublist("Output").set("Interval", s.plotInterval);
  if (s.historyInterval > 0) root.sublist("Output").set("History Interval", s.historyInterval);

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
  writeExodusMesh(prefix + ".e", d.mesh);
  const std::string xml = prefix + ".xml";
  std::ofstream f(xml);
  f << d.xml;
  if (!f.good()) throw InputError("cannot write '" + xml + "'");
  return xml;
}

}  // namespace shrike

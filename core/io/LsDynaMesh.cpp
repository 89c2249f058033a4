// The LS-DYNA importer's mesh keywords: *NODE, *ELEMENT_SOLID/SHELL/SPH, *PART, *SECTION_SOLID/
// SHELL/SPH, *SET_NODE_LIST, *SET_PART_LIST, *SET_SHELL_LIST, *SET_SOLID (with _GENERATE)
// and *SET_SEGMENT (core/io/LsDynaModel.hpp).
#include <cctype>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/io/LsDynaModel.hpp"

namespace shrike::lsdyna {

namespace {

void nodes(Model& s, const DeckKeyword& k, size_t first) {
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

void elements(Model& s, const DeckKeyword& k, size_t first, int nodesPer, std::vector<Elem>& out) {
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

void sphElements(Model& s, const DeckKeyword& k, size_t first) {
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

void parts(Model& s, const DeckKeyword& k, size_t first) {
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
    p.eosid = c.integer(3, 0), p.hgid = c.integer(4, 0);
    p.where = c.where(0);
    if (p.eosid < 0) c.fail(3, "an EOS id must be a positive integer (0: none)");
    if (p.hgid < 0) c.fail(4, "an hourglass id must be a positive integer (0: none)");
    if (p.pid <= 0) c.fail(0, "a part id must be a positive integer");
    for (const auto& q : s.parts)
      if (q.pid == p.pid) c.fail(0, "part " + std::to_string(p.pid) + " is defined twice");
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

void addSection(Model& s, const DeckCard& c, Section sec) {
  const long long id = c.integer(0, 0);
  if (id <= 0) c.fail(0, "a section id must be a positive integer");
  if (s.sections.count(id)) c.fail(0, "section " + std::to_string(id) + " is defined twice");
  sec.where = c.where(0);
  s.sections[id] = sec;
}

void sectionSolid(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10}, {"SECID", "ELFORM", "AET"});
  Section sec;
  sec.kind = "SOLID";
  checkElform(c, 1, "hex8 is the one-point element");
  unsupported(s, c, 2, 0, "ambient element types");
  addSection(s, c, sec);
}

void sectionShell(Model& s, const DeckKeyword& k, size_t first) {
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

void sectionSph(Model& s, const DeckKeyword& k, size_t first) {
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

// *SET_NODE_LIST / *SET_PART_LIST / *SET_SHELL_LIST: SID (DA1-DA4: 0) SOLVER; *SET_SOLID: SID
// SOLVER. Then ids, 8 a card (0 or blank: none), or with _GENERATE ranges: B1 E1 B2 E2 ... (the
// ids B to E; blank pairs: none).
void setList(Model& s, const DeckKeyword& k, size_t first, std::map<long long, Set>& sets,
             const std::string& what, bool attributes, bool generate) {
  const DeckCard c(*s.deck, k, first,
                   attributes ? std::vector<int>{10, 10, 10, 10, 10, 10} : std::vector<int>{10, 10},
                   attributes
                       ? std::vector<std::string>{"SID", "DA1", "DA2", "DA3", "DA4", "SOLVER"}
                       : std::vector<std::string>{"SID", "SOLVER"});
  const long long sid = c.integer(0, 0);
  if (sid <= 0) c.fail(0, "a set id must be a positive integer");
  if (sets.count(sid)) c.fail(0, what + " set " + std::to_string(sid) + " is defined twice");
  if (attributes)
    for (int a = 1; a < 5; ++a) unsupported(s, c, a, 0, "set attributes");
  Set set;
  set.name = s.title.empty() ? what + "_set_" + std::to_string(sid) : s.title;
  set.where = c.where(0);
  for (size_t i = first + 1; i < k.cards.size(); ++i) {
    const DeckCard d(
        *s.deck, k, i, std::vector<int>(8, 10),
        generate
            ? std::vector<std::string>{"B1", "E1", "B2", "E2", "B3", "E3", "B4", "E4"}
            : std::vector<std::string>{"ID1", "ID2", "ID3", "ID4", "ID5", "ID6", "ID7", "ID8"});
    for (int a = 0; a < 8; a += generate ? 2 : 1) {
      const long long id = d.integer(a, 0);
      if (id < 0) d.fail(a, "an id must be positive");
      if (!generate) {
        if (id > 0) set.ids.push_back(id);
        continue;
      }
      const long long last = d.integer(a + 1, 0);
      if (id == 0 && last == 0) continue;
      if (id == 0) d.fail(a, "the range's first id is missing");
      if (last < id)
        d.fail(a + 1, "the range ends at " + std::to_string(last) + ", before its first id " +
                          std::to_string(id));
      if (last - id >= 100000000)
        d.fail(a + 1, "the range " + std::to_string(id) + "-" + std::to_string(last) +
                          " holds more than 1e8 ids");
      for (long long n = id; n <= last; ++n) set.ids.push_back(n);
    }
  }
  sets[sid] = set;
}

// *SET_SEGMENT: SID (DA1-DA4: 0); then N1 N2 N3 N4 (A1-A4: 0), a quadrilateral face each.
void setSegment(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10, 10, 10},
                   {"SID", "DA1", "DA2", "DA3", "DA4", "SOLVER"});
  const long long sid = c.integer(0, 0);
  if (sid <= 0) c.fail(0, "a set id must be a positive integer");
  if (s.segmentSets.count(sid))
    c.fail(0, "segment set " + std::to_string(sid) + " is defined twice");
  for (int a = 1; a < 5; ++a) unsupported(s, c, a, 0, "set attributes");
  Set set;
  set.name = s.title.empty() ? "segment_set_" + std::to_string(sid) : s.title;
  set.where = c.where(0);
  for (size_t i = first + 1; i < k.cards.size(); ++i) {
    const DeckCard d(*s.deck, k, i, std::vector<int>(8, 10),
                     {"N1", "N2", "N3", "N4", "A1", "A2", "A3", "A4"});
    for (int a = 0; a < 4; ++a) {
      const long long n = d.integer(a, 0);
      if (n <= 0) d.fail(a, "a segment's node id must be a positive integer");
      set.ids.push_back(n);
    }
    if (set.ids[set.ids.size() - 2] == set.ids.back())
      d.fail(3, "a triangular segment (N3 = N4) is not supported: Shrike's faces are quads");
    for (int a = 4; a < 8; ++a) unsupported(s, d, a, 0, "segment attributes");
  }
  if (set.ids.empty()) c.fail(0, "the segment set has no segments");
  s.segmentSets[sid] = set;
}

}  // namespace

std::vector<KeywordHandler> meshKeywords() {
  return {
      {{"KEYWORD", "long=y or long=s", "the deck's format"},
       [](Model&, const DeckKeyword&, size_t) {},
       {}},
      {{"COMMENT", "", "nothing"}, [](Model&, const DeckKeyword&, size_t) {}, {}},
      {{"NODE", "NID X Y Z (TC RC: 0)", "the mesh's nodes, ids kept"}, nodes, {}},
      {{"ELEMENT_SOLID", "EID PID N1-N8", "HEX8 elements of block PID"},
       [](Model& s, const DeckKeyword& k, size_t f) { elements(s, k, f, 8, s.solids); },
       {}},
      {{"ELEMENT_SHELL", "EID PID N1-N4", "SHELL4 elements of block PID"},
       [](Model& s, const DeckKeyword& k, size_t f) { elements(s, k, f, 4, s.shells); },
       {}},
      {{"ELEMENT_SPH", "NID PID MASS", "particles of SPHERE block PID (volume MASS / RO)"},
       sphElements,
       {}},
      {{"PART", "heading; PID SECID MID EOSID HGID",
        "a part (Solid, Shell or SPH by its section), its material with the EOS, its hourglass "
        "control"},
       parts,
       {}},
      {{"SECTION_SOLID", "SECID ELFORM (1)", "Solid parts"}, sectionSolid, {}},
      {{"SECTION_SHELL", "SECID ELFORM (2) NIP; T1 (= T2 = T3 = T4)",
        "Shell parts: 'Integration Points', 'Thickness'"},
       sectionShell,
       {}},
      {{"SECTION_SPH", "SECID CSLH HMIN HMAX", "SPH parts: CSLH, HMIN, HMAX"}, sectionSph, {}},
      {{"SET_NODE_LIST", "SID; NID1-NID8 ...", "a node set of the mesh (id SID)"},
       [](Model& s, const DeckKeyword& k, size_t f) {
         setList(s, k, f, s.nodeSets, "node", true, false);
       },
       {}},
      {{"SET_NODE_LIST_GENERATE", "SID; B1 E1 B2 E2 ...", "as SET_NODE_LIST, the nodes B to E"},
       [](Model& s, const DeckKeyword& k, size_t f) {
         setList(s, k, f, s.nodeSets, "node", true, true);
       },
       {}},
      {{"SET_SEGMENT", "SID; N1 N2 N3 N4 ...",
        "a side set of the mesh (each segment the face of an element of the deck with those "
        "nodes), for contacts (MSTYP 0: 'Master Side Sets'; SSTYP 0: 'Slave Side Sets')"},
       setSegment,
       {}},
      {{"SET_PART_LIST", "SID; PID1-PID8 ...", "a part set (for STYP = 1 and contacts)"},
       [](Model& s, const DeckKeyword& k, size_t f) {
         setList(s, k, f, s.partSets, "part", true, false);
       },
       {}},
      {{"SET_PART_LIST_GENERATE", "SID; B1 E1 B2 E2 ...", "as SET_PART_LIST, the parts B to E"},
       [](Model& s, const DeckKeyword& k, size_t f) {
         setList(s, k, f, s.partSets, "part", true, true);
       },
       {}},
      {{"SET_SHELL_LIST", "SID; EID1-EID8 ...",
        "for contacts (STYP 1): a side set of the mesh, each shell's face"},
       [](Model& s, const DeckKeyword& k, size_t f) {
         setList(s, k, f, s.shellSets, "shell", true, false);
       },
       {"SET_SHELL"}},
      {{"SET_SHELL_LIST_GENERATE", "SID; B1 E1 B2 E2 ...", "as SET_SHELL_LIST, the shells B to E"},
       [](Model& s, const DeckKeyword& k, size_t f) {
         setList(s, k, f, s.shellSets, "shell", true, true);
       },
       {}},
      {{"SET_SOLID", "SID; EID1-EID8 ...",
        "for contacts (STYP 1 when no *SET_SHELL has the id, a Shrike extension): a side set of "
        "the mesh, the solids' faces on the exterior of their part"},
       [](Model& s, const DeckKeyword& k, size_t f) {
         setList(s, k, f, s.solidSets, "solid", false, false);
       },
       {}},
      {{"SET_SOLID_GENERATE", "SID; B1 E1 B2 E2 ...", "as SET_SOLID, the solids B to E"},
       [](Model& s, const DeckKeyword& k, size_t f) {
         setList(s, k, f, s.solidSets, "solid", false, true);
       },
       {}},
  };
}

}  // namespace shrike::lsdyna

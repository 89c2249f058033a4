// What the LS-DYNA importer has read of a deck (internal to core/io/LsDyna*.cpp): the records
// each keyword's handler fills, before LsDynaImport.cpp turns them into the Exodus mesh and the
// Shrike XML. The handlers are grouped by what they read: LsDynaMesh.cpp (nodes, elements,
// parts, sections, sets), LsDynaMaterials.cpp (materials, equations of state, curves),
// LsDynaControls.cpp (controls, output, initial and boundary conditions), LsDynaContacts.cpp.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/io/KeywordDeck.hpp"
#include "core/io/LsDynaImport.hpp"

namespace shrike::lsdyna {

struct Elem {
  long long id = 0, pid = 0;
  std::vector<long long> nodes;
  double mass = 0;  // SPH
  std::string where;
};

struct PartRec {
  long long pid = 0, secid = 0, mid = 0, eosid = 0, hgid = 0;
  std::string title, where;
};

struct Section {
  std::string kind;  // "SOLID", "SHELL", "SPH"
  double cslh = 1.2, hmin = 0.2, hmax = 2.0, thickness = 0;
  int nip = 2;
  std::string where;
};

// A Shrike parameter of a material or an EOS, with the deck field it came from.
using Values = std::vector<std::pair<std::string, double>>;

struct MaterialRec {
  std::string type;  // Shrike's material Type
  std::string title, where;
  Values values;  // Shrike parameter -> value
  double density = 0;
  bool fixed[6] = {false, false, false, false, false, false};  // Rigid: CON1, CON2 (x y z rx ry rz)
  bool needsEos = false;    // *MAT_NULL: a fluid, its pressure from the part's EOS
  double shearModulus = 0;  // *MAT_JOHNSON_COOK G (E and PR from it and the EOS when blank)
  bool elasticGiven = true;
  int failedLayers = 0;  // *MAT_JOHNSON_COOK NUMINT (shells' 'Failed Layers'); 0: not given
  // *MAT_024's hardening curve: its LCSS (resolved when the model is assembled), or the
  // EPS/ES points; `curveWhere` the field that gave it.
  long long hardeningCurve = 0;
  std::vector<double> hardeningStrains, hardeningStresses;
  std::string curveWhere;
};

struct EosRec {
  std::string type;  // Shrike's EOS Type
  Values values;
  std::vector<std::pair<std::string, std::vector<double>>> tables;  // *EOS_TABULATED's
  double e0 = 0;  // internal energy per unit reference volume (LS-DYNA's E0)
  // The bulk modulus, for E and PR from G: rho0 c^2 (Gruneisen: c = C) or C1 (polynomial; the
  // tabulated: the slope -dC/deps at eps = 0).
  double soundSpeed = 0, c1 = 0;
  double bulkModulus(double rho0) const { return c1 > 0 ? c1 : rho0 * soundSpeed * soundSpeed; }
  std::string where;
};

struct Curve {
  std::vector<double> x, y;  // scaled and offset as *DEFINE_CURVE's SFA SFO OFFA OFFO say
  std::string where;
};

// *HOURGLASS / *CONTROL_HOURGLASS, with the bulk viscosity Q1 (quadratic) and Q2 (linear) a
// part's HGID gives it (LS-DYNA applies them to SPH particles as the artificial viscosity).
struct Hourglass {
  std::string type = "Viscous";
  double coefficient = 0.1;
  double q1 = -1, q2 = -1;  // -1: not given (*CONTROL_BULK_VISCOSITY's)
};

// *BOUNDARY_PRESCRIBED_MOTION_RIGID: the velocity of one degree of freedom of a rigid part.
struct PrescribedRigid {
  long long pid = 0, lcid = 0;
  int dof = 0;  // 1-3: translation along x, y, z; 5-7: rotation about x, y, z (through the CG)
  double sf = 1;
  std::string where;
};

struct VelocityGeneration {
  long long id = 0;
  int styp = 0;
  double omega = 0, v[3] = {0, 0, 0}, c[3] = {0, 0, 0}, n[3] = {0, 0, 0};
  std::string where;
};

// *INITIAL_VELOCITY (a node set, or every node: set 0) / *INITIAL_VELOCITY_NODE (one node).
struct NodeVelocity {
  long long set = 0, node = 0;  // node > 0: one node; else the set (0: every node)
  double v[3] = {0, 0, 0};
  std::string where;
};

struct Set {
  std::string name, where;
  std::vector<long long> ids;
};

struct Spc {
  long long set = 0;  // node set id
  bool dof[6] = {false, false, false, false, false, false};
  std::string where;
};

// *CONTACT_AUTOMATIC_NODES_TO_SURFACE / _SURFACE_TO_SURFACE.
struct ContactRec {
  std::string name, where;
  bool surfaceToSurface = false;
  long long ssid = 0, msid = 0;
  int sstyp = 0, mstyp = 0;
  double fs = 0, fd = 0, dc = 0, vdc = 0, sfs = 1, sofscl = 0.1;
  int soft = 0;
};

struct Model {
  const Deck* deck = nullptr;
  std::vector<std::string> errors, warnings;
  std::vector<long long> nodeIds;
  std::vector<double> x, y, z;
  std::unordered_map<long long, int> nodeIndex;
  std::vector<Elem> solids, shells, sph;
  std::vector<PartRec> parts;
  std::map<long long, Section> sections;
  std::map<long long, MaterialRec> materials;
  std::map<long long, EosRec> eos;
  std::map<long long, Curve> curves;
  std::map<long long, Hourglass> hourglass;  // *HOURGLASS by HGID
  Hourglass defaultHourglass;                // *CONTROL_HOURGLASS
  std::vector<VelocityGeneration> velocities;
  std::vector<NodeVelocity> nodeVelocities;
  std::map<long long, Set> nodeSets, partSets;
  // *SET_SHELL_LIST / *SET_SOLID: element ids, for contacts (STYP 1).
  std::map<long long, Set> shellSets, solidSets;
  // *SET_SEGMENT: each segment's four node ids (N3 = N4 refused), in Set::ids by fours.
  std::map<long long, Set> segmentSets;
  std::vector<Spc> spcs;
  std::vector<ContactRec> contacts;
  std::vector<PrescribedRigid> prescribed;
  double endTime = -1, plotInterval = 0, historyInterval = 0, forceInterval = 0;
  std::vector<std::pair<std::string, double>> feOptions;  // the FE sublist
  double bulkQ1 = 1.5, bulkQ2 = 0.06;  // *CONTROL_BULK_VISCOSITY (LS-DYNA's defaults)
  std::string bulkWhere;
  double timeStepScale = 0;   // TSSFAC / 0.9; 0: not given
  double sphMaxVelocity = 0;  // *CONTROL_SPH MAXV; 0: none
  std::string sphForm;        // *CONTROL_SPH FORM 1: "Renormalized"
  std::string title;          // the _TITLE card of the keyword being read (sanitized)
};

using Handler = std::function<void(Model&, const DeckKeyword&, size_t first)>;

struct KeywordHandler {
  ImportedKeyword doc;
  Handler read;
  std::vector<std::string> aliases;  // other names of the keyword: "MAT_001"
};

// A field Shrike has no counterpart for: an error when it holds anything but its default.
void unsupported(Model& m, const DeckCard& c, int i, double def, const std::string& why);
// The number as the messages write it (up to 6 significant digits).
std::string number(double v);

std::vector<KeywordHandler> meshKeywords();      // LsDynaMesh.cpp
std::vector<KeywordHandler> materialKeywords();  // LsDynaMaterials.cpp
std::vector<KeywordHandler> controlKeywords();   // LsDynaControls.cpp
std::vector<KeywordHandler> contactKeywords();   // LsDynaContacts.cpp

}  // namespace shrike::lsdyna

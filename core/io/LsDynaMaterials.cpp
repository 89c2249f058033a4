// The LS-DYNA importer's materials, equations of state and curves: *MAT_ELASTIC (001),
// *MAT_PLASTIC_KINEMATIC (003), *MAT_NULL (009), *MAT_JOHNSON_COOK (015), *MAT_RIGID (020),
// *MAT_PIECEWISE_LINEAR_PLASTICITY (024, its bilinear form), *EOS_GRUNEISEN,
// *EOS_LINEAR_POLYNOMIAL, *EOS_TABULATED, *DEFINE_CURVE (core/io/LsDynaModel.hpp).
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/io/LsDynaModel.hpp"

namespace shrike::lsdyna {

namespace {

MaterialRec& material(Model& s, const DeckCard& c, const std::string& type) {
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

void matElastic(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10, 10, 10, 10},
                   {"MID", "RO", "E", "PR", "DA", "DB", "K"});
  MaterialRec& m = material(s, c, "Elastic");
  m.values.emplace_back("Young's Modulus", c.real(2, 0));
  m.values.emplace_back("Poisson's Ratio", c.real(3, 0));
  unsupported(s, c, 4, 0, "axial damping (beams)");
  unsupported(s, c, 5, 0, "bending damping (beams)");
  unsupported(s, c, 6, 0, "the bulk modulus follows from E and PR");
}

void matPlasticKinematic(Model& s, const DeckKeyword& k, size_t first) {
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

// *MAT_RIGID: MID RO E PR (N COUPLE M ALIAS: 0); CMO CON1 CON2: CMO = 1 with the global
// constraints CON1 (translations) and CON2 (rotations): 0 none, 1 x, 2 y, 3 z, 4 x y, 5 y z,
// 6 z x, 7 all.
void matRigid(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, std::vector<int>(8, 10),
                   {"MID", "RO", "E", "PR", "N", "COUPLE", "M", "ALIAS"});
  MaterialRec& m = material(s, c, "Rigid");
  if (!c.blank(2)) m.values.emplace_back("Young's Modulus", c.real(2, 0));
  if (!c.blank(3)) m.values.emplace_back("Poisson's Ratio", c.real(3, 0));
  for (int a = 4; a < 7; ++a) unsupported(s, c, a, 0, "coupling with other codes");
  if (first + 1 < k.cards.size()) {
    const DeckCard d(*s.deck, k, first + 1, {10, 10, 10}, {"CMO", "CON1", "CON2"});
    const double cmo = d.real(0, 0);
    const long long con[2] = {d.integer(1, 0), d.integer(2, 0)};
    if (cmo != 0 && cmo != 1)
      d.fail(0, "CMO = " + number(cmo) +
                    " is not supported: 0 (no constraints) or 1 (global constraints CON1, CON2)");
    static const bool masks[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                     {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 1, 1}};
    for (int g = 0; g < 2; ++g) {
      if (con[g] < 0 || con[g] > 7)
        d.fail(1 + g, "CON" + std::to_string(g + 1) + " = " + std::to_string(con[g]) +
                          " is not a global constraint code (0 to 7)");
      if (cmo == 0 && con[g] != 0)
        d.fail(1 + g, "CON" + std::to_string(g + 1) + " is given with CMO = 0 (no constraints)");
      for (int a = 0; a < 3; ++a) m.fixed[3 * g + a] = masks[con[g]][a];
    }
  }
  if (first + 2 < k.cards.size())
    throw InputError(k.where() + ": card 3 (local constraints or alias) is not supported");
}

// *MAT_NULL: MID RO PC MU TEROD CEROD YM PR. A fluid whose pressure is its part's EOS, never
// below PC (LS-DYNA's default 0: no tension).
void matNull(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, std::vector<int>(8, 10),
                   {"MID", "RO", "PC", "MU", "TEROD", "CEROD", "YM", "PR"});
  MaterialRec& m = material(s, c, "Fluid");
  m.needsEos = true;
  const double pc = c.real(2, 0);
  if (pc > 0) c.fail(2, "the pressure cutoff PC must be zero or negative");
  m.values.emplace_back("Pressure Cutoff", pc);
  unsupported(s, c, 3, 0, "a fluid's physical viscosity");
  unsupported(s, c, 4, 0, "erosion by relative volume in tension");
  unsupported(s, c, 5, 0, "erosion by relative volume in compression");
  unsupported(s, c, 6, 0, "null shells and beams (contact stiffness)");
  unsupported(s, c, 7, 0, "null shells and beams (contact stiffness)");
}

// *MAT_JOHNSON_COOK: MID RO G E PR DTF VP RATEOP; A B N C M TM TR EPSO; CP PC SPALL IT D1 D2
// D3 D4; D5 C2/P EROD EFMIN NUMINT.
void matJohnsonCook(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, std::vector<int>(8, 10),
                   {"MID", "RO", "G", "E", "PR", "DTF", "VP", "RATEOP"});
  MaterialRec& m = material(s, c, "Johnson-Cook");
  m.shearModulus = c.real(2, 0);
  if (!(m.shearModulus > 0)) c.fail(2, "the shear modulus G must be positive");
  m.elasticGiven = !c.blank(3) && c.real(3, 0) != 0;
  if (m.elasticGiven) {
    const double e = c.real(3, 0), nu = c.real(4, 0);
    if (!(e > 0)) c.fail(3, "Young's modulus E must be positive (or blank: from G and the EOS)");
    if (!(nu > -1 && nu < 0.5)) c.fail(4, "Poisson's ratio PR must lie in (-1, 0.5)");
    const double g = e / (2 * (1 + nu));
    if (std::fabs(g - m.shearModulus) > 0.01 * m.shearModulus)
      s.warnings.push_back(c.where(2) + ": G = " + number(m.shearModulus) +
                           " differs from E / (2 (1 + PR)) = " + number(g) +
                           " by more than 1 %: Shrike uses E and PR");
    m.values.emplace_back("Young's Modulus", e);
    m.values.emplace_back("Poisson's Ratio", nu);
  } else if (!c.blank(4) && c.real(4, 0) != 0) {
    c.fail(4,
           "PR is given without E: give both, or neither (E and PR then follow from G and "
           "the EOS's bulk modulus)");
  }
  unsupported(s, c, 5, 0, "a time-step floor for element deletion");
  unsupported(s, c, 6, 0, "the viscoplastic formulation (VP = 1): Shrike scales the yield stress");
  unsupported(s, c, 7, 0, "other rate forms (Shrike's is RATEOP = 0, log-linear)");
  const DeckCard d(*s.deck, k, first + 1, std::vector<int>(8, 10),
                   {"A", "B", "N", "C", "M", "TM", "TR", "EPSO"});
  if (!(d.real(0, 0) > 0)) d.fail(0, "the yield stress A must be positive");
  m.values.emplace_back("A", d.real(0, 0));
  m.values.emplace_back("B", d.real(1, 0));
  if (!d.blank(2)) m.values.emplace_back("N", d.real(2, 1));
  m.values.emplace_back("C", d.real(3, 0));
  if (!d.blank(4)) m.values.emplace_back("M", d.real(4, 1));
  const double tm = d.real(5, 0), tr = d.real(6, 0), epso = d.real(7, 0);
  if (tm > 0) {
    m.values.emplace_back("Melt Temperature", tm);
    if (!(tr > 0 && tr < tm)) d.fail(6, "the room temperature TR must be positive and below TM");
    m.values.emplace_back("Room Temperature", tr);
  }
  if (d.real(3, 0) != 0 && !(epso > 0))
    d.fail(7,
           "the reference strain rate EPSO must be positive when C is given (1 / the deck's "
           "time unit)");
  if (epso > 0) m.values.emplace_back("Reference Strain Rate", epso);
  const std::string noSpall =
      ": Shrike has no spall model, the pressure is not cut off (give "
      "SPALL = 1 and PC for a pressure cutoff)";
  if (first + 2 >= k.cards.size()) {
    if (tm > 0) d.fail(5, "TM is given, but card 3 with the specific heat CP is missing");
    s.warnings.push_back(k.where() + ": no card 3 (LS-DYNA's spall model SPALL = 2 with PC = 0)" +
                         noSpall);
    return;
  }
  const DeckCard e(*s.deck, k, first + 2, std::vector<int>(8, 10),
                   {"CP", "PC", "SPALL", "IT", "D1", "D2", "D3", "D4"});
  const double cp = e.real(0, 0);
  if (tm > 0 && !(cp > 0)) e.fail(0, "the specific heat CP must be positive when TM is given");
  if (cp > 0) m.values.emplace_back("Specific Heat", cp);
  const double pc = e.real(1, 0), spall = e.real(2, 0);
  if (pc > 0) e.fail(1, "the pressure cutoff PC must be zero or negative");
  if (spall == 1) {
    if (pc < 0) m.values.emplace_back("Pressure Cutoff", pc);
  } else if (spall == 0 && pc == 0) {
    s.warnings.push_back(e.where(2) + ": SPALL = 0 (LS-DYNA's spall model 2) with PC = 0" +
                         noSpall);
  } else {
    e.fail(2, "SPALL = " + number(spall) + (spall == 0 ? " (LS-DYNA's model 2)" : "") +
                  " with PC = " + number(pc) +
                  " is not supported: Shrike has no spall model; SPALL = 1 (the pressure never "
                  "falls below PC) only");
  }
  const char* dn[4] = {"D1", "D2", "D3", "D4"};
  for (int a = 0; a < 4; ++a)
    if (!e.blank(4 + a)) m.values.emplace_back(dn[a], e.real(4 + a, 0));
  if (first + 3 >= k.cards.size()) return;
  const DeckCard f(*s.deck, k, first + 3, std::vector<int>(5, 10),
                   {"D5", "C2/P", "EROD", "EFMIN", "NUMINT"});
  if (f.real(0, 0) != 0 && !(tm > 0))
    f.fail(0, "D5 (the temperature term) needs the melt temperature TM and CP");
  if (!f.blank(0)) m.values.emplace_back("D5", f.real(0, 0));
  unsupported(s, f, 1, 0, "other rate forms");
  unsupported(s, f, 2, 0, "EROD = 0 (erosion at failure) is Shrike's only choice");
  if (!f.blank(3)) {
    if (!(f.real(3, 0) > 0)) f.fail(3, "EFMIN must be positive");
    m.values.emplace_back("Minimum Failure Strain", f.real(3, 0));
  }
  if (!f.blank(4)) {
    const long long n = f.integer(4, 1);
    if (n < 1 || n > 10) f.fail(4, "NUMINT must be 1 to 10 (the shell layers that must fail)");
    m.failedLayers = int(n);
  }
}

// *MAT_PIECEWISE_LINEAR_PLASTICITY: MID RO E PR SIGY ETAN FAIL TDEL; C P LCSS LCSR VP;
// EPS1-8; ES1-8. Without a curve its bilinear form is Shrike's Elastic-Plastic; with the curve
// LCSS (effective plastic strain, yield stress) or the EPS/ES points, Piecewise-Linear Plastic
// (SIGY and ETAN are then unused, as in LS-DYNA).
void matPiecewiseLinear(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, std::vector<int>(8, 10),
                   {"MID", "RO", "E", "PR", "SIGY", "ETAN", "FAIL", "TDEL"});
  MaterialRec& m = material(s, c, "Elastic-Plastic");
  m.values.emplace_back("Young's Modulus", c.real(2, 0));
  m.values.emplace_back("Poisson's Ratio", c.real(3, 0));
  const double fail = c.real(6, 1e21);
  if (fail < 0) c.fail(6, "FAIL < 0 (a user failure subroutine) is not supported");
  if (fail > 0 && fail < 1e20) m.values.emplace_back("Erosion Plastic Strain", fail);
  unsupported(s, c, 7, 0, "a time-step floor for element deletion");
  if (first + 1 < k.cards.size()) {
    const DeckCard d(*s.deck, k, first + 1, std::vector<int>(5, 10),
                     {"C", "P", "LCSS", "LCSR", "VP"});
    unsupported(s, d, 0, 0, "Cowper-Symonds strain-rate scaling");
    unsupported(s, d, 1, 0, "Cowper-Symonds strain-rate scaling");
    m.hardeningCurve = d.integer(2, 0);
    if (m.hardeningCurve < 0) d.fail(2, "LCSS must be a curve id (tables are not supported)");
    if (m.hardeningCurve > 0) m.curveWhere = d.where(2);
    unsupported(s, d, 3, 0, "strain-rate curves");
    unsupported(s, d, 4, 0, "the viscoplastic formulation");
  }
  if (first + 3 < k.cards.size()) {
    std::vector<std::string> en, sn;
    for (int a = 1; a <= 8; ++a) en.push_back("EPS" + std::to_string(a));
    for (int a = 1; a <= 8; ++a) sn.push_back("ES" + std::to_string(a));
    const DeckCard e(*s.deck, k, first + 2, std::vector<int>(8, 10), en);
    const DeckCard f(*s.deck, k, first + 3, std::vector<int>(8, 10), sn);
    for (int a = 0; a < 8; ++a) {
      if (f.blank(a) || f.real(a, 0) == 0) break;  // the points end at the first ES = 0
      if (m.hardeningCurve > 0)
        f.fail(a, "both LCSS and the EPS/ES points are given: give one hardening curve");
      m.hardeningStrains.push_back(e.real(a, 0));
      m.hardeningStresses.push_back(f.real(a, 0));
      if (m.curveWhere.empty()) m.curveWhere = e.where(0);
    }
  } else if (first + 2 < k.cards.size()) {
    throw InputError(k.where() + ": the EPS1-8 card is given without the ES1-8 card");
  }
  if (m.hardeningCurve == 0 && m.hardeningStrains.empty()) {
    if (!(c.real(4, 0) > 0)) c.fail(4, "the yield stress SIGY must be positive (or give a curve)");
    m.values.emplace_back("Yield Stress", c.real(4, 0));
    m.values.emplace_back("Tangent Modulus", c.real(5, 0));
    return;
  }
  m.type = "Piecewise-Linear Plastic";
  for (int a : {4, 5})
    if (!c.blank(a) && c.real(a, 0) != 0)
      s.warnings.push_back(c.where(a) +
                           ": not used: the hardening curve gives the yield stress "
                           "(as in LS-DYNA)");
}

// *EOS_GRUNEISEN: EOSID C S1 S2 S3 GAMAO A E0; V0.
EosRec& eos(Model& s, const DeckCard& c, const std::string& type) {
  const long long id = c.integer(0, 0);
  if (id <= 0) c.fail(0, "an EOS id must be a positive integer");
  if (s.eos.count(id)) c.fail(0, "EOS " + std::to_string(id) + " is defined twice");
  EosRec& e = s.eos[id];
  e.type = type, e.where = c.where(0);
  return e;
}

void v0(Model& s, const DeckKeyword& k, size_t card, int field, const std::vector<int>& widths,
        const std::vector<std::string>& names) {
  if (card >= k.cards.size()) return;
  const DeckCard c(*s.deck, k, card, widths, names);
  if (!c.blank(field) && c.real(field, 1) != 0 && c.real(field, 1) != 1)
    c.fail(field,
           "an initial relative volume V0 other than 1 is not supported (the material "
           "starts at its reference density RO)");
}

void eosGruneisen(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, std::vector<int>(8, 10),
                   {"EOSID", "C", "S1", "S2", "S3", "GAMAO", "A", "E0"});
  EosRec& e = eos(s, c, "Mie-Gruneisen");
  const double C = c.real(1, 0);
  if (!(C > 0)) c.fail(1, "the sound speed C must be positive");
  e.values = {{"C", C},
              {"S1", c.real(2, 0)},
              {"S2", c.real(3, 0)},
              {"S3", c.real(4, 0)},
              {"Gamma0", c.real(5, 0)},
              {"A", c.real(6, 0)}};
  e.e0 = c.real(7, 0);
  e.soundSpeed = C;
  if (c.real(5, 0) != 0 || c.real(6, 0) != 0)
    s.warnings.push_back(c.where(5) +
                         ": Shrike's Gruneisen energy term is (GAMAO + A mu) rho e, the LOGOS "
                         "paper's; LS-DYNA's is (GAMAO + A mu) rho0 e: that term differs by the "
                         "factor rho / rho0 (theory.md eq. 21)");
  v0(s, k, first + 1, 0, {10}, {"V0"});
}

// *EOS_LINEAR_POLYNOMIAL: EOSID C0 C1 C2 C3 C4 C5 C6; E0 V0.
void eosLinearPolynomial(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, std::vector<int>(8, 10),
                   {"EOSID", "C0", "C1", "C2", "C3", "C4", "C5", "C6"});
  EosRec& e = eos(s, c, "Linear Polynomial");
  if (!(c.real(2, 0) > 0)) c.fail(2, "C1 (the bulk modulus) must be positive");
  for (int a = 0; a < 7; ++a) e.values.emplace_back("C" + std::to_string(a), c.real(1 + a, 0));
  e.c1 = c.real(2, 0);
  if (first + 1 < k.cards.size()) {
    const DeckCard d(*s.deck, k, first + 1, {10, 10}, {"E0", "V0"});
    e.e0 = d.real(0, 0);
    v0(s, k, first + 1, 1, {10, 10}, {"E0", "V0"});
  }
}

// *EOS_TABULATED: EOSID GAMA E0 V0; then EV1-EV10, C1-C10 and T1-T10, five 16-column fields a
// card (two cards each; cards left out are blank). EV decreases from tension into compression;
// a blank EV after the first ends the table.
void eosTabulated(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, {10, 10, 10, 10}, {"EOSID", "GAMA", "E0", "V0"});
  EosRec& e = eos(s, c, "Tabulated");
  e.values = {{"Gamma", c.real(1, 0)}};
  e.e0 = c.real(2, 0);
  v0(s, k, first, 3, {10, 10, 10, 10}, {"EOSID", "GAMA", "E0", "V0"});
  if (k.cards.size() > first + 7)
    throw InputError(k.where() + ": " + std::to_string(k.cards.size() - first) +
                     " cards: *EOS_TABULATED has seven (EOSID GAMA E0 V0; EV1-EV5; EV6-EV10; "
                     "C1-C5; C6-C10; T1-T5; T6-T10)");
  const char* what[3] = {"EV", "C", "T"};
  std::vector<double> v[3];
  int points = 10;
  for (int t = 0; t < 3; ++t)
    for (int half = 0; half < 2; ++half) {
      const size_t card = first + 1 + size_t(2 * t + half);
      std::vector<std::string> names;
      for (int a = 1; a <= 5; ++a) names.push_back(what[t] + std::to_string(5 * half + a));
      const bool given = card < k.cards.size();  // a card left out is blank
      const std::optional<DeckCard> read =
          given ? std::optional<DeckCard>(std::in_place, *s.deck, k, card, std::vector<int>(5, 16),
                                          names)
                : std::nullopt;
      for (int a = 0; a < 5; ++a) {
        const int i = 5 * half + a;
        if (!given) {
          if (t == 0 && i > 0 && points == 10) points = i;
          if (i < points) v[t].push_back(0);
          continue;
        }
        const DeckCard& d = *read;
        if (t == 0 && i > 0 && d.blank(a) && points == 10) points = i;
        if (i >= points) {
          if (!d.blank(a))
            d.fail(a, "the table ends at point " + std::to_string(points) + " (EV" +
                          std::to_string(points + 1) + " is blank): " + names[size_t(a)] +
                          " has no point");
          continue;
        }
        v[t].push_back(d.real(a, 0));
        if (t == 0 && i > 0 && !(v[0][size_t(i)] < v[0][size_t(i - 1)]))
          d.fail(a, "the volumetric strains EV must decrease (from tension into compression): " +
                        names[size_t(a)] + " = " + number(v[0][size_t(i)]) + " after " +
                        number(v[0][size_t(i - 1)]));
      }
    }
  if (points < 2) c.fail(0, "the table needs at least two points (EV1, EV2)");
  for (int i = 1; i < points; ++i)
    if (v[0][size_t(i)] < 0 && v[0][size_t(i - 1)] >= 0)
      e.c1 = (v[1][size_t(i)] - v[1][size_t(i - 1)]) / (v[0][size_t(i - 1)] - v[0][size_t(i)]);
  if (e.c1 == 0)  // eps = 0 outside the table: its nearer end segment
    e.c1 = v[0][0] < 0 ? (v[1][1] - v[1][0]) / (v[0][0] - v[0][1])
                       : (v[1][size_t(points - 1)] - v[1][size_t(points - 2)]) /
                             (v[0][size_t(points - 2)] - v[0][size_t(points - 1)]);
  e.tables = {{"Volumetric Strains", v[0]}, {"Cold Pressures", v[1]}, {"Thermal Terms", v[2]}};
}

// *DEFINE_CURVE: LCID SIDR SFA SFO OFFA OFFO DATTYP; then A1 O1 (20 columns each) ...
void defineCurve(Model& s, const DeckKeyword& k, size_t first) {
  const DeckCard c(*s.deck, k, first, std::vector<int>(7, 10),
                   {"LCID", "SIDR", "SFA", "SFO", "OFFA", "OFFO", "DATTYP"});
  const long long id = c.integer(0, 0);
  if (id <= 0) c.fail(0, "a curve id must be a positive integer");
  if (s.curves.count(id)) c.fail(0, "curve " + std::to_string(id) + " is defined twice");
  unsupported(s, c, 1, 0, "dynamic relaxation curves");
  const double sfa = c.real(2, 1), sfo = c.real(3, 1), offa = c.real(4, 0), offo = c.real(5, 0);
  if (sfa == 0) c.fail(2, "the abscissa scale SFA must not be zero");
  unsupported(s, c, 6, 0, "other curve data types");
  Curve& curve = s.curves[id];
  curve.where = c.where(0);
  for (size_t i = first + 1; i < k.cards.size(); ++i) {
    const DeckCard p(*s.deck, k, i, {20, 20}, {"A", "O"});
    const double a = sfa * (p.real(0, 0) + offa), o = sfo * (p.real(1, 0) + offo);
    if (!curve.x.empty() && !(a > curve.x.back()))
      p.fail(0, "the abscissas must increase (" + number(a) + " after " + number(curve.x.back()) +
                    ")");
    curve.x.push_back(a), curve.y.push_back(o);
  }
  if (curve.x.size() < 2) c.fail(0, "a curve needs at least two points");
}

}  // namespace

std::vector<KeywordHandler> materialKeywords() {
  return {
      {{"MAT_ELASTIC", "MID RO E PR", "Type Elastic"}, matElastic, {"MAT_001"}},
      {{"MAT_PLASTIC_KINEMATIC", "MID RO E PR SIGY ETAN BETA (1); FS",
        "Type Elastic-Plastic, FS as 'Erosion Plastic Strain'"},
       matPlasticKinematic,
       {"MAT_003"}},
      {{"MAT_NULL", "MID RO PC (MU TEROD CEROD YM PR: 0)",
        "Type Fluid with 'Pressure Cutoff' PC; the EOS of its part's EOSID"},
       matNull,
       {"MAT_009"}},
      {{"MAT_JOHNSON_COOK",
        "MID RO G E PR; A B N C M TM TR EPSO; CP PC SPALL (1) D1-D4; D5 EFMIN NUMINT",
        "Type Johnson-Cook (E and PR from G and the EOS's bulk modulus when E is blank), the "
        "part's EOS; D1-D5 with the triaxiality positive in tension, as Johnson and Cook's "
        "(D3 < 0 for metals); NUMINT as the shell parts' 'Failed Layers'"},
       matJohnsonCook,
       {"MAT_015"}},
      {{"MAT_RIGID", "MID RO E PR; CMO (0, 1) CON1 CON2",
        "Type Rigid: its part's 'Rigid Body' Motion Free (CON1, CON2 as its 'Constrained "
        "Translations', 'Constrained Rotations') or Prescribed (all six constrained, or each "
        "degree of freedom constrained or given by *BOUNDARY_PRESCRIBED_MOTION_RIGID)"},
       matRigid,
       {"MAT_020"}},
      {{"MAT_PIECEWISE_LINEAR_PLASTICITY", "MID RO E PR SIGY ETAN FAIL; LCSS; EPS1-8; ES1-8",
        "Type Piecewise-Linear Plastic with the curve LCSS (plastic strain, yield stress) or the "
        "EPS/ES points, else Elastic-Plastic (bilinear: SIGY, ETAN); FAIL as 'Erosion Plastic "
        "Strain'"},
       matPiecewiseLinear,
       {"MAT_024"}},
      {{"EOS_GRUNEISEN", "EOSID C S1 S2 S3 GAMAO A E0; V0 (1)",
        "EOS Mie-Gruneisen of the parts naming it, E0 / RO as its specific E0 (a warning "
        "when GAMAO or A is given: Shrike's energy term is rho e, LS-DYNA's rho0 e)"},
       eosGruneisen,
       {"EOS_004"}},
      {{"EOS_LINEAR_POLYNOMIAL", "EOSID C0-C6; E0 V0 (1)",
        "EOS Linear Polynomial; E0 / RO as the SPH parts' 'Initial Specific Energy'"},
       eosLinearPolynomial,
       {"EOS_001"}},
      {{"EOS_TABULATED", "EOSID GAMA E0 V0 (1); EV1-EV10; C1-C10; T1-T10",
        "EOS Tabulated ('Volumetric Strains', 'Cold Pressures', 'Thermal Terms', 'Gamma'; E0 / "
        "RO as its E0)"},
       eosTabulated,
       {"EOS_009"}},
      {{"DEFINE_CURVE", "LCID SFA SFO OFFA OFFO; A O ...",
        "a curve (x = SFA (A + OFFA), y = SFO (O + OFFO)); no keyword read uses one yet (a "
        "warning)"},
       defineCurve,
       {}},
  };
}

}  // namespace shrike::lsdyna

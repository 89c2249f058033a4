// The LS-DYNA importer's contacts: *CONTACT_AUTOMATIC_NODES_TO_SURFACE and
// *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE, mapped to the nearest Shrike contact when the model is
// assembled (LsDynaImport.cpp): SPH slaves give 'Particles to Surface', FE slaves 'Nodes to
// Surface' (symmetric for SURFACE_TO_SURFACE). core/io/LsDynaModel.hpp.
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/io/LsDynaModel.hpp"

namespace shrike::lsdyna {

namespace {

// Cards: [ID card when _ID/_TITLE]; SSID MSID SSTYP MSTYP SBOXID MBOXID SPR MPR; FS FD DC VC VDC
// PENCHK BT DT; SFS SFM SST MST SFST SFMT FSF VSF; optional card A: SOFT SOFSCL LCIDAB MAXPAR
// SBOPT DEPTH BSORT FRCFRQ.
void contact(Model& s, const DeckKeyword& k, size_t first, bool surfaceToSurface) {
  ContactRec r;
  r.surfaceToSurface = surfaceToSurface;
  r.name = s.title.empty() ? "contact_" + std::to_string(s.contacts.size() + 1) : s.title;
  if (k.cards.size() < first + 3)
    throw InputError(k.where() + ": " + std::to_string(k.cards.size() - first) +
                     " card(s): a contact needs three (SSID MSID ...; FS FD ...; SFS SFM ...)");
  const DeckCard c(*s.deck, k, first, std::vector<int>(8, 10),
                   {"SSID", "MSID", "SSTYP", "MSTYP", "SBOXID", "MBOXID", "SPR", "MPR"});
  r.where = c.where(0);
  r.ssid = c.integer(0, 0), r.msid = c.integer(1, 0);
  r.sstyp = int(c.integer(2, 0)), r.mstyp = int(c.integer(3, 0));
  if (r.ssid <= 0) c.fail(0, "the slave SSID must be a positive id");
  if (r.msid <= 0) c.fail(1, "the master MSID must be a positive id");
  if (!(r.sstyp >= 0 && r.sstyp <= 3) && !(r.sstyp == 4 && !surfaceToSurface))
    c.fail(2, "SSTYP = " + std::to_string(r.sstyp) +
                  " is not supported: 0 (segment set), 1 (shell set), 2 (part set), 3 (part)" +
                  (surfaceToSurface ? "" : " or 4 (node set)"));
  if (!(r.mstyp >= 0 && r.mstyp <= 3))
    c.fail(3, "MSTYP = " + std::to_string(r.mstyp) +
                  " is not supported: 0 (segment set), 1 (shell set), 2 (part set) or 3 (part)");
  unsupported(s, c, 4, 0, "contact boxes");
  unsupported(s, c, 5, 0, "contact boxes");
  // SPR, MPR: the interface forces in the output (Shrike's time history always has them).
  const DeckCard d(*s.deck, k, first + 1, std::vector<int>(8, 10),
                   {"FS", "FD", "DC", "VC", "VDC", "PENCHK", "BT", "DT"});
  r.fs = d.real(0, 0), r.fd = d.real(1, 0), r.dc = d.real(2, 0), r.vdc = d.real(4, 0);
  if (r.fs < 0) d.fail(0, "the static friction FS must not be negative");
  if (r.fd < 0) d.fail(1, "the dynamic friction FD must not be negative");
  if (r.dc < 0) d.fail(2, "the decay coefficient DC must not be negative");
  if (!(r.vdc >= 0 && r.vdc <= 100)) d.fail(4, "VDC is a percentage of critical damping: 0 to 100");
  unsupported(s, d, 3, 0, "viscous friction");
  unsupported(s, d, 5, 0, "penetration checks");
  unsupported(s, d, 6, 0, "contacts are active from the start");
  unsupported(s, d, 7, 1e20, "contacts are active to the end");
  const DeckCard e(*s.deck, k, first + 2, std::vector<int>(8, 10),
                   {"SFS", "SFM", "SST", "MST", "SFST", "SFMT", "FSF", "VSF"});
  r.sfs = e.real(0, 1);
  if (!(r.sfs > 0)) e.fail(0, "the scale factor SFS must be positive");
  unsupported(s, e, 1, 1, "Shrike's contact has one stiffness scale: SFS");
  unsupported(s, e, 2, 0, "contact thicknesses are the elements' and the particles'");
  unsupported(s, e, 3, 0, "contact thicknesses are the elements' and the particles'");
  unsupported(s, e, 4, 1, "contact thicknesses are the elements' and the particles'");
  unsupported(s, e, 5, 1, "contact thicknesses are the elements' and the particles'");
  unsupported(s, e, 6, 1, "friction scale factors");
  unsupported(s, e, 7, 1, "viscous friction");
  if (first + 3 < k.cards.size()) {
    const DeckCard a(*s.deck, k, first + 3, std::vector<int>(8, 10),
                     {"SOFT", "SOFSCL", "LCIDAB", "MAXPAR", "SBOPT", "DEPTH", "BSORT", "FRCFRQ"});
    r.soft = int(a.integer(0, 0));
    if (r.soft != 0 && r.soft != 1)
      a.fail(0, "SOFT = " + std::to_string(r.soft) +
                    " is not supported: Shrike's stiffness is the larger of the segment stiffness "
                    "and the soft-constraint one (SOFT = 1)");
    r.sofscl = a.real(1, 0.1);
    if (!(r.sofscl > 0 && r.sofscl <= 1)) a.fail(1, "SOFSCL must lie in (0, 1]");
    unsupported(s, a, 2, 0, "airbag curves");
    unsupported(s, a, 3, 1.025, "segment search");
    unsupported(s, a, 4, 2, "segment search");
    unsupported(s, a, 5, 2, "segment search");
    unsupported(s, a, 6, 0, "Shrike's bucket search interval is its own");
    unsupported(s, a, 7, 1, "penalty updates");
    if (first + 4 < k.cards.size())
      throw InputError(k.where() + ": optional cards B and beyond are not supported");
  }
  if (r.soft == 0)
    s.warnings.push_back(r.where +
                         ": SOFT = 0: Shrike's contact stiffness is the larger of the "
                         "segment stiffness and the soft-constraint stiffness (as "
                         "LS-DYNA's SOFT = 1 with SOFSCL " +
                         number(r.sofscl) + ")");
  s.contacts.push_back(r);
}

}  // namespace

std::vector<KeywordHandler> contactKeywords() {
  return {
      {{"CONTACT_AUTOMATIC_NODES_TO_SURFACE",
        "SSID MSID SSTYP (0-4) MSTYP (0-3); FS FD DC VDC; SFS; SOFT (0, 1) SOFSCL",
        "'Particles to Surface' (SPH slaves) or 'Nodes to Surface' (FE slaves): Static and "
        "Dynamic Friction, Decay Coefficient, Damping = VDC / 100, Penalty Scale = 0.1 SFS (SLSFAC "
        "0.1), "
        "Soft Scale = SOFSCL"},
       [](Model& s, const DeckKeyword& k, size_t f) { contact(s, k, f, false); },
       {}},
      {{"CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", "as NODES_TO_SURFACE (SSTYP 0-3)",
        "as NODES_TO_SURFACE, 'Nodes to Surface' with 'Symmetric' for FE slaves"},
       [](Model& s, const DeckKeyword& k, size_t f) { contact(s, k, f, true); },
       {}},
  };
}

}  // namespace shrike::lsdyna

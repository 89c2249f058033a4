// The fan of core/meshgen/Generators.hpp: a HEX8 hub ring and flat, twisted HEX8 blades.
#include <cmath>

#include "core/Error.hpp"
#include "core/meshgen/Generators.hpp"

namespace shrike {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Reference-cube corners of the Exodus HEX8 in node order, 0/1 per structured index direction.
constexpr int kCorner01[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

void addNode(MeshData& m, double x, double y, double z) {
  m.x.push_back(x);
  m.y.push_back(y);
  m.z.push_back(z);
  m.nodeIds.push_back(m.numNodes());
}

void check(bool ok, const std::string& what) {
  if (!ok) throw InputError("mesh generator fan: " + what);
}

// One HEX8 block over a structured index space of n[0] x n[1] x n[2] cells; node(i, j, k) maps
// a corner to its node index (wrapping for periodic directions). orientHexes then fixes any
// element whose (i, j, k) frame is left-handed, so callers need not reason about handedness.
template <class Node>
MeshBlock structuredHexes(const std::string& name, const int n[3], Node node) {
  MeshBlock b;
  b.id = 1;
  b.name = name;
  b.type = ElementType::Hex8;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& c : kCorner01)
          b.connectivity.push_back(node(i + c[0], j + c[1], k + c[2]));
  return b;
}

void numberElements(MeshBlock& b, int first) {
  b.elementIds.resize(b.numElements());
  for (int e = 0; e < b.numElements(); ++e) b.elementIds[e] = first + e;
}

}  // namespace

MeshData fan(const FanSpec& s, const std::string& bladesName, const std::string& hubName) {
  check(s.blades >= 1, "blades must be at least 1");
  check(s.tipRadius > s.hubRadius && s.hubRadius > 0, "need 0 < hubRadius < tipRadius");
  check(s.hubThickness > 0 && s.hubThickness < s.hubRadius, "need 0 < hubThickness < hubRadius");
  check(s.hubLength > 0 && s.chord > 0 && s.thickness > 0,
        "hubLength, chord and thickness must be positive");
  check(s.radialCells >= 1 && s.chordCells >= 1 && s.thicknessCells >= 1 && s.hubAxialCells >= 1 &&
            s.hubRadialCells >= 1,
        "cell counts must be at least 1");
  check(s.hubCircumferentialCells >= 3, "hubCircumferentialCells must be at least 3");

  // --- Hub: structured in (axial, radial, angle), the angle periodic. --------------------------
  MeshData hub;
  const int na = s.hubAxialCells, nr = s.hubRadialCells, nt = s.hubCircumferentialCells;
  const double rIn = s.hubRadius - s.hubThickness, x0 = s.axialPosition - s.hubLength / 2;
  for (int it = 0; it < nt; ++it)
    for (int ir = 0; ir <= nr; ++ir)
      for (int ia = 0; ia <= na; ++ia) {
        const double th = 2 * kPi * it / nt, r = rIn + s.hubThickness * ir / nr;
        addNode(hub, x0 + s.hubLength * ia / na, r * std::cos(th), r * std::sin(th));
      }
  const int hubCells[3] = {na, nr, nt};
  auto hubNode = [&](int ia, int ir, int it) {
    return ((it % nt) * (nr + 1) + ir) * (na + 1) + ia;
  };
  hub.blocks.push_back(structuredHexes(hubName, hubCells, hubNode));
  numberElements(hub.blocks[0], 1);
  orientHexes(hub, 0);
  NodeSetData inner;
  inner.id = 1;
  inner.name = hubName + "_inner";
  for (int it = 0; it < nt; ++it)
    for (int ia = 0; ia <= na; ++ia) inner.nodes.push_back(hubNode(ia, 0, it));
  hub.nodeSets.push_back(std::move(inner));

  // --- Blades: structured in (radius, chord, thickness), one after the other. -----------------
  MeshData blades;
  const int ni = s.radialCells, nj = s.chordCells, nk = s.thicknessCells;
  const double deg = kPi / 180;
  MeshBlock all;
  for (int bl = 0; bl < s.blades; ++bl) {
    const double phi = 2 * kPi * bl / s.blades;
    // Radial and tangential unit vectors of this blade; the axis is +x.
    const double er[3] = {0, std::cos(phi), std::sin(phi)},
                 et[3] = {0, -std::sin(phi), std::cos(phi)};
    const int first = blades.numNodes();
    for (int k = 0; k <= nk; ++k)
      for (int j = 0; j <= nj; ++j)
        for (int i = 0; i <= ni; ++i) {
          const double f = double(i) / ni, r = s.hubRadius + (s.tipRadius - s.hubRadius) * f;
          const double beta = (s.staggerHubDeg + (s.staggerTipDeg - s.staggerHubDeg) * f) * deg;
          const double sc = s.chord * (double(j) / nj - 0.5);      // along the chord line
          const double tt = s.thickness * (double(k) / nk - 0.5);  // across the plate
          // Chord direction cos(beta) e_x + sin(beta) e_t, plate normal -sin(beta) e_x + ...
          const double ax = sc * std::cos(beta) - tt * std::sin(beta);
          const double tg = sc * std::sin(beta) + tt * std::cos(beta);
          addNode(blades, s.axialPosition + ax, r * er[1] + tg * et[1], r * er[2] + tg * et[2]);
        }
    const int cells[3] = {ni, nj, nk};
    MeshBlock one = structuredHexes(bladesName, cells, [&](int i, int j, int k) {
      return first + (k * (nj + 1) + j) * (ni + 1) + i;
    });
    all.connectivity.insert(all.connectivity.end(), one.connectivity.begin(),
                            one.connectivity.end());
  }
  // The blade roots (i = 0 of every blade): where a deformable blade is tied to the hub.
  NodeSetData root;
  root.id = 1;
  root.name = bladesName + "_root";
  for (int bl = 0; bl < s.blades; ++bl)
    for (int k = 0; k <= nk; ++k)
      for (int j = 0; j <= nj; ++j)
        root.nodes.push_back(bl * (ni + 1) * (nj + 1) * (nk + 1) + (k * (nj + 1) + j) * (ni + 1));
  blades.nodeSets.push_back(std::move(root));
  all.id = 1;
  all.name = bladesName;
  all.type = ElementType::Hex8;
  numberElements(all, 1);
  blades.blocks.push_back(std::move(all));
  orientHexes(blades, 0);

  // append shifts the blades' block id (2), node and element ids after the hub's.
  hub.append(blades);
  SideSetData hubSurface = exteriorFaces(hub, 0, hubName + "_surface");
  SideSetData bladeSurface = exteriorFaces(hub, 1, bladesName + "_surface");
  hubSurface.id = 1;
  bladeSurface.id = 2;
  hub.sideSets.push_back(std::move(hubSurface));
  hub.sideSets.push_back(std::move(bladeSurface));
  return hub;
}

}  // namespace shrike

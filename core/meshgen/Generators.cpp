#include "core/meshgen/Generators.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <unistd.h>

#include "core/Error.hpp"

namespace shrike {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Inside-or-on tolerance of the lattice tests, relative to dx: a centre that falls exactly on a
// boundary (a box whose size is a multiple of dx/2) must not depend on round-off.
constexpr double kLatticeTol = 1e-9;

// Reference-cube corners of the Exodus HEX8, in node order.
constexpr int kCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
// Exodus HEX8 sides 1..6, 0-based local nodes, ordered so the face normal points outwards.
constexpr int kHexSide[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6},
                                {0, 4, 7, 3}, {0, 3, 2, 1}, {4, 5, 6, 7}};

[[noreturn]] void fail(const std::string& generator, const std::string& what) {
  throw InputError("mesh generator " + generator + ": " + what);
}

std::string str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

Point3 sub(const Point3& a, const Point3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Point3& a, const Point3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm(const Point3& a) {
  return std::sqrt(dot(a, a));
}
double det3(const Point3& a, const Point3& b, const Point3& c) {
  return dot(a, cross(b, c));
}

void addNode(MeshData& m, const Point3& p) {
  m.x.push_back(p[0]);
  m.y.push_back(p[1]);
  m.z.push_back(p[2]);
  m.nodeIds.push_back(m.numNodes());
}

void numberElements(MeshBlock& b) {
  b.elementIds.resize(b.numElements());
  for (int e = 0; e < b.numElements(); ++e) b.elementIds[e] = e + 1;
}

void checkBlock(const MeshData& m, int blockIndex, ElementType type, const char* what) {
  if (blockIndex < 0 || blockIndex >= int(m.blocks.size()))
    throw InputError(std::string(what) + ": block index " + std::to_string(blockIndex) +
                     " out of range (mesh has " + std::to_string(m.blocks.size()) + " blocks)");
  if (m.blocks[blockIndex].type != type)
    throw InputError(std::string(what) + ": block '" + m.blocks[blockIndex].name + "' is " +
                     exodusName(m.blocks[blockIndex].type) + ", not " + exodusName(type));
}

// The 8 corner coordinates of element e of a HEX8 block.
std::array<Point3, 8> hexNodes(const MeshData& m, const MeshBlock& b, int e) {
  std::array<Point3, 8> p;
  for (int a = 0; a < 8; ++a) {
    const int n = b.connectivity[8 * e + a];
    p[a] = {m.x[n], m.y[n], m.z[n]};
  }
  return p;
}

// Jacobian matrix (columns d x / d xi, d x / d eta, d x / d zeta) of the trilinear map at xi.
std::array<Point3, 3> hexJacobian(const std::array<Point3, 8>& p, const Point3& xi) {
  std::array<Point3, 3> J{};
  for (int a = 0; a < 8; ++a) {
    const double s[3] = {1 + kCorner[a][0] * xi[0], 1 + kCorner[a][1] * xi[1],
                         1 + kCorner[a][2] * xi[2]};
    const double dN[3] = {kCorner[a][0] * s[1] * s[2] / 8, kCorner[a][1] * s[0] * s[2] / 8,
                          kCorner[a][2] * s[0] * s[1] / 8};
    for (int d = 0; d < 3; ++d)
      for (int c = 0; c < 3; ++c) J[d][c] += dN[d] * p[a][c];
  }
  return J;
}

Point3 hexMap(const std::array<Point3, 8>& p, const Point3& xi) {
  Point3 x{0, 0, 0};
  for (int a = 0; a < 8; ++a) {
    const double N =
        (1 + kCorner[a][0] * xi[0]) * (1 + kCorner[a][1] * xi[1]) * (1 + kCorner[a][2] * xi[2]) / 8;
    for (int c = 0; c < 3; ++c) x[c] += N * p[a][c];
  }
  return x;
}

// Whether q lies in the element (within tol in reference coordinates): Newton on the trilinear
// map from the centre. Degenerate or non-converging elements report "outside", which is the safe
// answer for a fill (a missing particle, never one outside the body).
bool insideHex(const std::array<Point3, 8>& p, const Point3& q, double tol) {
  Point3 xi{0, 0, 0};
  for (int it = 0; it < 30; ++it) {
    const Point3 r = sub(hexMap(p, xi), q);
    const auto J = hexJacobian(p, xi);
    const double d = det3(J[0], J[1], J[2]);
    if (!(std::abs(d) > 0)) return false;
    // Cramer's rule on (dx/dxi) dxi = r: J[d] is the column d x / d xi_d.
    const Point3 dxi{det3(r, J[1], J[2]) / d, det3(J[0], r, J[2]) / d, det3(J[0], J[1], r) / d};
    for (int c = 0; c < 3; ++c) xi[c] -= dxi[c];
    if (std::abs(xi[0]) > 3 || std::abs(xi[1]) > 3 || std::abs(xi[2]) > 3) return false;
    if (std::max({std::abs(dxi[0]), std::abs(dxi[1]), std::abs(dxi[2])}) < 1e-12) break;
  }
  return std::abs(xi[0]) <= 1 + tol && std::abs(xi[1]) <= 1 + tol && std::abs(xi[2]) <= 1 + tol;
}

// A right-handed orthonormal frame (e1, e2, e3) with e3 along `axis`; e1 is built from the global
// axis least aligned with `axis`, so axis = +z gives the global frame.
std::array<Point3, 3> frameAlong(Point3 axis, const std::string& generator) {
  const double n = norm(axis);
  if (!(n > 0)) fail(generator, "the axis must be a non-zero vector");
  for (auto& c : axis) c /= n;
  int least = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(axis[c]) < std::abs(axis[least])) least = c;
  Point3 e1{0, 0, 0};
  e1[least] = 1;
  const double proj = dot(e1, axis);
  for (int c = 0; c < 3; ++c) e1[c] -= proj * axis[c];
  const double n1 = norm(e1);
  for (auto& c : e1) c /= n1;
  return {e1, cross(axis, e1), axis};
}

// The most items (particles, elements, nodes) one generator makes: every rank builds the whole
// model before the decomposition, and ids are 32-bit; a spacing far too small for the shape
// would otherwise exhaust the memory (or overflow the counts) instead of giving a message.
constexpr double kMaxItems = 1e9;
// Bytes one item takes while the model is built (every rank holds the whole model until the
// decomposition): a particle 890 B in the solver (docs/performance.md) plus the mesh as read and
// the generator's points; an element its fields and connectivity; a node its fields.
double bytesPerItem(const std::string& what) {
  if (what == "particles" || what == "lattice cells") return 1100;
  if (what == "nodes") return 300;
  return 450;  // elements
}
double physicalMemory() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? double(pages) * double(size) : 0.0;
}
void checkCount(double n, const std::string& generator, const std::string& what) {
  if (!(n <= kMaxItems))
    fail(generator, "would make " + str(n) + " " + what + ", more than the " + str(kMaxItems) +
                        " one part may have (is the spacing or the cell count much too fine?)");
  // The memory they need, before anything is allocated (a bad_alloc would be all the user saw).
  const double need = n * bytesPerItem(what), have = physicalMemory();
  if (have > 0 && need > 0.8 * have) {
    std::ostringstream m;
    m.precision(3);
    m << "would make " << n << " " << what << ", about " << need / 1073741824.0
      << " GiB while the model is built on every rank, more than this machine's memory ("
      << have / 1073741824.0
      << " GiB; 80 % of it is the limit): is the spacing or the cell count much "
         "too fine?";
    fail(generator, m.str());
  }
}

void checkDx(double dx, const std::string& generator) {
  if (!(dx > 0)) fail(generator, "particle spacing dx must be positive, got " + str(dx));
}

}  // namespace

MeshData particleMesh(const std::string& name, const std::vector<Point3>& points,
                      const std::vector<double>& radii, const std::vector<double>& volumes) {
  MeshData m;
  MeshBlock b;
  b.id = 1;
  b.name = name;
  b.type = ElementType::Sphere;
  b.attributeNames = {"radius", "volume"};
  NodeSetData all;
  all.id = 1;
  all.name = name + "_all";
  for (size_t k = 0; k < points.size(); ++k) {
    b.connectivity.push_back(m.numNodes());
    all.nodes.push_back(m.numNodes());
    addNode(m, points[k]);
    b.attributes.push_back(radii[k]);
    b.attributes.push_back(volumes[k]);
  }
  numberElements(b);
  m.blocks.push_back(std::move(b));
  m.nodeSets.push_back(std::move(all));
  return m;
}

namespace {

// A lattice of spacing dx: every particle of radius dx/2 and volume dx^3.
MeshData particleMesh(const std::string& name, const std::vector<Point3>& points, double dx) {
  return shrike::particleMesh(name, points, std::vector<double>(points.size(), dx / 2),
                              std::vector<double>(points.size(), dx * dx * dx));
}

// The cell centres (i + 1/2) dx, i in [-n, n), of a lattice symmetric about the local origin,
// kept where inside(u, v, w) holds, mapped to origin + u e1 + v e2 + w e3. `halfExtent` bounds
// the shape along each local direction (so a long thin cylinder scans a thin lattice).
template <class Inside>
std::vector<Point3> symmetricLattice(const Point3& origin, const std::array<Point3, 3>& e,
                                     const Point3& halfExtent, double dx, Inside inside) {
  int n[3];
  double cells = 1;
  for (int c = 0; c < 3; ++c) cells *= 2 * (std::ceil(halfExtent[c] / dx) + 1);
  checkCount(cells, "lattice", "lattice cells");
  for (int c = 0; c < 3; ++c) n[c] = int(std::ceil(halfExtent[c] / dx)) + 1;
  std::vector<Point3> pts;
  for (int k = -n[2]; k < n[2]; ++k)
    for (int j = -n[1]; j < n[1]; ++j)
      for (int i = -n[0]; i < n[0]; ++i) {
        const double u = (i + 0.5) * dx, v = (j + 0.5) * dx, w = (k + 0.5) * dx;
        if (!inside(u, v, w)) continue;
        Point3 p;
        for (int c = 0; c < 3; ++c) p[c] = origin[c] + u * e[0][c] + v * e[1][c] + w * e[2][c];
        pts.push_back(p);
      }
  return pts;
}

}  // namespace

// --- Finite-element meshes ----------------------------------------------------------------------

MeshData hexBox(const std::string& name, Point3 lo, Point3 hi, std::array<int, 3> cells) {
  for (int c = 0; c < 3; ++c) {
    if (!(hi[c] > lo[c])) fail("hexBox '" + name + "'", "hi must exceed lo in every direction");
    if (cells[c] < 1) fail("hexBox '" + name + "'", "cell counts must be at least 1");
    if (c == 2)
      checkCount((cells[0] + 1.0) * (cells[1] + 1.0) * (cells[2] + 1.0), "hexBox '" + name + "'",
                 "nodes");
  }
  const int nx = cells[0], ny = cells[1], nz = cells[2];
  auto node = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  MeshData m;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        addNode(m, {lo[0] + (hi[0] - lo[0]) * i / nx, lo[1] + (hi[1] - lo[1]) * j / ny,
                    lo[2] + (hi[2] - lo[2]) * k / nz});
  MeshBlock b;
  b.id = 1;
  b.name = name;
  b.type = ElementType::Hex8;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (int a = 0; a < 8; ++a) {
          const int* c = kCorner[a];
          b.connectivity.push_back(node(i + (c[0] > 0), j + (c[1] > 0), k + (c[2] > 0)));
        }
  numberElements(b);
  m.blocks.push_back(std::move(b));

  const char* faceName[6] = {"_xmin", "_xmax", "_ymin", "_ymax", "_zmin", "_zmax"};
  for (int f = 0; f < 6; ++f) {
    const int dir = f / 2, at = (f % 2) ? cells[dir] : 0;
    NodeSetData s;
    s.id = f + 1;
    s.name = name + faceName[f];
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
          if ((dir == 0 ? i : dir == 1 ? j : k) == at) s.nodes.push_back(node(i, j, k));
    m.nodeSets.push_back(std::move(s));
  }
  m.sideSets.push_back(exteriorFaces(m, 0, name + "_surface"));
  m.sideSets.back().id = 1;
  // One side set per face of the box, <name>_xmin ... _zmax (ids 2..7): the Exodus side of
  // each element on it (1: y-, 2: x+, 3: y+, 4: x-, 5: z-, 6: z+; kHexSide).
  const int exoSide[6] = {4, 2, 1, 3, 5, 6};
  for (int f = 0; f < 6; ++f) {
    const int dir = f / 2, at = (f % 2) ? cells[dir] - 1 : 0;
    SideSetData s;
    s.id = f + 2;
    s.name = name + faceName[f];
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          if ((dir == 0 ? i : dir == 1 ? j : k) == at) {
            s.elements.push_back((k * ny + j) * nx + i);
            s.sides.push_back(exoSide[f]);
          }
    m.sideSets.push_back(std::move(s));
  }
  return m;
}

MeshData shellPlate(const std::string& name, Point3 origin, Point3 edgeU, Point3 edgeV, int nu,
                    int nv) {
  if (nu < 1 || nv < 1) fail("shellPlate '" + name + "'", "cell counts must be at least 1");
  checkCount((nu + 1.0) * (nv + 1.0), "shellPlate '" + name + "'", "nodes");
  if (!(norm(cross(edgeU, edgeV)) > 0))
    fail("shellPlate '" + name + "'", "edgeU and edgeV must be non-zero and not parallel");
  auto node = [&](int i, int j) { return j * (nu + 1) + i; };
  MeshData m;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double u = double(i) / nu, v = double(j) / nv;
      addNode(m, {origin[0] + u * edgeU[0] + v * edgeV[0], origin[1] + u * edgeU[1] + v * edgeV[1],
                  origin[2] + u * edgeU[2] + v * edgeV[2]});
    }
  MeshBlock b;
  b.id = 1;
  b.name = name;
  b.type = ElementType::Shell4;
  // Counter-clockwise in (u, v), so the shell normal is edgeU x edgeV.
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      for (int n : {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)})
        b.connectivity.push_back(n);
  numberElements(b);
  m.blocks.push_back(std::move(b));
  const char* edgeName[4] = {"_u0", "_u1", "_v0", "_v1"};
  for (int f = 0; f < 4; ++f) {
    NodeSetData s;
    s.id = f + 1;
    s.name = name + edgeName[f];
    const bool alongV = f < 2;  // u fixed: the nodes run along v
    const int fixed = (f % 2) ? (alongV ? nu : nv) : 0;
    for (int t = 0; t <= (alongV ? nv : nu); ++t)
      s.nodes.push_back(alongV ? node(fixed, t) : node(t, fixed));
    m.nodeSets.push_back(std::move(s));
  }
  return m;
}

// --- Particle lattices --------------------------------------------------------------------------

MeshData particleBox(const std::string& name, Point3 lo, Point3 hi, double dx) {
  const std::string g = "particleBox '" + name + "'";
  checkDx(dx, g);
  std::array<int, 3> n{};
  for (int c = 0; c < 3; ++c) {
    if (!(hi[c] > lo[c])) fail(g, "hi must exceed lo in every direction");
    // Centres lo + (i + 1/2) dx <= hi (+ tolerance).
    if (c == 2) {
      double count = 1;
      for (int k = 0; k < 3; ++k) count *= std::floor((hi[k] - lo[k]) / dx - 0.5 + kLatticeTol) + 1;
      checkCount(count, g, "particles");
    }
  }
  for (int c = 0; c < 3; ++c) n[c] = int(std::floor((hi[c] - lo[c]) / dx - 0.5 + kLatticeTol)) + 1;
  std::vector<Point3> pts;
  pts.reserve(size_t(n[0]) * n[1] * n[2]);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        pts.push_back({lo[0] + (i + 0.5) * dx, lo[1] + (j + 0.5) * dx, lo[2] + (k + 0.5) * dx});
  return particleMesh(name, pts, dx);
}

MeshData particleCylinder(const std::string& name, Point3 baseCentre, Point3 axis, double radius,
                          double length, double dx) {
  const std::string g = "particleCylinder '" + name + "'";
  checkDx(dx, g);
  if (!(radius > 0) || !(length > 0)) fail(g, "radius and length must be positive");
  const auto e = frameAlong(axis, g);
  const double r2 = std::pow(radius + kLatticeTol * dx, 2), tol = kLatticeTol * dx;
  // The symmetric lattice is centred on the base; only its w > 0 half is kept.
  auto pts = symmetricLattice(baseCentre, e, {radius, radius, length}, dx,
                              [&](double u, double v, double w) {
                                return w <= length + tol && w > 0 && u * u + v * v <= r2;
                              });
  return particleMesh(name, pts, dx);
}

MeshData particleSphere(const std::string& name, Point3 centre, double radius, double dx) {
  const std::string g = "particleSphere '" + name + "'";
  checkDx(dx, g);
  if (!(radius > 0)) fail(g, "radius must be positive, got " + str(radius));
  const double r2 = std::pow(radius + kLatticeTol * dx, 2);
  const std::array<Point3, 3> e{Point3{1, 0, 0}, Point3{0, 1, 0}, Point3{0, 0, 1}};
  auto pts =
      symmetricLattice(centre, e, {radius, radius, radius}, dx,
                       [&](double u, double v, double w) { return u * u + v * v + w * w <= r2; });
  return particleMesh(name, pts, dx);
}

double birdVolume(double diameter, double totalLength) {
  const double r = diameter / 2;
  return kPi * r * r * (totalLength - diameter) + 4.0 / 3.0 * kPi * r * r * r;
}

MeshData particleBird(const std::string& name, Point3 centre, Point3 axis, double diameter,
                      double totalLength, double dx) {
  const std::string g = "particleBird '" + name + "'";
  checkDx(dx, g);
  if (!(diameter > 0) || !(totalLength >= diameter))
    fail(g, "need diameter > 0 and totalLength >= diameter, got " + str(diameter) + " and " +
                str(totalLength));
  const auto e = frameAlong(axis, g);
  const double r2 = std::pow(diameter / 2 + kLatticeTol * dx, 2);
  const double halfCyl = (totalLength - diameter) / 2;
  // Inside when the distance to the axis segment |w| <= halfCyl is at most the radius.
  auto pts = symmetricLattice(centre, e, {diameter / 2, diameter / 2, totalLength / 2}, dx,
                              [&](double u, double v, double w) {
                                const double dw = std::max(0.0, std::abs(w) - halfCyl);
                                return u * u + v * v + dw * dw <= r2;
                              });
  return particleMesh(name, pts, dx);
}

MeshData clipParticles(const MeshData& lattice, Point3 lo, Point3 hi, double dx) {
  std::vector<Point3> pts;
  const MeshBlock& b = lattice.blocks.at(0);
  for (const auto n : b.connectivity) {
    const Point3 x{lattice.x[n], lattice.y[n], lattice.z[n]};
    bool inside = true;
    for (int c = 0; c < 3; ++c) inside = inside && x[c] >= lo[c] && x[c] <= hi[c];
    if (inside) pts.push_back(x);
  }
  return particleMesh(b.name, pts, dx);
}

MeshData hexBird(const std::string& name, Point3 centre, Point3 axis, double diameter,
                 double totalLength, double size) {
  const std::string g = "hexBird '" + name + "'";
  if (!(size > 0)) fail(g, "the element size must be positive, got " + str(size));
  if (!(diameter > 0) || !(totalLength >= diameter))
    fail(g, "need diameter > 0 and totalLength >= diameter, got " + str(diameter) + " and " +
                str(totalLength));
  const auto e = frameAlong(axis, g);
  const double R = diameter / 2, Lc = totalLength - diameter;
  const int n = std::max(1, int(std::lround(R / size)));
  const int m = Lc > 1e-9 * diameter ? std::max(1, int(std::lround(Lc / size))) : 0;
  const int na = 2 * n + m, nc = 2 * n;
  checkCount((na + 1.0) * (nc + 1.0) * (nc + 1.0), g, "nodes");
  auto node = [&](int i, int j, int k) { return (k * (nc + 1) + j) * (na + 1) + i; };
  MeshData mesh;
  for (int k = 0; k <= nc; ++k)
    for (int j = 0; j <= nc; ++j)
      for (int i = 0; i <= na; ++i) {
        // Grid point q in [-1, 1]^3 (q[2] along the axis) and the axial offset of its section.
        double q[3] = {-1 + double(j) / n, -1 + double(k) / n, 0}, shift;
        if (i <= n) {
          q[2] = -1 + double(i) / n, shift = -Lc / 2;
        } else if (i >= n + m) {
          q[2] = double(i - n - m) / n, shift = Lc / 2;
        } else {
          shift = -Lc / 2 + Lc * double(i - n) / m;
        }
        const double s = std::max({std::abs(q[0]), std::abs(q[1]), std::abs(q[2])});
        const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        const double f = len > 0 ? R * ((1 - s) + s * s / len) : 0.0;
        const double loc[3] = {f * q[0], f * q[1], f * q[2] + shift};
        Point3 x;
        for (int c = 0; c < 3; ++c)
          x[c] = centre[c] + loc[0] * e[0][c] + loc[1] * e[1][c] + loc[2] * e[2][c];
        addNode(mesh, x);
      }
  MeshBlock b;
  b.id = 1;
  b.name = name;
  b.type = ElementType::Hex8;
  for (int k = 0; k < nc; ++k)
    for (int j = 0; j < nc; ++j)
      for (int i = 0; i < na; ++i)
        for (int a = 0; a < 8; ++a) {
          const int* c = kCorner[a];
          b.connectivity.push_back(node(i + (c[0] > 0), j + (c[1] > 0), k + (c[2] > 0)));
        }
  numberElements(b);
  mesh.blocks.push_back(std::move(b));
  orientHexes(mesh, 0);
  NodeSetData all;
  all.id = 1;
  all.name = name + "_all";
  for (int i = 0; i < mesh.numNodes(); ++i) all.nodes.push_back(i);
  mesh.nodeSets.push_back(std::move(all));
  mesh.sideSets.push_back(exteriorFaces(mesh, 0, name + "_surface"));
  mesh.sideSets.back().id = 1;
  return mesh;
}

MeshData particleFillHex(const MeshData& hexMesh, const std::string& block, double dx,
                         const std::string& name) {
  const std::string g = "particleFillHex '" + name + "'";
  checkDx(dx, g);
  int bi = -1;
  for (int i = 0; i < int(hexMesh.blocks.size()); ++i)
    if (hexMesh.blocks[i].name == block) bi = i;
  if (bi < 0) fail(g, "no block named '" + block + "'");
  checkBlock(hexMesh, bi, ElementType::Hex8, g.c_str());
  const MeshBlock& b = hexMesh.blocks[bi];
  if (b.numElements() == 0) return particleMesh(name, {}, dx);

  // Global lattice anchored at the block's minimum corner, as particleBox anchors at lo.
  Point3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (int n : b.connectivity) {
    const Point3 p{hexMesh.x[n], hexMesh.y[n], hexMesh.z[n]};
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
  }
  std::array<long long, 3> count{};
  checkCount((std::floor((hi[0] - lo[0]) / dx) + 2) * (std::floor((hi[1] - lo[1]) / dx) + 2) *
                 (std::floor((hi[2] - lo[2]) / dx) + 2),
             g, "lattice cells");
  for (int c = 0; c < 3; ++c) count[c] = (long long)std::floor((hi[c] - lo[c]) / dx) + 2;

  // Lattice keys (k-major, i fastest) of every particle found; sorting and removing duplicates
  // afterwards gives each particle once, whichever elements claim it, in lattice order.
  std::vector<long long> keys;
  const double tol = 1e-9;
  for (int e = 0; e < b.numElements(); ++e) {
    const auto p = hexNodes(hexMesh, b, e);
    Point3 elo = p[0], ehi = p[0];
    for (const auto& q : p)
      for (int c = 0; c < 3; ++c) elo[c] = std::min(elo[c], q[c]), ehi[c] = std::max(ehi[c], q[c]);
    std::array<long long, 3> i0{}, i1{};
    for (int c = 0; c < 3; ++c) {
      i0[c] = std::max(0LL, (long long)std::floor((elo[c] - lo[c]) / dx - 0.5) - 1);
      i1[c] = std::min(count[c] - 1, (long long)std::ceil((ehi[c] - lo[c]) / dx - 0.5) + 1);
    }
    for (long long k = i0[2]; k <= i1[2]; ++k)
      for (long long j = i0[1]; j <= i1[1]; ++j)
        for (long long i = i0[0]; i <= i1[0]; ++i) {
          const Point3 q{lo[0] + (i + 0.5) * dx, lo[1] + (j + 0.5) * dx, lo[2] + (k + 0.5) * dx};
          bool inBox = true;
          for (int c = 0; c < 3; ++c)
            inBox = inBox && q[c] >= elo[c] - kLatticeTol * dx && q[c] <= ehi[c] + kLatticeTol * dx;
          if (inBox && insideHex(p, q, tol)) keys.push_back((k * count[1] + j) * count[0] + i);
        }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<Point3> pts;
  pts.reserve(keys.size());
  for (long long key : keys) {
    const long long i = key % count[0], j = (key / count[0]) % count[1],
                    k = key / (count[0] * count[1]);
    pts.push_back({lo[0] + (i + 0.5) * dx, lo[1] + (j + 0.5) * dx, lo[2] + (k + 0.5) * dx});
  }
  return particleMesh(name, pts, dx);
}

std::array<double, 8> hexShape(const Point3& xi) {
  std::array<double, 8> N{};
  for (int a = 0; a < 8; ++a)
    N[size_t(a)] =
        (1 + kCorner[a][0] * xi[0]) * (1 + kCorner[a][1] * xi[1]) * (1 + kCorner[a][2] * xi[2]) / 8;
  return N;
}

// Each sub-cell of the reference cube, [a, a + w] per direction with w = 2 / n: its volume and
// first moment by 2 x 2 x 2 Gauss points, exact for the trilinear map (det J is of degree 2 and
// x det J of degree 3 in each reference coordinate), so the sub-cells' volumes sum to the
// element's and their centroids to its centre, to round-off.
bool hexSubCells(const std::array<Point3, 8>& p, int n, std::vector<HexSubCell>& out) {
  out.clear();
  const double w = 2.0 / n, q = 1 / std::sqrt(3.0);
  bool ok = true;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        HexSubCell c;
        c.xi = {-1 + (i + 0.5) * w, -1 + (j + 0.5) * w, -1 + (k + 0.5) * w};
        double vol = 0;
        Point3 moment{0, 0, 0};
        for (int a = 0; a < 8; ++a) {
          const Point3 xi{c.xi[0] + 0.5 * w * q * kCorner[a][0],
                          c.xi[1] + 0.5 * w * q * kCorner[a][1],
                          c.xi[2] + 0.5 * w * q * kCorner[a][2]};
          const auto J = hexJacobian(p, xi);
          const double dv = det3(J[0], J[1], J[2]) * (0.125 * w * w * w);
          ok = ok && dv > 0;
          const Point3 x = hexMap(p, xi);
          vol += dv;
          for (int d = 0; d < 3; ++d) moment[d] += dv * x[d];
        }
        c.volume = vol;
        c.centroid = {moment[0] / vol, moment[1] / vol, moment[2] / vol};
        out.push_back(c);
      }
  return ok;
}

MeshData particlesFromHex(const MeshData& hexMesh, const std::string& block, int perEdge,
                          const std::string& name) {
  const std::string g = "particlesFromHex '" + name + "'";
  if (perEdge < 1 || perEdge > 10)
    fail(g, "particles per element edge must be 1 to 10, got " + std::to_string(perEdge));
  int bi = -1;
  for (int i = 0; i < int(hexMesh.blocks.size()); ++i)
    if (hexMesh.blocks[i].name == block) bi = i;
  if (bi < 0) fail(g, "no block named '" + block + "'");
  checkBlock(hexMesh, bi, ElementType::Hex8, g.c_str());
  const MeshBlock& b = hexMesh.blocks[bi];
  checkCount(double(b.numElements()) * perEdge * perEdge * perEdge, g, "particles");
  std::vector<Point3> points;
  std::vector<double> radii, volumes;
  std::vector<HexSubCell> cells;
  for (int e = 0; e < b.numElements(); ++e) {
    if (!hexSubCells(hexNodes(hexMesh, b, e), perEdge, cells))
      fail(g, "element " + std::to_string(b.elementIds.empty() ? e + 1 : b.elementIds[size_t(e)]) +
                  " of block '" + block + "' is inverted or degenerate (det J <= 0 inside it)");
    for (const auto& c : cells) {
      points.push_back(c.centroid);
      radii.push_back(0.5 * std::cbrt(c.volume));
      volumes.push_back(c.volume);
    }
  }
  return particleMesh(name, points, radii, volumes);
}

// --- Checks and tools ---------------------------------------------------------------------------

std::vector<double> hexCornerJacobians(const MeshData& mesh, int blockIndex) {
  checkBlock(mesh, blockIndex, ElementType::Hex8, "hexCornerJacobians");
  const MeshBlock& b = mesh.blocks[blockIndex];
  std::vector<double> out;
  out.reserve(8 * b.numElements());
  for (int e = 0; e < b.numElements(); ++e) {
    const auto p = hexNodes(mesh, b, e);
    for (int a = 0; a < 8; ++a) {
      const Point3 xi{double(kCorner[a][0]), double(kCorner[a][1]), double(kCorner[a][2])};
      const auto J = hexJacobian(p, xi);
      out.push_back(det3(J[0], J[1], J[2]));
    }
  }
  return out;
}

double minHexJacobian(const MeshData& mesh, int blockIndex) {
  const auto j = hexCornerJacobians(mesh, blockIndex);
  return j.empty() ? 0.0 : *std::min_element(j.begin(), j.end());
}

double meshVolume(const MeshData& mesh, int blockIndex) {
  checkBlock(mesh, blockIndex, ElementType::Hex8, "meshVolume");
  const MeshBlock& b = mesh.blocks[blockIndex];
  const double g = 1 / std::sqrt(3.0);
  double v = 0;
  for (int e = 0; e < b.numElements(); ++e) {
    const auto p = hexNodes(mesh, b, e);
    for (int a = 0; a < 8; ++a) {
      const auto J = hexJacobian(p, {g * kCorner[a][0], g * kCorner[a][1], g * kCorner[a][2]});
      v += det3(J[0], J[1], J[2]);  // unit Gauss weights
    }
  }
  return v;
}

double shellArea(const MeshData& mesh, int blockIndex) {
  checkBlock(mesh, blockIndex, ElementType::Shell4, "shellArea");
  const MeshBlock& b = mesh.blocks[blockIndex];
  double area = 0;
  for (int e = 0; e < b.numElements(); ++e) {
    Point3 p[4];
    for (int a = 0; a < 4; ++a) {
      const int n = b.connectivity[4 * e + a];
      p[a] = {mesh.x[n], mesh.y[n], mesh.z[n]};
    }
    area += 0.5 * (norm(cross(sub(p[1], p[0]), sub(p[2], p[0]))) +
                   norm(cross(sub(p[2], p[0]), sub(p[3], p[0]))));
  }
  return area;
}

int orientHexes(MeshData& mesh, int blockIndex) {
  checkBlock(mesh, blockIndex, ElementType::Hex8, "orientHexes");
  MeshBlock& b = mesh.blocks[blockIndex];
  int flipped = 0;
  for (int e = 0; e < b.numElements(); ++e) {
    const auto J = hexJacobian(hexNodes(mesh, b, e), {0, 0, 0});
    if (det3(J[0], J[1], J[2]) >= 0) continue;
    // Swapping the two faces mirrors the reference cube in zeta: the map's orientation flips.
    for (int a = 0; a < 4; ++a) std::swap(b.connectivity[8 * e + a], b.connectivity[8 * e + a + 4]);
    ++flipped;
  }
  return flipped;
}

SideSetData exteriorFaces(const MeshData& mesh, int blockIndex, const std::string& name) {
  checkBlock(mesh, blockIndex, ElementType::Hex8, "exteriorFaces");
  const MeshBlock& b = mesh.blocks[blockIndex];
  int offset = 0;
  for (int i = 0; i < blockIndex; ++i) offset += mesh.blocks[i].numElements();
  // A face is exterior when no other element of the block has the same four nodes.
  std::map<std::array<int, 4>, int> uses;
  auto key = [&](int e, int s) {
    std::array<int, 4> k;
    for (int a = 0; a < 4; ++a) k[a] = b.connectivity[8 * e + kHexSide[s][a]];
    std::sort(k.begin(), k.end());
    return k;
  };
  for (int e = 0; e < b.numElements(); ++e)
    for (int s = 0; s < 6; ++s) ++uses[key(e, s)];
  SideSetData out;
  out.id = 1;
  out.name = name;
  for (int e = 0; e < b.numElements(); ++e)
    for (int s = 0; s < 6; ++s)
      if (uses[key(e, s)] == 1) {
        out.elements.push_back(offset + e);
        out.sides.push_back(s + 1);
      }
  return out;
}

}  // namespace shrike

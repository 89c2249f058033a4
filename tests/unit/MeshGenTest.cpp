// The mesh generators: counts, volumes, orientation, sets, and the fan's geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "core/Error.hpp"
#include "core/meshgen/Generators.hpp"

using namespace shrike;

namespace {

constexpr double kPi = 3.14159265358979323846;

Point3 nodeAt(const MeshData& m, int n) {
  return {m.x[n], m.y[n], m.z[n]};
}

const NodeSetData* nodeSet(const MeshData& m, const std::string& name) {
  for (const auto& s : m.nodeSets)
    if (s.name == name) return &s;
  return nullptr;
}

const SideSetData* sideSet(const MeshData& m, const std::string& name) {
  for (const auto& s : m.sideSets)
    if (s.name == name) return &s;
  return nullptr;
}

// Smallest distance between two particles, by binning into cells of size dx (pairs closer than
// dx are in neighbouring cells).
double minSpacing(const MeshData& m, double dx) {
  std::map<std::tuple<long, long, long>, std::vector<int>> bins;
  auto cell = [&](int n) {
    return std::make_tuple(long(std::floor(m.x[n] / dx)), long(std::floor(m.y[n] / dx)),
                           long(std::floor(m.z[n] / dx)));
  };
  for (int n = 0; n < m.numNodes(); ++n) bins[cell(n)].push_back(n);
  double best = 1e300;
  for (int n = 0; n < m.numNodes(); ++n) {
    const auto [i, j, k] = cell(n);
    for (long a = i - 1; a <= i + 1; ++a)
      for (long b = j - 1; b <= j + 1; ++b)
        for (long c = k - 1; c <= k + 1; ++c) {
          auto it = bins.find({a, b, c});
          if (it == bins.end()) continue;
          for (int o : it->second)
            if (o != n)
              best = std::min(best, std::hypot(m.x[n] - m.x[o], m.y[n] - m.y[o], m.z[n] - m.z[o]));
        }
  }
  return best;
}

// Shared checks of a particle block: type, attributes, the _all node set.
void expectParticleBlock(const MeshData& m, const std::string& name, double dx) {
  ASSERT_EQ(m.blocks.size(), 1u);
  const MeshBlock& b = m.blocks[0];
  EXPECT_EQ(b.name, name);
  EXPECT_EQ(b.id, 1);
  EXPECT_EQ(b.type, ElementType::Sphere);
  EXPECT_EQ(b.numElements(), m.numNodes());
  ASSERT_EQ(b.attributeNames, (std::vector<std::string>{"radius", "volume"}));
  ASSERT_EQ(b.attributes.size(), 2u * b.numElements());
  for (int e = 0; e < b.numElements(); ++e) {
    EXPECT_EQ(b.connectivity[e], e);
    EXPECT_DOUBLE_EQ(b.attributes[2 * e], dx / 2);
    EXPECT_DOUBLE_EQ(b.attributes[2 * e + 1], dx * dx * dx);
  }
  ASSERT_EQ(b.elementIds.size(), size_t(b.numElements()));
  EXPECT_EQ(b.elementIds.front(), 1);
  EXPECT_EQ(b.elementIds.back(), b.numElements());
  ASSERT_EQ(m.nodeIds.size(), size_t(m.numNodes()));
  EXPECT_EQ(m.nodeIds.back(), m.numNodes());
  const NodeSetData* all = nodeSet(m, name + "_all");
  ASSERT_NE(all, nullptr);
  EXPECT_EQ(int(all->nodes.size()), m.numNodes());
  if (m.numNodes() > 1) {
    EXPECT_GE(minSpacing(m, dx), dx * 0.999);
  }
}

// Exodus HEX8 sides (1-based node numbers as in the Exodus manual, made 0-based).
const int kSide[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6},
                         {0, 4, 7, 3}, {0, 3, 2, 1}, {4, 5, 6, 7}};

}  // namespace

TEST(MeshGen, HexBoxCountsVolumeAndOrientation) {
  const MeshData m = hexBox("box", {0, -1, 2}, {2, 2, 6}, {4, 5, 6});
  EXPECT_EQ(m.numNodes(), 5 * 6 * 7);
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].name, "box");
  EXPECT_EQ(m.blocks[0].id, 1);
  EXPECT_EQ(m.blocks[0].type, ElementType::Hex8);
  EXPECT_EQ(m.blocks[0].numElements(), 120);
  EXPECT_EQ(m.blocks[0].elementIds.back(), 120);
  EXPECT_EQ(m.nodeIds.front(), 1);
  EXPECT_EQ(m.nodeIds.back(), 210);
  EXPECT_NEAR(meshVolume(m, 0), 2 * 3 * 4, 1e-12);
  // Every corner of a brick of h = (0.5, 0.6, 0.667) has det J = hx hy hz / 8.
  for (double j : hexCornerJacobians(m, 0)) EXPECT_NEAR(j, 0.5 * 0.6 * (4.0 / 6) / 8, 1e-12);
  // Exodus order: node 1 is +x of node 0, node 3 is +y of node 0, node 4 is +z of node 0.
  const auto& c = m.blocks[0].connectivity;
  EXPECT_GT(m.x[c[1]], m.x[c[0]]);
  EXPECT_GT(m.y[c[3]], m.y[c[0]]);
  EXPECT_GT(m.z[c[4]], m.z[c[0]]);
}

TEST(MeshGen, HexBoxSets) {
  const MeshData m = hexBox("b", {0, 0, 0}, {1, 2, 3}, {2, 3, 4});
  const std::map<std::string, int> sizes = {{"b_xmin", 4 * 5}, {"b_xmax", 4 * 5},
                                            {"b_ymin", 3 * 5}, {"b_ymax", 3 * 5},
                                            {"b_zmin", 3 * 4}, {"b_zmax", 3 * 4}};
  for (const auto& [name, n] : sizes) {
    const NodeSetData* s = nodeSet(m, name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_EQ(int(s->nodes.size()), n) << name;
    const int dir = name[2] - 'x';
    const double at = name.substr(3) == "min" ? 0.0 : double(dir + 1);
    for (int node : s->nodes) EXPECT_NEAR(nodeAt(m, node)[dir], at, 1e-12) << name;
  }
  const SideSetData* surf = sideSet(m, "b_surface");
  ASSERT_NE(surf, nullptr);
  ASSERT_EQ(surf->elements.size(), size_t(2 * (2 * 3 + 3 * 4 + 2 * 4)));
  ASSERT_EQ(surf->sides.size(), surf->elements.size());
  // Each face lies on the box surface and its Exodus node order turns its normal outwards.
  std::set<std::pair<int, int>> seen;
  for (size_t f = 0; f < surf->elements.size(); ++f) {
    const int e = surf->elements[f], side = surf->sides[f];
    ASSERT_TRUE(side >= 1 && side <= 6);
    EXPECT_TRUE(seen.insert({e, side}).second);
    Point3 p[4];
    for (int a = 0; a < 4; ++a)
      p[a] = nodeAt(m, m.blocks[0].connectivity[8 * e + kSide[side - 1][a]]);
    const Point3 d1{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const Point3 d2{p[3][0] - p[1][0], p[3][1] - p[1][1], p[3][2] - p[1][2]};
    const Point3 n{d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                   d1[0] * d2[1] - d1[1] * d2[0]};
    const Point3 hi{1, 2, 3};
    int dir = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(n[c]) > std::abs(n[dir])) dir = c;
    const double at = p[0][dir];
    for (int a = 0; a < 4; ++a) EXPECT_NEAR(p[a][dir], at, 1e-12);
    if (n[dir] > 0)
      EXPECT_NEAR(at, hi[dir], 1e-12);
    else
      EXPECT_NEAR(at, 0.0, 1e-12);
  }
}

// The side sets of the box's six faces: each face of b_<dir><min|max> lies on that plane with
// its outward normal pointing away from the box, and together they are b_surface.
TEST(MeshGen, HexBoxFaceSideSets) {
  const MeshData m = hexBox("b", {0, 0, 0}, {1, 2, 3}, {2, 3, 4});
  const std::map<std::string, int> sizes = {{"b_xmin", 3 * 4}, {"b_xmax", 3 * 4},
                                            {"b_ymin", 2 * 4}, {"b_ymax", 2 * 4},
                                            {"b_zmin", 2 * 3}, {"b_zmax", 2 * 3}};
  std::set<std::pair<int, int>> all, surface;
  const SideSetData* surf = sideSet(m, "b_surface");
  ASSERT_NE(surf, nullptr);
  for (size_t f = 0; f < surf->elements.size(); ++f)
    surface.insert({surf->elements[f], surf->sides[f]});
  std::set<int> ids = {surf->id};
  for (const auto& [name, n] : sizes) {
    const SideSetData* s = sideSet(m, name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_TRUE(ids.insert(s->id).second) << name << ": id " << s->id << " used twice";
    ASSERT_EQ(int(s->elements.size()), n) << name;
    ASSERT_EQ(s->sides.size(), s->elements.size());
    const int dir = name[2] - 'x';
    const bool max = name.substr(3) == "max";
    const double at = max ? double(dir + 1) : 0.0;
    for (size_t f = 0; f < s->elements.size(); ++f) {
      const int e = s->elements[f], side = s->sides[f];
      all.insert({e, side});
      Point3 p[4];
      for (int a = 0; a < 4; ++a) {
        p[a] = nodeAt(m, m.blocks[0].connectivity[8 * e + kSide[side - 1][a]]);
        EXPECT_NEAR(p[a][dir], at, 1e-12) << name;
      }
      const Point3 d1{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
      const Point3 d2{p[3][0] - p[1][0], p[3][1] - p[1][1], p[3][2] - p[1][2]};
      const Point3 nrm{d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                       d1[0] * d2[1] - d1[1] * d2[0]};
      EXPECT_EQ(nrm[dir] > 0, max) << name << ": normal not outward";
    }
  }
  EXPECT_EQ(all, surface);
}

TEST(MeshGen, HexBoxRejectsBadInput) {
  EXPECT_THROW(hexBox("b", {0, 0, 0}, {1, 0, 1}, {1, 1, 1}), InputError);
  EXPECT_THROW(hexBox("b", {0, 0, 0}, {1, 1, 1}, {1, 0, 1}), InputError);
}

TEST(MeshGen, ShellPlate) {
  const Point3 u{3, 0, 0}, v{1, 2, 0};
  const MeshData m = shellPlate("plate", {1, 1, 5}, u, v, 6, 4);
  EXPECT_EQ(m.numNodes(), 7 * 5);
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].type, ElementType::Shell4);
  EXPECT_EQ(m.blocks[0].name, "plate");
  EXPECT_EQ(m.blocks[0].numElements(), 24);
  EXPECT_NEAR(shellArea(m, 0), 6.0, 1e-12);  // |u x v|
  // Every element's normal is along +z = u x v.
  const auto& c = m.blocks[0].connectivity;
  for (int e = 0; e < 24; ++e) {
    const Point3 a = nodeAt(m, c[4 * e]), b = nodeAt(m, c[4 * e + 1]), d = nodeAt(m, c[4 * e + 3]);
    const double nz = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
    EXPECT_GT(nz, 0);
  }
  EXPECT_EQ(nodeSet(m, "plate_u0")->nodes.size(), 5u);
  EXPECT_EQ(nodeSet(m, "plate_u1")->nodes.size(), 5u);
  EXPECT_EQ(nodeSet(m, "plate_v0")->nodes.size(), 7u);
  EXPECT_EQ(nodeSet(m, "plate_v1")->nodes.size(), 7u);
  for (int n : nodeSet(m, "plate_u1")->nodes) EXPECT_NEAR(m.x[n] - 1 - (m.y[n] - 1) / 2, 3, 1e-12);
  for (int n : nodeSet(m, "plate_v1")->nodes) EXPECT_NEAR(m.y[n], 3, 1e-12);
}

TEST(MeshGen, ParticleBox) {
  const double dx = 0.5;
  const MeshData m = particleBox("p", {0, 0, 0}, {2, 3, 1.5}, dx);
  EXPECT_EQ(m.numNodes(), 4 * 6 * 3);
  expectParticleBlock(m, "p", dx);
  EXPECT_DOUBLE_EQ(m.x[0], 0.25);
  EXPECT_DOUBLE_EQ(m.x[1], 0.75);  // first index fastest
  EXPECT_DOUBLE_EQ(*std::max_element(m.z.begin(), m.z.end()), 1.25);
  EXPECT_THROW(particleBox("p", {0, 0, 0}, {1, 1, 1}, 0), InputError);
}

TEST(MeshGen, ParticleSphereVolume) {
  const double dx = 1, r = 12;  // 24 particles across
  const Point3 c{5, -3, 2};
  const MeshData m = particleSphere("s", c, r, dx);
  expectParticleBlock(m, "s", dx);
  const double exact = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(m.numNodes() * dx * dx * dx / exact, 1.0, 0.03);
  for (int n = 0; n < m.numNodes(); ++n)
    EXPECT_LE(std::hypot(m.x[n] - c[0], m.y[n] - c[1], m.z[n] - c[2]), r + 1e-9);
}

// Axial and radial coordinates of each particle relative to (base, unit axis).
static std::vector<std::pair<double, double>> axialRadial(const MeshData& m, Point3 base,
                                                          Point3 axis) {
  std::vector<std::pair<double, double>> out;
  for (int n = 0; n < m.numNodes(); ++n) {
    const Point3 d{m.x[n] - base[0], m.y[n] - base[1], m.z[n] - base[2]};
    const double w = d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2];
    const double rr = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - w * w;
    out.push_back({w, std::sqrt(std::max(0.0, rr))});
  }
  return out;
}

TEST(MeshGen, ParticleCylinderOnObliqueAxis) {
  const double dx = 0.5, r = 5, len = 17;  // 20 particles across
  const double s = 1 / std::sqrt(3.0);
  const Point3 base{1, 2, 3}, axis{s, -s, s};
  const MeshData m = particleCylinder("cyl", base, axis, r, len, dx);
  expectParticleBlock(m, "cyl", dx);
  EXPECT_NEAR(m.numNodes() * dx * dx * dx / (kPi * r * r * len), 1.0, 0.03);
  // The layers are perpendicular to the axis, dx apart from dx/2 above the base.
  std::set<long> layers;
  for (const auto& [w, rad] : axialRadial(m, base, axis)) {
    EXPECT_LE(rad, r + 1e-9);
    EXPECT_GT(w, 0);
    EXPECT_LE(w, len + 1e-9);
    const double k = w / dx - 0.5;
    EXPECT_NEAR(k, std::round(k), 1e-9);
    layers.insert(std::lround(k));
  }
  EXPECT_EQ(layers.size(), 34u);
  // An unnormalised axis gives the same particles.
  const MeshData m2 = particleCylinder("cyl", base, {2, -2, 2}, r, len, dx);
  ASSERT_EQ(m2.numNodes(), m.numNodes());
  for (int n = 0; n < m.numNodes(); ++n) EXPECT_NEAR(m2.x[n], m.x[n], 1e-12);
  EXPECT_THROW(particleCylinder("cyl", base, {0, 0, 0}, r, len, dx), InputError);
}

TEST(MeshGen, BirdVolumeFormula) {
  // A sphere when L = D; a cylinder plus a sphere otherwise.
  EXPECT_NEAR(birdVolume(2, 2), 4.0 / 3.0 * kPi, 1e-12);
  EXPECT_NEAR(birdVolume(2, 5), kPi * 3 + 4.0 / 3.0 * kPi, 1e-12);
  // The standard 1.82 kg bird of L/D = 2 at 950 kg/m^3 has D of about 114 mm.
  const double d = 114, vol = birdVolume(d, 2 * d);  // mm^3
  EXPECT_NEAR(vol * 950e-9, 1.82, 0.03);
}

TEST(MeshGen, ParticleBird) {
  const double dx = 2, d = 50, len = 100;  // 25 particles across
  const double s = 1 / std::sqrt(2.0);
  const Point3 c{-200, 10, 0}, axis{s, s, 0};
  const MeshData m = particleBird("bird", c, axis, d, len, dx);
  expectParticleBlock(m, "bird", dx);
  EXPECT_NEAR(m.numNodes() * dx * dx * dx / birdVolume(d, len), 1.0, 0.03);
  double wMin = 1e300, wMax = -1e300, cx = 0, cy = 0, cz = 0;
  for (const auto& [w, rad] : axialRadial(m, c, axis)) {
    const double beyond = std::max(0.0, std::abs(w) - (len - d) / 2);
    EXPECT_LE(std::hypot(rad, beyond), d / 2 + 1e-9);
    wMin = std::min(wMin, w), wMax = std::max(wMax, w);
  }
  for (int n = 0; n < m.numNodes(); ++n) cx += m.x[n], cy += m.y[n], cz += m.z[n];
  // Symmetric lattice: centred on `centre`, reaching to within dx of each end.
  EXPECT_NEAR(cx / m.numNodes(), c[0], 1e-9);
  EXPECT_NEAR(cy / m.numNodes(), c[1], 1e-9);
  EXPECT_NEAR(cz / m.numNodes(), c[2], 1e-9);
  EXPECT_NEAR(wMax, -wMin, 1e-9);
  EXPECT_GT(wMax, len / 2 - dx);
  EXPECT_THROW(particleBird("bird", c, axis, d, 0.5 * d, dx), InputError);
}

TEST(MeshGen, ParticleFillHexMatchesParticleBox) {
  // Element faces at x = 1.25 and y = 1.25 fall on lattice centres: each particle once.
  const Point3 lo{-1, 0.5, 2}, hi{1.5, 3, 4};
  const double dx = 0.5;
  MeshData mesh = hexBox("target", lo, hi, {2, 2, 4});
  mesh.append(hexBox("other", {10, 10, 10}, {11, 11, 11}, {1, 1, 1}));
  const MeshData fill = particleFillHex(mesh, "target", dx, "fill");
  const MeshData box = particleBox("box", lo, hi, dx);
  expectParticleBlock(fill, "fill", dx);
  ASSERT_EQ(fill.numNodes(), box.numNodes());
  EXPECT_EQ(fill.numNodes(), 5 * 5 * 4);
  for (int n = 0; n < box.numNodes(); ++n) {
    EXPECT_NEAR(fill.x[n], box.x[n], 1e-12);
    EXPECT_NEAR(fill.y[n], box.y[n], 1e-12);
    EXPECT_NEAR(fill.z[n], box.z[n], 1e-12);
  }
  EXPECT_THROW(particleFillHex(mesh, "nope", dx, "fill"), InputError);
}

TEST(MeshGen, ParticleFillHexOfCurvedMesh) {
  // The fan's hub ring is curved and periodic: the fill matches the annulus' volume.
  FanSpec spec;
  spec.blades = 1;
  spec.hubRadius = 50, spec.hubThickness = 20, spec.hubLength = 30, spec.tipRadius = 100;
  spec.hubCircumferentialCells = 48;
  const MeshData f = fan(spec);
  const double dx = 1;
  const MeshData fill = particleFillHex(f, "hub", dx, "ring");
  expectParticleBlock(fill, "ring", dx);
  EXPECT_NEAR(fill.numNodes() * dx * dx * dx / meshVolume(f, 0), 1.0, 0.02);
  for (int n = 0; n < fill.numNodes(); ++n) {
    const double r = std::hypot(fill.y[n], fill.z[n]);
    EXPECT_GE(r, 30 - 1e-9);
    EXPECT_LE(r, 50 + 1e-9);
    EXPECT_LE(std::abs(fill.x[n]), 15 + 1e-9);
  }
}

TEST(MeshGen, FanDefault) {
  const FanSpec s;
  const MeshData m = fan(s);
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].name, "hub");
  EXPECT_EQ(m.blocks[0].id, 1);
  EXPECT_EQ(m.blocks[1].name, "blades");
  EXPECT_EQ(m.blocks[1].id, 2);
  const int perBlade = s.radialCells * s.chordCells * s.thicknessCells;
  const int hubCells = s.hubCircumferentialCells * s.hubAxialCells * s.hubRadialCells;
  EXPECT_EQ(m.blocks[1].numElements(), s.blades * perBlade);
  EXPECT_EQ(m.blocks[0].numElements(), hubCells);
  EXPECT_EQ(m.numElements(), 24 * 24 * 10 * 3 + 96 * 6 * 2);
  // Ids run on across the blocks.
  EXPECT_EQ(m.blocks[1].elementIds.front(), hubCells + 1);
  EXPECT_EQ(m.nodeIds.back(), m.numNodes());
  EXPECT_GT(minHexJacobian(m, 0), 0);
  EXPECT_GT(minHexJacobian(m, 1), 0);

  // A twisted flat plate keeps the volume span x chord x thickness; the ring is a 96-gon.
  EXPECT_NEAR(meshVolume(m, 1) / (s.blades * 600.0 * 250 * 6), 1.0, 1e-3);
  const double ring = kPi * (300.0 * 300 - 270.0 * 270) * 300;
  EXPECT_NEAR(meshVolume(m, 0) / ring, 1.0, 2e-3);

  // Radial extent of the blades: root at the hub, tip corners just beyond the tip radius.
  double rMax = 0, rMin = 1e300;
  for (int n : m.blocks[1].connectivity) {
    const double r = std::hypot(m.y[n], m.z[n]);
    rMax = std::max(rMax, r), rMin = std::min(rMin, r);
  }
  EXPECT_GE(rMax, s.tipRadius);
  EXPECT_LE(rMax, s.tipRadius * 1.01);
  // (the root's chord line is at r = hubRadius; its faces are half a thickness off it)
  EXPECT_GE(rMin, s.hubRadius - 1e-9);
  EXPECT_LE(rMin, std::hypot(s.hubRadius, s.thickness / 2) + 1e-9);
  for (int n : m.blocks[1].connectivity) EXPECT_NEAR(m.x[n], 0, 250 / 2.0 + 3);
  for (int n : m.blocks[0].connectivity) EXPECT_LE(std::abs(m.x[n]), 150 + 1e-9);

  // Stagger of blade 0 (radial direction +y) at the root and tip: the principal direction of
  // its nodes in the x-z plane at y = r makes the stagger angle with the axis.
  auto stagger = [&](double r) {
    std::set<int> nodes;
    for (int e = 0; e < perBlade; ++e)
      for (int a = 0; a < 8; ++a) {
        const int n = m.blocks[1].connectivity[8 * e + a];
        if (std::abs(m.y[n] - r) < 1e-9) nodes.insert(n);
      }
    EXPECT_EQ(nodes.size(), size_t((s.chordCells + 1) * (s.thicknessCells + 1)));
    double mx = 0, mz = 0, sxx = 0, szz = 0, sxz = 0;
    for (int n : nodes) mx += m.x[n], mz += m.z[n];
    mx /= nodes.size(), mz /= nodes.size();
    for (int n : nodes) {
      const double ddx = m.x[n] - mx, ddz = m.z[n] - mz;
      sxx += ddx * ddx, szz += ddz * ddz, sxz += ddx * ddz;
    }
    return 0.5 * std::atan2(2 * sxz, sxx - szz) * 180 / kPi;
  };
  EXPECT_NEAR(stagger(s.tipRadius), 60, 1);
  EXPECT_NEAR(stagger(s.hubRadius), 25, 1);

  const SideSetData* bladeSurf = sideSet(m, "blades_surface");
  ASSERT_NE(bladeSurf, nullptr);
  EXPECT_EQ(bladeSurf->elements.size(), size_t(s.blades * 2 * (24 * 10 + 10 * 3 + 24 * 3)));
  for (int e : bladeSurf->elements) {
    EXPECT_GE(e, hubCells);  // indices into hub + blades elements
    EXPECT_LT(e, m.numElements());
  }
  const SideSetData* hubSurf = sideSet(m, "hub_surface");
  ASSERT_NE(hubSurf, nullptr);
  EXPECT_EQ(hubSurf->elements.size(), size_t(2 * 96 * 6 + 2 * 96 * 2));
  const NodeSetData* inner = nodeSet(m, "hub_inner");
  ASSERT_NE(inner, nullptr);
  EXPECT_EQ(inner->nodes.size(), size_t(96 * 7));
  for (int n : inner->nodes) EXPECT_NEAR(std::hypot(m.y[n], m.z[n]), 270, 1e-9);
  // The blade roots (where deformable blades are tied to the hub): the nodes of every blade's
  // root face, its radial line at r = hubRadius (the flat face's corners a few mm beyond).
  const NodeSetData* root = nodeSet(m, "blades_root");
  ASSERT_NE(root, nullptr);
  EXPECT_EQ(root->nodes.size(), size_t(s.blades * (s.chordCells + 1) * (s.thicknessCells + 1)));
  std::set<int> bladeNodes(m.blocks[1].connectivity.begin(), m.blocks[1].connectivity.end());
  for (int n : root->nodes) {
    EXPECT_TRUE(bladeNodes.count(n)) << n;
    EXPECT_GE(std::hypot(m.y[n], m.z[n]), s.hubRadius - 1e-9);
    const double b = s.staggerHubDeg * kPi / 180;
    EXPECT_LE(
        std::hypot(m.y[n], m.z[n]),
        std::hypot(s.hubRadius, s.chord / 2 * std::sin(b) + s.thickness / 2 * std::cos(b)) + 1e-9);
  }
  // ... and no other node of the blades is that close to the axis.
  for (int n : bladeNodes)
    if (std::find(root->nodes.begin(), root->nodes.end(), n) == root->nodes.end()) {
      const double r = std::hypot(m.y[n], m.z[n]);
      EXPECT_GT(r, s.hubRadius + (s.tipRadius - s.hubRadius) / s.radialCells * 0.99) << n;
    }
}

// The Lagrangian bird: a valid HEX8 block filling the bird's shape, its volume that of the
// shape to the faceting of the surface, its surface on the shape.
TEST(MeshGen, HexBird) {
  const double D = 111.2, L = 222.4;
  const Point3 c{-212, 600, 0};
  const MeshData m = hexBird("bird", c, {1, 0, 0}, D, L, 5.5);
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].numElements(), 40 * 20 * 20);  // n = 10 per radius, 20 cells of cylinder
  EXPECT_GT(minHexJacobian(m, 0), 0);
  const double V = meshVolume(m, 0), exact = birdVolume(D, L);
  EXPECT_LT(V, exact);  // inscribed faceting
  EXPECT_NEAR(V / exact, 1.0, 5e-3);
  // Every node inside the shape; the tips on the axis.
  double xmin = 1e300, xmax = -1e300;
  for (int n = 0; n < m.numNodes(); ++n) {
    const double u = m.x[n] - c[0], r = std::hypot(m.y[n] - c[1], m.z[n] - c[2]);
    const double du = std::max(0.0, std::abs(u) - (L - D) / 2);
    EXPECT_LE(std::hypot(du, r), D / 2 * (1 + 1e-9));
    xmin = std::min(xmin, m.x[n]), xmax = std::max(xmax, m.x[n]);
  }
  EXPECT_NEAR(xmin, c[0] - L / 2, 1e-9);
  EXPECT_NEAR(xmax, c[0] + L / 2, 1e-9);
  ASSERT_NE(sideSet(m, "bird_surface"), nullptr);
  EXPECT_EQ(sideSet(m, "bird_surface")->elements.size(), size_t(2 * (40 * 20) * 2 + 2 * 20 * 20));
  // Another axis and a sphere (L = D): still valid, the volume that of the ball.
  const MeshData ball = hexBird("ball", {0, 0, 0}, {1, 1, 1}, 20, 20, 1);
  EXPECT_GT(minHexJacobian(ball, 0), 0);
  EXPECT_NEAR(meshVolume(ball, 0) / (kPi * 20 * 20 * 20 / 6), 1.0, 5e-3);
  EXPECT_THROW(hexBird("x", c, {0, 0, 0}, D, L, 5.5), InputError);
  EXPECT_THROW(hexBird("x", c, {1, 0, 0}, D, D / 2, 5.5), InputError);
  EXPECT_THROW(hexBird("x", c, {1, 0, 0}, D, L, 0), InputError);
}

TEST(MeshGen, FanOtherOrientations) {
  // Negative stagger and an offset disc: the element order is fixed per element, not assumed.
  FanSpec s;
  s.blades = 3;
  s.staggerHubDeg = -10, s.staggerTipDeg = -70;
  s.axialPosition = 1000;
  s.radialCells = 4, s.chordCells = 3, s.thicknessCells = 1, s.hubCircumferentialCells = 12;
  const MeshData m = fan(s, "vanes", "ring");
  ASSERT_NE(m.findBlock("vanes"), nullptr);
  ASSERT_NE(m.findBlock("ring"), nullptr);
  EXPECT_GT(minHexJacobian(m, 0), 0);
  EXPECT_GT(minHexJacobian(m, 1), 0);
  EXPECT_EQ(m.blocks[1].numElements(), 3 * 4 * 3 * 1);
  for (int n = 0; n < m.numNodes(); ++n) EXPECT_NEAR(m.x[n], 1000, 150 + 1e-9);
  ASSERT_NE(sideSet(m, "vanes_surface"), nullptr);
  FanSpec bad;
  bad.tipRadius = 100;
  EXPECT_THROW(fan(bad), InputError);
}

TEST(MeshGen, OrientHexesFlipsInvertedElements) {
  MeshData m = hexBox("b", {0, 0, 0}, {1, 1, 1}, {2, 1, 1});
  auto& c = m.blocks[0].connectivity;
  for (int a = 0; a < 4; ++a) std::swap(c[a], c[a + 4]);  // invert element 0
  EXPECT_LT(minHexJacobian(m, 0), 0);
  EXPECT_EQ(orientHexes(m, 0), 1);
  EXPECT_GT(minHexJacobian(m, 0), 0);
  EXPECT_NEAR(meshVolume(m, 0), 1, 1e-12);
}

TEST(MeshGen, MeshVolumeIsExactForTrilinearHexes) {
  // Moving corner 6 of the unit cube by a (1, 1, 1) is a rank-one change of the Jacobian:
  // det J = (1 + 2a sum_d dN6/dxi_d) / 8, whose integral is 1 + 3a/4.
  MeshData m = hexBox("b", {0, 0, 0}, {1, 1, 1}, {1, 1, 1});
  const int top = m.blocks[0].connectivity[6], side = m.blocks[0].connectivity[3];
  m.x[top] = 1.5, m.y[top] = 1.5, m.z[top] = 1.5;
  EXPECT_NEAR(meshVolume(m, 0), 1.375, 1e-12);
  // A second moved corner makes det J quadratic; a particle fill measures the same volume.
  m.x[side] = -0.3, m.y[side] = 1.4;
  EXPECT_GT(minHexJacobian(m, 0), 0);
  const double dx = 0.025;
  const MeshData fill = particleFillHex(m, "b", dx, "p");
  EXPECT_NEAR(fill.numNodes() * dx * dx * dx / meshVolume(m, 0), 1.0, 0.015);
}

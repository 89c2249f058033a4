// Mesh generators for the shapes Shrike's examples and tests need: structured hex boxes, shell
// plates, SPH particle lattices (box, cylinder, sphere, bird, any hex8 volume) and a bladed fan.
// Each returns a MeshData with one block (the fan: two) that the caller renames, renumbers or
// appends; block ids start at 1, node and element ids are 1..n. Units are the caller's (mm).
//
// Invalid arguments (non-positive sizes, zero axes, ...) throw InputError naming the generator.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/MeshData.hpp"

namespace shrike {

using Point3 = std::array<double, 3>;

// --- Finite-element meshes ----------------------------------------------------------------------

// Structured HEX8 box of cells[0] x cells[1] x cells[2] elements, Exodus node order (nodes 0-3 on
// the z- face counter-clockwise seen from +z, 4-7 above them), positive Jacobians.
// Node sets <name>_xmin, _xmax, _ymin, _ymax, _zmin, _zmax (ids 1..6), the side set
// <name>_surface (id 1) of every exterior face and one side set per face of the box,
// <name>_xmin ... _zmax (ids 2..7).
MeshData hexBox(const std::string& name, Point3 lo, Point3 hi, std::array<int, 3> cells);

// SHELL4 parallelogram origin + u*edgeU + v*edgeV, u, v in [0, 1], with nu x nv elements whose
// normal is edgeU x edgeV. Node sets <name>_u0, _u1 (the edges u = 0 and u = 1), _v0, _v1.
MeshData shellPlate(const std::string& name, Point3 origin, Point3 edgeU, Point3 edgeV, int nu,
                    int nv);

// --- Particle lattices --------------------------------------------------------------------------
// SPHERE blocks, one node per particle, on a simple-cubic lattice of spacing dx: a particle sits
// at the centre of each lattice cell whose centre lies inside the shape or on its boundary
// (within 1e-9 dx). Attributes "radius" = dx/2 and "volume" = dx^3; node set <name>_all (id 1).
// Particles are ordered with the first lattice index fastest.

// Lattice anchored at lo: centres at lo + (i + 1/2) dx.
MeshData particleBox(const std::string& name, Point3 lo, Point3 hi, double dx);

// Cylinder from baseCentre along axis (normalised here) for `length`. The lattice is built in a
// local frame whose z is the axis and whose origin is the base centre, so its layers are
// perpendicular to the axis and the cross-section is symmetric about it.
MeshData particleCylinder(const std::string& name, Point3 baseCentre, Point3 axis, double radius,
                          double length, double dx);

// Lattice symmetric about the centre, aligned with the global axes.
MeshData particleSphere(const std::string& name, Point3 centre, double radius, double dx);

// Bird-strike projectile: a cylinder of diameter D with hemispherical ends, totalLength L >= D
// overall, centred at `centre` and aligned with `axis`; lattice in the local frame as above.
MeshData particleBird(const std::string& name, Point3 centre, Point3 axis, double diameter,
                      double totalLength, double dx);

// The particles of a lattice from the functions above (its first block) inside the box
// [lo, hi], as a new lattice of the same spacing: a part of a symmetric model.
MeshData clipParticles(const MeshData& lattice, Point3 lo, Point3 hi, double dx);

// Exact volume of that bird: pi D^2 (L - D) / 4 + pi D^3 / 6.
double birdVolume(double diameter, double totalLength);

// Fills the union of the HEX8 elements of block `block` (a block name) of hexMesh with lattice
// particles; the lattice is anchored at the minimum corner of the block's bounding box, so a
// filled hexBox(lo, hi) gives exactly particleBox(lo, hi). A particle on a face shared by two
// elements is made once.
MeshData particleFillHex(const MeshData& hexMesh, const std::string& block, double dx,
                         const std::string& name);

// A SPHERE block of particles at `points` (global coordinates), each with its radius and
// volume attributes.
MeshData particleMesh(const std::string& name, const std::vector<Point3>& points,
                      const std::vector<double>& radii, const std::vector<double>& volumes);

// One of the n x n x n sub-cells of a hex8 element's reference cube: its centroid and volume in
// the element's configuration (2 x 2 x 2 Gauss points, exact for the trilinear map) and its
// centre in reference coordinates.
struct HexSubCell {
  Point3 centroid;
  double volume = 0;
  Point3 xi;
};
// The sub-cells of the element with corners p (Exodus HEX8 order), i fastest; false when
// det J <= 0 at a Gauss point (inverted or degenerate).
bool hexSubCells(const std::array<Point3, 8>& p, int n, std::vector<HexSubCell>& out);
// The trilinear shape functions N_a(xi) of the Exodus HEX8.
std::array<double, 8> hexShape(const Point3& xi);

// A HEX8 block turned into particles (issue 20 part 1, LS-DYNA *DEFINE_ADAPTIVE_SOLID_TO_SPH at
// t = 0): each element's reference cube split into n x n x n sub-cells, one particle per
// sub-cell at its centroid with its volume (the "volume" attribute; "radius" half its cube
// root), so the particles hold the element's volume and first moment exactly (to round-off) and
// their size follows the local element size. n = `perEdge`, 1 to 10.
MeshData particlesFromHex(const MeshData& hexMesh, const std::string& block, int perEdge,
                          const std::string& name);

// --- Fan ----------------------------------------------------------------------------------------

// A fan of flat twisted blades on a hub ring; the fan axis is +x (the flow goes along +x).
struct FanSpec {
  int blades = 24;
  double hubRadius = 300;  // outer radius of the hub ring = blade root radius
  double tipRadius = 900;  // blade tip radius
  double chord = 250;
  double thickness = 6;
  double staggerHubDeg = 25;  // angle between the chord line and the axis at the root ...
  double staggerTipDeg = 60;  // ... and at the tip; linear in radius in between
  double hubLength = 300;     // axial length of the hub ring
  double hubThickness = 30;   // radial thickness of the hub ring
  double axialPosition = 0;   // x of the fan's disc plane (blade and hub centres)
  int radialCells = 24;       // per blade
  int chordCells = 10;
  int thicknessCells = 3;
  int hubCircumferentialCells = 96;  // around the whole ring
  int hubAxialCells = 6;
  int hubRadialCells = 2;
};

// Two HEX8 blocks: hubName (id 1, the ring) and bladesName (id 2, every blade, blade after blade,
// radialCells x chordCells x thicknessCells elements each, the radial index fastest). Blade b lies
// along the radial direction (0, cos phi, sin phi), phi = 2 pi b / blades; at radius r its chord
// line is turned by beta(r) from +x towards the tangent (0, -sin phi, cos phi), about that radial
// line. The flat chord lines make the tip corners reach slightly beyond tipRadius (by
// sqrt(tip^2 + (chord/2 sin beta)^2) - tip, 6.7 mm for the defaults). Blade roots are not merged
// with the hub (the caller ties them: node set <bladesName>_root, the nodes of every blade's root
// face at r = hubRadius). Side sets <hubName>_surface and <bladesName>_surface (the exterior faces
// of each), node set <hubName>_inner (the bore, where a drive can be applied).
MeshData fan(const FanSpec& spec, const std::string& bladesName = "blades",
             const std::string& hubName = "hub");

// Lagrangian bird-strike projectile: the shape of particleBird (a cylinder of diameter D with
// hemispherical ends, total length L >= D, centred at `centre` along `axis`) as one HEX8 block
// <name>. A structured grid of the box [-1, 1]^3 (n cells per unit, n = ceil(D / 2 / size)) with
// the cylinder's m = ceil((L - D) / size) cells inserted at its middle cross-section is mapped
// shell by shell from cubes to spheres: a point q of the grid goes to
// R q ((1 - s) + s^2 / |q|), s = max |q_i|, so the core stays a cube and the outer shell lies on
// the sphere (hemispheres) or the cylinder. Node set <name>_all, side set <name>_surface.
MeshData hexBird(const std::string& name, Point3 centre, Point3 axis, double diameter,
                 double totalLength, double size);

// --- Checks and tools for hex and shell blocks (blockIndex: 0-based index into mesh.blocks)
// -------

// Determinant of the trilinear map's Jacobian (reference cube [-1, 1]^3) at each of the 8 corners
// of every element, element-major: positive for a valid, correctly ordered element.
std::vector<double> hexCornerJacobians(const MeshData& mesh, int blockIndex);
double minHexJacobian(const MeshData& mesh, int blockIndex);

// Exact volume of a HEX8 block (2x2x2 Gauss integrates the trilinear Jacobian exactly).
double meshVolume(const MeshData& mesh, int blockIndex);

// Area of a SHELL4 block (each quad as two triangles: exact for planar quads).
double shellArea(const MeshData& mesh, int blockIndex);

// Reverses the orientation (swaps the bottom and top faces) of every element of a HEX8 block
// whose Jacobian at its centre is negative; returns how many it flipped.
int orientHexes(MeshData& mesh, int blockIndex);

// The faces of a HEX8 block that belong to one of its elements only, as Exodus (element, side)
// pairs with element indices into the concatenation of all blocks' elements.
SideSetData exteriorFaces(const MeshData& mesh, int blockIndex, const std::string& name);

}  // namespace shrike

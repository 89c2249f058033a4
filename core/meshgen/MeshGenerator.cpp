#include "core/meshgen/MeshGenerator.hpp"

#include <cmath>

#include "core/Registry.hpp"
#include "core/meshgen/Generators.hpp"

namespace shrike {

Spec meshSpecFileSpec() {
  Spec s(
      "A mesh for shrike: named pieces, each a sublist selected by its Type, appended in order.");
  s.string("Title", "shrike mesh", "title written to the Exodus file");
  s.instances("Pieces", "Mesh Generator",
              "the pieces of the mesh; each piece's name names its block(s)");
  return s;
}

MeshData generateMesh(const Params& spec) {
  MeshData mesh;
  mesh.title = spec.string("Title");
  const Params pieces = spec.sublist("Pieces");
  if (pieces.sublistNames().empty()) spec.fail("'Pieces' is empty: nothing to generate");
  for (const auto& name : pieces.sublistNames()) {
    const MeshData piece = Factory<MeshGenerator>::create(pieces.sublist(name))->generate();
    for (const auto& b : piece.blocks)
      if (mesh.findBlock(b.name))
        pieces.sublist(name).fail("block name '" + b.name + "' is used twice");
    mesh.append(piece);
  }
  return mesh;
}

namespace {

std::array<int, 3> cells(const Params& p, const char* name) {
  const auto c = p.vec3(name);
  std::array<int, 3> n;
  for (int d = 0; d < 3; ++d) {
    n[size_t(d)] = int(std::lround(c[size_t(d)]));
    if (n[size_t(d)] < 1 || std::abs(c[size_t(d)] - n[size_t(d)]) > 1e-9)
      p.fail(std::string("'") + name + "' must hold three positive integers");
  }
  return n;
}

class HexBoxGen : public MeshGenerator {
 public:
  static Spec spec() {
    Spec s;
    s.vec3Required("Lower Corner", "mm", "lower corner of the box");
    s.vec3Required("Upper Corner", "mm", "upper corner of the box");
    s.vec3Required("Cells", "", "number of elements along x, y, z");
    return s;
  }
  explicit HexBoxGen(const Params& p) : p_(p) {}
  MeshData generate() const override {
    return hexBox(p_.name(), p_.vec3("Lower Corner"), p_.vec3("Upper Corner"), cells(p_, "Cells"));
  }
  Params p_;
};
SHRIKE_REGISTER(MeshGenerator, HexBoxGen, "Hex Box",
                "A structured HEX8 box with node sets <name>_xmin ... _zmax, the side set "
                "<name>_surface (every exterior face) and side sets <name>_xmin ... _zmax "
                "(one face of the box each).")

class ShellPlateGen : public MeshGenerator {
 public:
  static Spec spec() {
    Spec s;
    s.vec3Required("Origin", "mm", "a corner of the plate");
    s.vec3Required("Edge U", "mm", "first edge vector");
    s.vec3Required("Edge V", "mm", "second edge vector (normal = U x V)");
    s.integer("Cells U", 10, "elements along U").min(1);
    s.integer("Cells V", 10, "elements along V").min(1);
    return s;
  }
  explicit ShellPlateGen(const Params& p) : p_(p) {}
  MeshData generate() const override {
    return shellPlate(p_.name(), p_.vec3("Origin"), p_.vec3("Edge U"), p_.vec3("Edge V"),
                      p_.integer("Cells U"), p_.integer("Cells V"));
  }
  Params p_;
};
SHRIKE_REGISTER(MeshGenerator, ShellPlateGen, "Shell Plate",
                "A SHELL4 parallelogram with edge node sets <name>_u0, _u1, _v0, _v1.")

Spec particleSpec() {
  Spec s;
  s.realRequired("Spacing", "mm", "lattice spacing").positive();
  return s;
}

class ParticleBoxGen : public MeshGenerator {
 public:
  static Spec spec() {
    Spec s = particleSpec();
    s.vec3Required("Lower Corner", "mm", "lower corner");
    s.vec3Required("Upper Corner", "mm", "upper corner");
    return s;
  }
  explicit ParticleBoxGen(const Params& p) : p_(p) {}
  MeshData generate() const override {
    return particleBox(p_.name(), p_.vec3("Lower Corner"), p_.vec3("Upper Corner"),
                       p_.real("Spacing"));
  }
  Params p_;
};
SHRIKE_REGISTER(MeshGenerator, ParticleBoxGen, "Particle Box",
                "SPHERE particles on a simple-cubic lattice filling a box (attributes radius, "
                "volume; node set <name>_all).")

class ParticleSphereGen : public MeshGenerator {
 public:
  static Spec spec() {
    Spec s = particleSpec();
    s.vec3Required("Center", "mm", "centre");
    s.realRequired("Radius", "mm", "radius").positive();
    return s;
  }
  explicit ParticleSphereGen(const Params& p) : p_(p) {}
  MeshData generate() const override {
    return particleSphere(p_.name(), p_.vec3("Center"), p_.real("Radius"), p_.real("Spacing"));
  }
  Params p_;
};
SHRIKE_REGISTER(MeshGenerator, ParticleSphereGen, "Particle Sphere",
                "SPHERE particles on a lattice filling a ball.")

class ParticleCylinderGen : public MeshGenerator {
 public:
  static Spec spec() {
    Spec s = particleSpec();
    s.vec3Required("Center", "mm", "centre of the base");
    s.vec3("Axis", {1, 0, 0}, "", "axis direction");
    s.realRequired("Radius", "mm", "radius").positive();
    s.realRequired("Length", "mm", "length").positive();
    return s;
  }
  explicit ParticleCylinderGen(const Params& p) : p_(p) {}
  MeshData generate() const override {
    return particleCylinder(p_.name(), p_.vec3("Center"), p_.vec3("Axis"), p_.real("Radius"),
                            p_.real("Length"), p_.real("Spacing"));
  }
  Params p_;
};
SHRIKE_REGISTER(MeshGenerator, ParticleCylinderGen, "Particle Cylinder",
                "SPHERE particles on a lattice filling a cylinder.")

// The substitute bird's shape, shared by its particle and hex8 generators.
void addBirdShape(Spec& s) {
  s.vec3Required("Center", "mm", "centre of the bird");
  s.vec3("Axis", {1, 0, 0}, "", "flight axis");
  s.realRequired("Diameter", "mm", "diameter D").positive();
  s.realRequired("Length", "mm", "total length L (L/D = 2 is the usual bird)").positive();
}
void checkBirdShape(const Params& p) {
  if (p.real("Length") < p.real("Diameter")) p.fail("'Length' must be at least 'Diameter'");
}

class ParticleBirdGen : public MeshGenerator {
 public:
  static Spec spec() {
    Spec s = particleSpec();
    addBirdShape(s);
    return s;
  }
  explicit ParticleBirdGen(const Params& p) : p_(p) { checkBirdShape(p); }
  MeshData generate() const override {
    return particleBird(p_.name(), p_.vec3("Center"), p_.vec3("Axis"), p_.real("Diameter"),
                        p_.real("Length"), p_.real("Spacing"));
  }
  Params p_;
};
SHRIKE_REGISTER(MeshGenerator, ParticleBirdGen, "Particle Bird",
                "The substitute bird: SPHERE particles filling a cylinder with hemispherical ends.")

class HexBirdGen : public MeshGenerator {
 public:
  static Spec spec() {
    Spec s;
    s.realRequired("Element Size", "mm", "target edge length of the elements").positive();
    addBirdShape(s);
    return s;
  }
  explicit HexBirdGen(const Params& p) : p_(p) { checkBirdShape(p); }
  MeshData generate() const override {
    return hexBird(p_.name(), p_.vec3("Center"), p_.vec3("Axis"), p_.real("Diameter"),
                   p_.real("Length"), p_.real("Element Size"));
  }
  Params p_;
};
SHRIKE_REGISTER(MeshGenerator, HexBirdGen, "Hex Bird",
                "The substitute bird for a Lagrangian model: a HEX8 block (cube-to-sphere mapped "
                "grid) filling a cylinder with hemispherical ends; node set <name>_all, side set "
                "<name>_surface.")

class FanGen : public MeshGenerator {
 public:
  static Spec spec() {
    Spec s;
    FanSpec d;
    s.integer("Blades", d.blades, "number of blades").min(1);
    s.real("Hub Radius", d.hubRadius, "mm", "outer radius of the hub = blade root radius")
        .positive();
    s.real("Tip Radius", d.tipRadius, "mm", "blade tip radius").positive();
    s.real("Chord", d.chord, "mm", "blade chord").positive();
    s.real("Thickness", d.thickness, "mm", "blade thickness").positive();
    s.real("Stagger Hub", d.staggerHubDeg, "deg", "chord angle to the axis at the root");
    s.real("Stagger Tip", d.staggerTipDeg, "deg", "chord angle to the axis at the tip");
    s.real("Hub Length", d.hubLength, "mm", "axial length of the hub ring").positive();
    s.real("Hub Thickness", d.hubThickness, "mm", "radial thickness of the hub ring").positive();
    s.real("Axial Position", d.axialPosition, "mm", "x of the fan's disc plane");
    s.integer("Radial Cells", d.radialCells, "elements along the span").min(1);
    s.integer("Chord Cells", d.chordCells, "elements along the chord").min(1);
    s.integer("Thickness Cells", d.thicknessCells, "elements through the thickness").min(1);
    s.integer("Hub Circumferential Cells", d.hubCircumferentialCells, "elements around the hub")
        .min(3);
    s.integer("Hub Axial Cells", d.hubAxialCells, "elements along the hub").min(1);
    s.integer("Hub Radial Cells", d.hubRadialCells, "elements through the hub ring").min(1);
    return s;
  }
  explicit FanGen(const Params& p) : p_(p) {}
  MeshData generate() const override {
    FanSpec f;
    f.blades = p_.integer("Blades");
    f.hubRadius = p_.real("Hub Radius"), f.tipRadius = p_.real("Tip Radius");
    f.chord = p_.real("Chord"), f.thickness = p_.real("Thickness");
    f.staggerHubDeg = p_.real("Stagger Hub"), f.staggerTipDeg = p_.real("Stagger Tip");
    f.hubLength = p_.real("Hub Length"), f.hubThickness = p_.real("Hub Thickness");
    f.axialPosition = p_.real("Axial Position");
    f.radialCells = p_.integer("Radial Cells"), f.chordCells = p_.integer("Chord Cells");
    f.thicknessCells = p_.integer("Thickness Cells");
    f.hubCircumferentialCells = p_.integer("Hub Circumferential Cells");
    f.hubAxialCells = p_.integer("Hub Axial Cells");
    f.hubRadialCells = p_.integer("Hub Radial Cells");
    return fan(f, p_.name() + "_blades", p_.name() + "_hub");
  }
  Params p_;
};
SHRIKE_REGISTER(MeshGenerator, FanGen, "Fan",
                "A representative turbofan fan (axis +x): a HEX8 hub ring <name>_hub and twisted "
                "flat HEX8 blades <name>_blades.")

}  // namespace
}  // namespace shrike

// Part type "Shell": Belytschko-Lin-Tsay SHELL4 elements from an Exodus block or a generated
// plate; deformable (the shell solver) or, with a Rigid material, one rigid body (theory.md §4).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "core/Component.hpp"
#include "core/InitialState.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "core/meshgen/Generators.hpp"
#include "modules/fem/FeParts.hpp"
#include "modules/fem/RigidBody.hpp"
#include "modules/fem/ShellSolver.hpp"
#include "modules/materials/Material.hpp"

namespace shrike {

namespace {

class ShellPart : public Part {
 public:
  static Spec spec() {
    Spec s;
    s.stringRequired("Material", "name of the material (a sublist of 'Materials')");
    s.real("Thickness", 0, "mm",
           "shell thickness (constant). 0 (the default): the Exodus block's thickness "
           "attribute (named 'thickness', or the first attribute when they have no names, as "
           "Cubit and SEACAS write SHELL4 blocks); required for Generate = 'Plate'")
        .nonNegative();
    s.integer("Failed Layers", 1,
              "the element erodes when this many of its layers have failed (plastic strain at "
              "the material's 'Erosion Plastic Strain', or Johnson-Cook damage 1; a failed "
              "layer carries no stress); LS-DYNA NUMFIP. At most 'Integration Points'")
        .min(1)
        .max(shell4::kMaxLayers);
    s.string("Block", "", "Exodus SHELL4 block holding the elements");
    s.string("Generate", "None", "generate a plate of SHELL4 elements instead of reading a block")
        .oneOf({"None", "Plate"});
    s.vec3("Origin", {0, 0, 0}, "mm", "Plate: a corner of the plate");
    s.vec3("Edge U", {0, 0, 0}, "mm", "Plate: first edge vector from the origin");
    s.vec3("Edge V", {0, 0, 0}, "mm", "Plate: second edge vector (the normal is U x V)");
    s.integer("Cells U", 10, "Plate: number of elements along U").min(1);
    s.integer("Cells V", 10, "Plate: number of elements along V").min(1);
    s.integer("Integration Points", 5,
              "Gauss-Legendre points through the thickness (1-10; 2 or more for bending)")
        .min(1)
        .max(shell4::kMaxLayers);
    addHourglassSpec(s,
                     "Belytschko-Tsay viscous forces on the membrane, out-of-plane and rotational "
                     "hourglass modes (theory.md eq. (42))",
                     "Belytschko-Tsay stiffness form on the same modes (theory.md eqs. (66)-(67))");
    addInitialMotionSpec(s);
    addInitialStateFieldsSpec(s, false);
    addTieSpec(s);
    return s;
  }

  explicit ShellPart(const Params& p) : p_(p) {}

  void build(Model& model) override {
    const Params& p = p_;
    MaterialLibrary& lib = materials(model);
    FeBlockOptions o = feBlockOptions(model, p);
    o.thickness = p.real("Thickness");
    if (p.given("Thickness") && !(o.thickness > 0)) {
      std::ostringstream m;
      m << "parameter 'Thickness' = " << o.thickness
        << " mm is out of range: allowed (0, inf] when given (leave it out to take the "
           "thickness from the Exodus block's attribute)";
      p.fail(m.str());
    }
    o.layers = p.integer("Integration Points");
    o.failedLayers = p.integer("Failed Layers");
    if (o.failedLayers > o.layers)
      p.fail("'Failed Layers' = " + std::to_string(o.failedLayers) +
             " exceeds 'Integration "
             "Points' = " +
             std::to_string(o.layers) +
             ": the element could never erode; give "
             "1 to " +
             std::to_string(o.layers));
    const Material& mat = lib[o.material];
    const bool rigid = mat.rigid();
    PlaneStressConstants pc;
    if (!rigid && !mat.planeStress(pc))
      p.fail("material '" + mat.name() +
             "' has no plane-stress form for shells: use Elastic, Elastic-Plastic, Johnson-Cook "
             "or Rigid");
    beginRigidPart(model, p, mat, o);
    int index;
    if (p.string("Generate") == "Plate" && !p.string("Block").empty())
      p.fail("give either 'Block' = '" + p.string("Block") + "' or Generate = 'Plate', not both");
    if (p.string("Generate") == "Plate") {
      if (!(o.thickness > 0)) p.fail("Generate = 'Plate' needs 'Thickness' (mm, positive)");
      MeshData plate;
      try {
        plate = shellPlate(p.name(), p.vec3("Origin"), p.vec3("Edge U"), p.vec3("Edge V"),
                           p.integer("Cells U"), p.integer("Cells V"));
      } catch (const InputError& e) {
        p.fail(e.what());  // the generator's message, with the part's path
      }
      o.shiftIds = true;
      index = addFeBlock(model, plate, 0, p.name(), o, p);
    } else {
      const std::string name = p.string("Block");
      if (name.empty())
        p.fail("give either 'Block' (an Exodus SHELL4 block) or Generate = 'Plate'");
      const int b = model.meshBlock(name, ElementType::Shell4, p);
      model.claimBlock(name, p);
      if (!(o.thickness > 0)) o.thickness = blockThickness(model, model.mesh.blocks[size_t(b)]);
      index = addFeBlock(model, model.mesh, b, name, o, p);
    }
    if (rigid) {
      finishRigidPart(model, p, o);
    } else {
      shellSolver(model);
    }
    tieNodeSet(model, p, rigid);
    (void)index;
  }

 private:
  // The thickness of the SHELL4 block `b` from its attribute: the one named "thickness", or the
  // first when the attributes have no names (the reader names them attribute_<k>). Shrike's
  // shells have one thickness per part, so the values must agree (to 1e-9).
  double blockThickness(const Model& model, const MeshBlock& b) const {
    const size_t na = b.attributeNames.size();
    int k = -1;
    bool unnamed = na > 0;
    for (size_t a = 0; a < na; ++a) {
      std::string n = b.attributeNames[a];
      for (auto& ch : n) ch = char(std::tolower((unsigned char)ch));
      if (n == "thickness") k = int(a);
      unnamed = unnamed && n == "attribute_" + std::to_string(a + 1);
    }
    const std::string what = "SHELL4 block '" + b.name + "' (id " + std::to_string(b.id) + ")";
    if (k < 0 && !unnamed)
      p_.fail("no 'Thickness' given and " + what +
              (na == 0 ? " has no attributes"
                       : " has no 'thickness' attribute (its attributes: " +
                             joinQuoted(b.attributeNames) + ")") +
              ": give 'Thickness' (mm)");
    if (k < 0) k = 0;
    double lo = 1e300, hi = -1e300;
    for (int e = 0; e < b.numElements(); ++e) {
      const double t = b.attributes[size_t(e) * na + size_t(k)];
      if (!(t > 0) || !std::isfinite(t)) {
        std::ostringstream m;
        m << "element " << (b.elementIds.empty() ? e + 1 : b.elementIds[size_t(e)]) << " of "
          << what << " has the thickness " << t << " (attribute " << k + 1 << " '"
          << b.attributeNames[size_t(k)] << "'): a shell's thickness must be positive and finite";
        p_.fail(m.str());
      }
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
    if (hi - lo > 1e-9 * hi) {
      std::ostringstream m;
      m << "the thickness attribute of " << what << " varies from " << lo << " to " << hi
        << " mm: a Shell part has one thickness; split the block by thickness, or give "
           "'Thickness' to use one value for all its elements";
      p_.fail(m.str());
    }
    if (model.rootRank())
      std::printf("part '%s': thickness %g mm from attribute %d '%s' of %s\n", p_.name().c_str(),
                  hi, k + 1, b.attributeNames[size_t(k)].c_str(), what.c_str());
    return hi;
  }

  Params p_;
};

}  // namespace

SHRIKE_REGISTER(Part, ShellPart, "Shell",
                "Belytschko-Lin-Tsay SHELL4 shell elements (one in-plane point, Gauss points "
                "through the thickness, plane-stress elastic or J2 layers, viscous hourglass "
                "control; theory.md §4.3) from an Exodus block or a generated plate; a part "
                "with a Rigid material is one rigid body, prescribed or free (theory.md §4.4). "
                "Johnson-Cook layers too, with their damage: a failed layer carries no stress "
                "and 'Failed Layers' of them erode the element (theory.md §3.3).")

}  // namespace shrike

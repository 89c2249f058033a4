// Part type "Solid": hex8 elements from an Exodus block or a generated box; deformable (the
// solid solver) or, with a Rigid material, one rigid body (theory.md §4).
#include <cmath>

#include "core/Component.hpp"
#include "core/InitialState.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "core/meshgen/Generators.hpp"
#include "modules/fem/FeParts.hpp"
#include "modules/fem/RigidBody.hpp"
#include "modules/fem/SolidSolver.hpp"
#include "modules/materials/Material.hpp"

namespace shrike {

namespace {

class SolidPart : public Part {
 public:
  static Spec spec() {
    Spec s;
    s.stringRequired("Material", "name of the material (a sublist of 'Materials')");
    s.string("Block", "", "Exodus HEX8 block holding the elements");
    s.string("Generate", "None",
             "generate the elements instead of reading a block: 'Box' (a structured hex8 box) "
             "or 'Bird' (the substitute bird, a cylinder with hemispherical ends, as shrike-mesh's "
             "'Hex Bird')")
        .oneOf({"None", "Box", "Bird"});
    s.vec3("Lower Corner", {0, 0, 0}, "mm", "Box: lower corner");
    s.vec3("Upper Corner", {0, 0, 0}, "mm", "Box: upper corner");
    s.vec3("Cells", {1, 1, 1}, "", "Box: number of elements along x, y and z (whole numbers)");
    s.vec3("Center", {0, 0, 0}, "mm", "Bird: centre");
    s.vec3("Axis", {1, 0, 0}, "", "Bird: axis (flight direction)");
    s.real("Diameter", 0, "mm", "Bird: diameter D").nonNegative();
    s.real("Length", 0, "mm", "Bird: total length L >= D").nonNegative();
    s.real("Element Size", 0, "mm", "Bird: target element edge length").nonNegative();
    s.real("Erosion Time Step Ratio", 0, "",
           "distortion erosion: an element whose time step falls below this fraction of its "
           "step at the start fails (theory.md eq. (83); LS-DYNA *CONTROL_TERMINATION DTMIN "
           "with *CONTROL_TIMESTEP ERODE = 1, OpenRadioss /DT/BRICK/DEL). Like every failure, it "
           "erodes the element or, named by a 'Converted' SPH part, turns it into particles. "
           "0: never; below 1")
        .nonNegative()
        .max(1, true);
    s.real("Erosion Jacobian", 0, "",
           "distortion erosion: an element whose smallest corner scaled Jacobian (Cubit's hex "
           "'Scaled Jacobian' quality, 1 for a cube, <= 0 folded) falls below this fails "
           "(theory.md eq. (84)). 0: never; below 1")
        .nonNegative()
        .max(1, true);
    addTieSpec(s);
    addHourglassSpec(
        s, "Flanagan-Belytschko viscous forces on the 12 hourglass modes (theory.md eq. (33))",
        "Flanagan-Belytschko stiffness form (theory.md eqs. (63)-(65))");
    addInitialMotionSpec(s);
    addInitialStateFieldsSpec(s, false);
    return s;
  }

  explicit SolidPart(const Params& p) : p_(p) {}

  void build(Model& model) override {
    const Params& p = p_;
    MaterialLibrary& lib = materials(model);
    FeBlockOptions o = feBlockOptions(model, p);
    const Material& mat = lib[o.material];
    const bool rigid = mat.rigid();
    for (const char* k : {"Erosion Time Step Ratio", "Erosion Jacobian"})
      if (rigid && p.real(k) > 0)
        p.fail(std::string("'") + k + "' is given but the part's material '" + mat.name() +
               "' is Rigid: a rigid part does not distort (remove it, or give a deformable "
               "material)");
    o.erosionStepRatio = p.real("Erosion Time Step Ratio");
    o.erosionJacobian = p.real("Erosion Jacobian");
    beginRigidPart(model, p, mat, o);
    const std::string gen = p.string("Generate");
    int index;
    if (gen == "Box" && !p.string("Block").empty())
      p.fail("give either 'Block' = '" + p.string("Block") + "' or Generate = 'Box', not both");
    if (gen == "Box") {
      const auto lo = p.vec3("Lower Corner"), hi = p.vec3("Upper Corner"), c = p.vec3("Cells");
      std::array<int, 3> cells{};
      for (int d = 0; d < 3; ++d) {
        if (!(hi[size_t(d)] > lo[size_t(d)]))
          p.fail("'Upper Corner' must exceed 'Lower Corner' in x, y and z");
        if (!(c[size_t(d)] >= 1) || c[size_t(d)] != std::floor(c[size_t(d)]) || c[size_t(d)] > 1e6)
          p.fail("'Cells' must hold whole numbers >= 1");
        cells[size_t(d)] = int(c[size_t(d)]);
      }
      MeshData box;
      try {
        box = hexBox(p.name(), lo, hi, cells);
      } catch (const InputError& e) {
        p.fail(e.what());  // the generator's message, with the part's path
      }
      o.shiftIds = true;
      index = addFeBlock(model, box, 0, p.name(), o, p);
    } else if (gen == "Bird") {
      if (!p.string("Block").empty())
        p.fail("give either 'Block' = '" + p.string("Block") + "' or Generate = 'Bird', not both");
      for (const char* k : {"Diameter", "Length", "Element Size"})
        if (!(p.real(k) > 0)) p.fail(std::string("Generate = 'Bird' needs a positive '") + k + "'");
      if (p.real("Length") < p.real("Diameter")) p.fail("'Length' must be at least 'Diameter'");
      MeshData bird;
      try {
        bird = hexBird(p.name(), p.vec3("Center"), p.vec3("Axis"), p.real("Diameter"),
                       p.real("Length"), p.real("Element Size"));
      } catch (const InputError& e) {
        p.fail(e.what());
      }
      o.shiftIds = true;
      index = addFeBlock(model, bird, 0, p.name(), o, p);
    } else {
      const std::string name = p.string("Block");
      if (name.empty()) p.fail("give either 'Block' (an Exodus HEX8 block) or Generate = 'Box'");
      const int b = model.meshBlock(name, ElementType::Hex8, p);
      model.claimBlock(name, p);
      index = addFeBlock(model, model.mesh, b, name, o, p);
    }
    if (rigid) {
      finishRigidPart(model, p, o);
    } else {
      solidSolver(model);
    }
    tieNodeSet(model, p, rigid);
    (void)index;
  }

 private:
  Params p_;
};

}  // namespace

SHRIKE_REGISTER(Part, SolidPart, "Solid",
                "Hex8 solid elements (one-point integration, Flanagan-Belytschko hourglass "
                "control; theory.md §4.2) from an Exodus block or a generated box; a part with "
                "a Rigid material is one rigid body (theory.md §4.4).")

}  // namespace shrike

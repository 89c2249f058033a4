#include "core/InitialVelocity.hpp"

#include <cmath>
#include <utility>

#include "core/Error.hpp"
#include "core/Model.hpp"
#include "core/io/Exodus.hpp"

namespace shrike {

namespace {
const char* kField = "Initial Velocity Field";
}

void addInitialVelocityFieldSpec(Spec& s) {
  Spec f(
      "an initial velocity field added to 'Initial Velocity' (LS-DYNA "
      "*INITIAL_VELOCITY_GENERATION / *INITIAL_VELOCITY_NODE)");
  f.string("Type", "None",
           "'None': no field; 'Radial': 'Speed' along the unit vector from 'Center'; 'Linear': the "
           "gradient rows times (x - 'Center'); 'Rotation': 'Angular Velocity' x (x - "
           "'Center'); 'Variables': three nodal variables of the mesh file")
      .oneOf({"None", "Radial", "Linear", "Rotation", "Variables"});
  f.vec3("Center", {0, 0, 0}, "mm", "Radial, Linear, Rotation: the centre c");
  f.real("Speed", 0, "mm/ms",
         "Radial: the speed s along (x - c)/|x - c|; positive away from the centre, negative "
         "towards it (an inflow)");
  f.vec3("Gradient X", {0, 0, 0}, "1/ms", "Linear: the row of dv_x/dx_j");
  f.vec3("Gradient Y", {0, 0, 0}, "1/ms", "Linear: the row of dv_y/dx_j");
  f.vec3("Gradient Z", {0, 0, 0}, "1/ms", "Linear: the row of dv_z/dx_j");
  f.vec3("Angular Velocity", {0, 0, 0}, "rad/ms", "Rotation: omega");
  f.strings("Variables", {},
            "Variables: the names of the nodal variables of the mesh file holding v_x, v_y, v_z "
            "(mm/ms), e.g. {VELX, VELY, VELZ}");
  f.integer("Step", 1, "Variables: the time step of the mesh file to read (1: the first)").min(1);
  s.sublist(kField, f);
}

InitialVelocityField::InitialVelocityField(const Params& part, const Model& model, bool fromMesh) {
  if (!part.hasSublist(kField)) return;
  const Params f = part.sublist(kField);
  const std::string type = f.string("Type");
  // Parameters of another Type would be ignored: refuse them.
  const std::vector<std::pair<std::string, std::vector<std::string>>> uses = {
      {"Center", {"Radial", "Linear", "Rotation"}},
      {"Speed", {"Radial"}},
      {"Gradient X", {"Linear"}},
      {"Gradient Y", {"Linear"}},
      {"Gradient Z", {"Linear"}},
      {"Angular Velocity", {"Rotation"}},
      {"Variables", {"Variables"}},
      {"Step", {"Variables"}}};
  for (const auto& [name, types] : uses) {
    if (!f.given(name)) continue;
    bool ok = false;
    for (const auto& t : types) ok = ok || t == type;
    if (!ok)
      f.fail("parameter '" + name + "' does not apply to Type = '" + type + "' (it is used by " +
             joinQuoted(types) + ")");
  }
  c_ = f.vec3("Center");
  if (type == "None") {
    return;
  } else if (type == "Radial") {
    type_ = Type::Radial;
    speed_ = f.real("Speed");
    if (!f.given("Speed")) f.fail("Type = 'Radial' needs 'Speed' (mm/ms)");
  } else if (type == "Linear") {
    type_ = Type::Linear;
    L_ = {f.vec3("Gradient X"), f.vec3("Gradient Y"), f.vec3("Gradient Z")};
    if (!f.given("Gradient X") && !f.given("Gradient Y") && !f.given("Gradient Z"))
      f.fail("Type = 'Linear' needs at least one of 'Gradient X', 'Gradient Y', 'Gradient Z'");
  } else if (type == "Rotation") {
    type_ = Type::Rotation;
    w_ = f.vec3("Angular Velocity");
    if (!f.given("Angular Velocity")) f.fail("Type = 'Rotation' needs 'Angular Velocity' (rad/ms)");
  } else {
    type_ = Type::Variables;
    const auto names = f.strings("Variables");
    if (names.size() != 3)
      f.fail("parameter 'Variables' must name 3 nodal variables (v_x, v_y, v_z), it names " +
             std::to_string(names.size()));
    if (!fromMesh)
      f.fail(
          "Type = 'Variables' reads the mesh file's nodal variables: the part must be read "
          "from a block of the mesh ('Block'), not generated");
    if (model.meshFile.empty()) f.fail("Type = 'Variables' needs a mesh (Mesh/File)");
    try {
      values_ = readExodusNodalVariables(model.meshFile, names, f.integer("Step"));
    } catch (const InputError& e) {
      f.fail(e.what());
    }
  }
}

std::array<double, 3> InitialVelocityField::at(const std::array<double, 3>& x, int node) const {
  const std::array<double, 3> r = {x[0] - c_[0], x[1] - c_[1], x[2] - c_[2]};
  switch (type_) {
    case Type::None:
      return {0, 0, 0};
    case Type::Radial: {
      const double l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      if (!(l > 0)) return {0, 0, 0};
      return {speed_ * r[0] / l, speed_ * r[1] / l, speed_ * r[2] / l};
    }
    case Type::Linear: {
      std::array<double, 3> v{};
      for (int i = 0; i < 3; ++i)
        v[size_t(i)] = L_[size_t(i)][0] * r[0] + L_[size_t(i)][1] * r[1] + L_[size_t(i)][2] * r[2];
      return v;
    }
    case Type::Rotation:
      return {w_[1] * r[2] - w_[2] * r[1], w_[2] * r[0] - w_[0] * r[2],
              w_[0] * r[1] - w_[1] * r[0]};
    case Type::Variables:
      return {values_[0][size_t(node)], values_[1][size_t(node)], values_[2][size_t(node)]};
  }
  return {0, 0, 0};
}

std::array<double, 3> InitialVelocityField::spin() const {
  if (type_ == Type::Rotation) return w_;
  if (type_ == Type::Linear)
    return {0.5 * (L_[2][1] - L_[1][2]), 0.5 * (L_[0][2] - L_[2][0]), 0.5 * (L_[1][0] - L_[0][1])};
  return {0, 0, 0};
}

}  // namespace shrike

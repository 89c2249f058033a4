#include "core/InitialState.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "core/Model.hpp"
#include "core/io/Exodus.hpp"

namespace shrike {

namespace {
const char* kFields = "Initial State Fields";
}

void addInitialStateFieldsSpec(Spec& s, bool density) {
  Spec f(
      "the initial material state from element variables of the part's block in the mesh "
      "file (a previous run's results, for example), element by element");
  if (density)
    f.string("Density", "",
             "the element variable holding each particle's density (kg/mm^3), e.g. DENSITY; "
             "its mass is that density times its volume");
  f.string("Specific Energy", "",
           "the element variable holding the specific internal energy e (J/kg = mm^2/ms^2), "
           "e.g. INTERNAL_ENERGY; it replaces 'Initial Specific Energy' and the EOS's E0");
  f.string("Plastic Strain", "",
           "the element variable holding the equivalent plastic strain (>= 0), e.g. "
           "PLASTIC_STRAIN; shells: every layer's");
  f.integer("Step", 1, "the time step of the mesh file to read (1: the first)").min(1);
  s.sublist(kFields, f);
}

InitialStateFields::InitialStateFields(const Params& part, const Model& model, int meshBlock,
                                       bool rigid) {
  if (!part.hasSublist(kFields)) return;
  const Params f = part.sublist(kFields);
  std::vector<std::string> keys = {"Specific Energy", "Plastic Strain"};
  if (f.has("Density")) keys.insert(keys.begin(), "Density");
  std::vector<std::string> names;
  std::vector<std::vector<double>*> into;
  for (const auto& k : keys) {
    if (f.string(k).empty()) continue;
    names.push_back(f.string(k));
    into.push_back(k == "Density" ? &rho_ : k == "Specific Energy" ? &e_ : &epsp_);
  }
  if (names.empty() && !f.given("Step")) return;  // the sublist's defaults: no field
  if (names.empty())
    f.fail("names no variable: give 'Specific Energy', 'Plastic Strain'" +
           std::string(f.has("Density") ? " or 'Density'" : ""));
  if (rigid) f.fail("the part is rigid: it has no material state to start from");
  if (meshBlock < 0)
    f.fail(
        "the fields are element variables of the mesh file: the part must be read from a "
        "block of the mesh ('Block'), not generated");
  if (model.meshFile.empty()) f.fail("the fields need a mesh (Mesh/File)");
  const MeshBlock& b = model.mesh.blocks[size_t(meshBlock)];
  std::vector<std::vector<double>> values;
  try {
    values = readExodusElementVariables(model.meshFile, b.id, names, f.integer("Step"));
  } catch (const InputError& e) {
    f.fail(e.what());
  }
  for (size_t k = 0; k < names.size(); ++k) {
    std::vector<double>& v = *into[k] = std::move(values[k]);
    if (int(v.size()) != b.numElements())
      f.fail("element variable '" + names[k] + "' has " + std::to_string(v.size()) +
             " values, block '" + b.name + "' " + std::to_string(b.numElements()) + " elements");
    for (size_t e = 0; e < v.size(); ++e) {
      const bool bad = into[k] == &rho_ ? !(v[e] > 0) : into[k] == &epsp_ ? !(v[e] >= 0) : false;
      if (!bad) continue;
      std::ostringstream m;
      m << "element variable '" << names[k] << "' is " << v[e] << " at element "
        << (b.elementIds.empty() ? (long long)(e + 1) : b.elementIds[e]) << " of block '" << b.name
        << "': "
        << (into[k] == &rho_ ? "a density must be positive"
                             : "a plastic strain must not be negative");
      f.fail(m.str());
    }
  }
}

}  // namespace shrike

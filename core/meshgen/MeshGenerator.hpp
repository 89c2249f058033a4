// Mesh generators as components: `shrike-mesh SPEC.xml -o MESH.e` appends the pieces its
// spec names, each a sublist selected by Type ("Hex Box", "Particle Bird", "Fan", ...).
#pragma once

#include "core/MeshData.hpp"
#include "core/Parameters.hpp"

namespace shrike {

class MeshGenerator {
 public:
  static constexpr const char* kKind = "Mesh Generator";
  virtual ~MeshGenerator() = default;
  virtual MeshData generate() const = 0;
};

// The Spec of a shrike-mesh input: named sublists, each one Mesh Generator.
Spec meshSpecFileSpec();

// Builds the mesh a validated spec describes (pieces appended in order, block names = sublist
// names).
MeshData generateMesh(const Params& spec);

}  // namespace shrike

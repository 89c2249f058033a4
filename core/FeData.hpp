// Finite-element data in Kokkos views (theory.md §4): nodes (owned first, then nodes shared
// with or ghosted from other ranks) and element blocks. Filled by the FE module's parts; the
// scheduler's integrator advances the nodes like the particles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/MeshData.hpp"
#include "core/Views.hpp"

namespace shrike {

struct NodeData {
  int numOwned = 0;
  int numGhost = 0;
  int size() const { return numOwned + numGhost; }
  Vec3View x, v, a, vs, x0;  // as for particles: v is the half-step velocity
  Vec3View f;                // assembled nodal force
  ScalarView m;              // lumped mass
  GidView gid;               // Exodus node id
  IntView owner;             // owning rank
  Kokkos::View<std::uint32_t*, Layout, MemSpace> sets;  // node-set membership bits
};

struct ElementBlockData {
  std::string name;
  ElementType type = ElementType::Hex8;
  int material = -1;
  int part = -1;
  Int2DView connectivity;  // (element, local node) -> index into NodeData
  GidView gid;             // Exodus element id
  IntView status;          // active / eroded
  SymTensorView S;         // deviatoric stress at the integration point
  ScalarView p, rho, e, epsp;
  int numElements() const { return int(gid.extent(0)); }
};

}  // namespace shrike

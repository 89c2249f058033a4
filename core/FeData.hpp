// Finite-element data in Kokkos views (theory.md §4): nodes and element blocks. On each rank the
// nodes are those of its elements (and every node of a rigid body); a node on several ranks is
// "shared": each rank holds a copy, the ranks sum their force and mass contributions through the
// node plan of core/comm, and the copies then advance identically. `counted` marks the one copy
// (the lowest rank's) that enters sums and output.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/MeshData.hpp"
#include "core/Views.hpp"

namespace shrike {

struct NodeData {
  int count = 0;
  int size() const { return count; }
  Vec3View x, v, a, vs, x0;  // as for particles: v is the half-step velocity v^{n-1/2}
  Vec3View f;                // assembled nodal force: f = fe + fx + fc (theory.md §6.4)
  Vec3View fc;               // its contact part (output: CONTACT_FORCE) at t^n
  Vec3View fx;               // its body-force part (gravity), the same on every copy
  ScalarView m;              // lumped mass (summed over ranks)
  // Rotational degrees of freedom (shell nodes; theory.md §4.3): angular velocity w at n-1/2
  // and its integer-time value ws (as v and vs), the assembled moment mt at t^n and the lumped
  // rotational inertia Im (a scalar, the same about every axis; 0 on nodes without rotations).
  Vec3View w, ws, mt;
  ScalarView Im;
  GidView gid;      // mesh node id
  IntView counted;  // 1 on the rank whose copy enters sums and output
  IntView body;     // rigid body index, -1 for deformable nodes
  IntView part;     // the part of the first element that claimed the node
  Kokkos::View<std::uint32_t*, Layout, MemSpace> sets;  // node-set membership bits

  template <class F>
  void forEachField(F&& f_) {
    f_(x), f_(v), f_(a), f_(vs), f_(x0), f_(f), f_(fc), f_(fx), f_(m), f_(w), f_(ws), f_(mt),
        f_(Im), f_(gid), f_(counted), f_(body), f_(part), f_(sets);
  }
  // The names of the views in forEachField's order (view labels "nodes.<name>", messages).
  static constexpr const char* kFieldNames[] = {"x",  "v",   "a",       "vs",   "x0",   "f",
                                                "fc", "fx",  "m",       "w",    "ws",   "mt",
                                                "Im", "gid", "counted", "body", "part", "sets"};
  // Element contributions to the nodes summed in a fixed order (theory.md §6.4): force (0-2)
  // and moment (3-5) of one element at one of its nodes, one row per slot (ElementBlockData::
  // slot). Not a node field: written by the element kernels, read by the node plan.
  Kokkos::View<Real* [6], Layout, MemSpace> slots;
  void resize(int n);
};

// Per-element hourglass state of the stiffness form (theory.md eqs. (63)-(67)): hex8 the 4 x 3
// generalized hourglass forces Q_alpha,i (mode-major) and the stiffness they were last updated
// with; shells the 5 mode forces (membrane x, y, out-of-plane, rotational x, y) and the 3
// stiffnesses (membrane, out-of-plane, rotational).
using HourglassStateView = Kokkos::View<Real* [13], Layout, MemSpace>;

// Hourglass control of a block: the viscous Flanagan-Belytschko / Belytschko-Tsay form or the
// stiffness form (LS-DYNA IHQ = 1 / 4).
enum class HourglassType { Viscous = 0, Stiffness = 1 };

// Element status, as for particles: active elements contribute; eroded ones stay in the output.
struct ElementBlockData {
  std::string name;    // output block name (the part's block)
  int meshBlock = -1;  // index into Model::mesh.blocks (the input's block); -1: generated
  ElementType type = ElementType::Hex8;
  int material = -1;
  int part = -1;
  int body = -1;           // rigid body index (rigid blocks have no stress)
  double hourglass = 0.1;  // Flanagan-Belytschko coefficient
  HourglassType hourglassType = HourglassType::Viscous;
  double thickness = 0;  // shells
  int layers = 0;        // shells: through-thickness integration points
  int failedLayers = 1;  // shells: the element erodes when this many layers have failed
  // Hex8 distortion erosion (theory.md eqs. (83)-(84)); 0: off.
  double erosionStepRatio = 0;  // fail when the element step falls below this share of step0
  double erosionJacobian = 0;   // fail when the smallest corner scaled Jacobian falls below this
  double density = 0;      // the material's reference density (shells: the nodes' inertia share)
  Int2DView connectivity;  // (element, local node) -> index into NodeData
  // (element, local node) -> row of NodeData::slots where the element puts its contribution to
  // that node instead of adding it, or -1 (added at once). Set by the node plan for the nodes
  // whose sum it orders (shared by ranks); empty when there is none.
  Int2DView slot;
  GidView gid;              // mesh element id
  IntView status;           // kActive / kEroded
  ScalarView mass, volume;  // element mass (constant), current volume (or area for shells)
  HourglassStateView hourglassState;  // stiffness hourglass forces (zero with the viscous form)
  ScalarView step0;  // hex8: the element's time step at its first update (eq. (83)); 0 before
  // Material point state (one per element for hex8; per layer for shells, element-major).
  SymTensorView S, D;
  Vec3View W;
  IntView pointMaterial, pointStatus;
  ScalarView p, c, rho, e, epsp, q;  // q: bulk viscosity pressure
  ScalarView damage;                 // Johnson-Cook damage D (theory.md eq. (58))
  ScalarView temperature;            // K (theory.md eq. (26b)); 0 for materials without one
  // The block's exterior faces (hex8: faces of one element only, outward by the right-hand
  // rule; shells: the element itself, two-sided): node indices, and the volume of the element
  // each belongs to (contact stiffness). Every rank holds all of them, with their nodes.
  Int2DView faces;
  ScalarView faceVolume;
  // Every face of the block, on the host (the eroding contact surface, theory.md §5.5): hex8,
  // each face once, outward for its first element (faceElements[f][0], the lower index), with
  // the second element sharing it or -1 (exterior); shells, the element itself. The elements'
  // mesh ids (gid) and set-up volumes. Node indices as `faces`.
  std::vector<std::array<int, 4>> allFaces;
  std::vector<std::array<long long, 2>> allFaceElements;
  std::vector<std::array<double, 2>> allFaceVolumes;
  // Set before the decomposition by an eroding contact on the block: the nodes of allFaces
  // (interior faces too) are then held by every rank, as those of `faces`.
  bool allFaceNodesEverywhere = false;
  int numFaces() const { return int(faces.extent(0)); }
  int numElements() const { return int(gid.extent(0)); }
  int pointsPerElement() const { return numElements() > 0 ? int(p.extent(0)) / numElements() : 1; }

  // Per-element views, then per-point views (pointsPerElement() entries per element).
  template <class F>
  void forEachElementField(F&& f) {
    f(connectivity), f(gid), f(status), f(mass), f(volume), f(hourglassState), f(step0);
  }
  template <class F>
  void forEachPointField(F&& f) {
    f(S), f(D), f(W), f(pointMaterial), f(pointStatus), f(p), f(c), f(rho), f(e), f(epsp), f(q),
        f(damage), f(temperature);
  }
  // Allocates every view for n elements of `points` material points each.
  void allocate(int n, int nodesPerElement, int points);
};

}  // namespace shrike

// Building FE parts (theory.md §4): nodes shared by id between blocks and parts, element blocks
// with lumped masses, node sets; the solid solver and the rigid bodies they feed.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <unordered_map>

#include "core/InitialVelocity.hpp"
#include "core/Model.hpp"
#include "core/Parameters.hpp"

namespace shrike {

// Mesh node id -> index into model.nodes, while the parts are built (every rank builds all).
struct FeNodeMap {
  std::unordered_map<long long, int> index;
  long long maxNodeId = 0, maxElementId = 0;  // generated meshes are numbered after these
};
FeNodeMap& feNodeMap(Model& model);

struct FeBlockOptions {
  int part = -1, material = -1, body = -1;
  double hourglass = 0.1;
  HourglassType hourglassType = HourglassType::Viscous;
  double thickness = 0;  // shells
  int layers = 0;        // shells
  int failedLayers = 1;  // shells: failed layers that erode the element (LS-DYNA NUMFIP)
  double erosionStepRatio = 0, erosionJacobian = 0;  // hex8 distortion erosion; 0: off
  std::array<double, 3> velocity{0, 0, 0};           // initial velocity
  std::array<double, 3> omega{0, 0, 0};              // initial angular velocity (rad/ms)
  std::array<double, 3> center{0, 0, 0};             // of the initial rotation
  bool shiftIds = false;  // generated mesh: number its nodes and elements after the existing ones
  // 'Initial Velocity Field' (core/InitialVelocity.hpp), added to the nodes' initial velocity.
  std::shared_ptr<const InitialVelocityField> field;
};

// Adds block `blockIndex` of `mesh` to the model (nodes merged by id, mass lumped to the nodes,
// the part and the mesh's node sets as node-set bits); returns the index in model.elements.
int addFeBlock(Model& model, const MeshData& mesh, int blockIndex, const std::string& name,
               const FeBlockOptions& o, const Params& where);

class Material;

// The "Rigid Body" sublist shared by the Solid and Shell parts (motion of a rigid part).
Spec rigidBodySpec();
// The initial motion every FE part declares: Initial Velocity, Initial Angular Velocity,
// Rotation Center and the Rigid Body sublist.
void addInitialMotionSpec(Spec& s);
// 'Hourglass Type' and 'Hourglass Coefficient' of the Solid and Shell parts, with the element's
// own descriptions of its viscous and stiffness forms.
void addHourglassSpec(Spec& s, const std::string& viscous, const std::string& stiffness);
// The largest stiffness hourglass coefficient (theory.md eq. (65): beyond it the hex8 hourglass
// modes could set a step below the element's at CFL 0.9).
constexpr double kStiffnessHourglassMax = 0.15;
// The options every FE part reads: its material, part id, hourglass type and coefficient
// (checked against the type's range, kStiffnessHourglassMax) and initial motion.
FeBlockOptions feBlockOptions(Model& model, const Params& p);
// Before the elements are built: checks that 'Rigid Body' is only given for a Rigid material;
// for a rigid part adds its body (prescribed or free) and, for a prescribed motion, sets the
// nodes' initial velocity field to it.
void beginRigidPart(Model& model, const Params& p, const Material& mat, FeBlockOptions& o);
// After: mass properties, and for a free body its initial momentum from the initial velocity
// and angular velocity of the part (InputError when it moves along a held direction).
void finishRigidPart(Model& model, const Params& p, FeBlockOptions& o);

// 'Tied Node Set' / 'Tied To' (solid and shell parts): the declaration, and after the part's
// elements are built, the set's nodes joined to the rigid body of the named part.
void addTieSpec(Spec& s);
void tieNodeSet(Model& model, const Params& p, bool rigid);

}  // namespace shrike

// Solid elements turned into particles during the run (theory.md §4.6, LS-DYNA
// *DEFINE_ADAPTIVE_SOLID_TO_SPH): every hex8 element of a Solid part that fails (erosion strain,
// Johnson-Cook damage, the FE erosion time step, inversion) wakes the n^3 dormant particles made
// for it at set-up, which take its mass, momentum, stress, plastic strain, damage and internal
// energy. The particles' global ids come from the element, so a conversion is the same on any
// number of ranks; the kinetic energy that the averaging over the element removes is booked as
// the conversion's work.
#pragma once

#include <unordered_map>
#include <vector>

#include "core/Component.hpp"

namespace shrike {

struct SolidToSphOptions {
  int sourcePart = -1;  // the Solid part whose elements convert
  int targetPart = -1;  // the SPH part that receives the particles
  int perEdge = 1;      // n: particles per element edge
  int material = -1;    // the particles' material: the elements' without failure
  double cslh = 1.2;    // h = CSLH x the particle's volume^(1/3)
  // Mesh element id -> global id of the element's first particle (the others follow).
  std::unordered_map<GlobalId, GlobalId> firstParticle;
};

class SolidToSph : public Component {
 public:
  explicit SolidToSph(SolidToSphOptions o) : opt_(std::move(o)) {}
  std::string name() const override { return "solid to SPH"; }
  std::vector<Phase> phases() const override { return {}; }
  void run(Phase, Model&) override {}
  bool convertItems(int stage, Model& model, Collective& c, bool& converted) override;
  int sourcePart() const { return opt_.sourcePart; }
  // The index in Model::elements of part `part`'s hex8 block, or -1.
  static int sourceBlock(const Model& model, int part);
  void addSums(const Model& model, LocalSums& s) const override;
  void saveState(StateWriter& w, const Model& model) const override;
  void loadState(const StateReader& r, Model& model) override;

  // Values per particle in a conversion record (theory.md eqs. (79), (80)): gid, m, x, v, vs, h,
  // rho, e, epsp, damage, S, material, temperature.
  static constexpr int kParticleValues = 24;
  // Per element: its mesh id, mass, its 8 nodes' mesh ids, its particle count.
  static constexpr int kElementValues = 11;
  // Wakes the dormant particles of `records` (kParticleValues each, sorted by gid) owned here
  // (public: it holds a device lambda).
  static void wake(ParticleSet& P, const std::vector<double>& records);

 private:
  // This rank's newly failed elements as records; they become kConverted.
  std::vector<double> collect(Model& model);
  // Every rank: the converted elements' shares of their nodes' masses leave the nodes.
  void removeNodeMasses(Model& model, const std::vector<double>& all);

  SolidToSphOptions opt_;
  int block_ = -2;  // index into Model::elements (-2: not looked up yet)
  // Accumulated over this rank's conversions (exact sums): elements, mass, and the kinetic
  // energy the averaging removed (theory.md eq. (82)), also as its negative (the work term).
  ExactSum converted_, convertedMass_, lost_, lostWork_;
  std::unordered_map<GlobalId, int> nodeIndex_;
  int nodeIndexFor_ = -1;
};

}  // namespace shrike

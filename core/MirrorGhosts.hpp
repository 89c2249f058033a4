// Symmetry planes by mirror ghosts (theory.md §2.8): every particle (owned or halo ghost)
// within the interaction range of a plane gets a mirror image behind it, with reflected
// position, velocity and stress. Planes are processed in order and mirrors of earlier planes
// are mirrored by later ones, so edges and corners where planes meet are covered. The plan is
// built at each rebuild, after the halo, and refreshed with every field group.
#pragma once

#include <array>
#include <vector>

#include "core/Particles.hpp"

namespace shrike {

struct MirrorPlane {
  std::array<double, 3> point{0, 0, 0};
  std::array<double, 3> normal{0, 0, 1};  // unit, pointing into the material
};

class MirrorGhosts {
 public:
  void addPlane(const MirrorPlane& p) { planes_.push_back(p); }
  bool empty() const { return planes_.empty(); }
  const std::vector<MirrorPlane>& planes() const { return planes_; }
  // Appends the mirrors after the existing ghosts (P.numGhost grows) and fills them.
  void build(ParticleSet& P, double range);
  // Copies the group's fields from the sources to the mirrors, reflected.
  void refresh(FieldGroup g, ParticleSet& P) const;
  int size() const { return int(source_.extent(0)); }
  // Sets the order keys of the mirrors (ParticleSet::key): the source's key with bit k set for
  // an image in plane k. The keys of the other items must be set.
  void markKeys(const GidView& key) const;

 private:
  std::vector<MirrorPlane> planes_;
  IntView source_;               // source particle of each mirror
  std::vector<int> planeStart_;  // mirrors of plane k: [planeStart_[k], planeStart_[k+1])
  int first_ = 0;                // index of the first mirror in the particle views
};

}  // namespace shrike

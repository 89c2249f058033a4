// Recursive coordinate bisection of the particles by Zoltan2 (theory.md §6), and the regions
// it leaves behind: a tree of axis-aligned cuts that says which rank owns any point, so that
// particles can migrate between re-partitions.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace shrike {

struct Box {
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  bool empty() const { return lo[0] > hi[0]; }
  void add(const double* x) {
    for (std::size_t d = 0; d < 3; ++d)
      lo[d] = std::min(lo[d], x[d]), hi[d] = std::max(hi[d], x[d]);
  }
};

// The RCB regions as a binary tree of cuts, rebuilt from the parts' bounding boxes: RCB parts
// are separable by one axis-aligned plane at every level, so the tree is recovered exactly.
class RegionTree {
 public:
  // boxes[r]: bounding box of the items assigned to part r (empty boxes allowed).
  void build(const std::vector<Box>& boxes);
  int owner(const double* x) const;  // the part whose region holds x
  bool valid() const { return !nodes_.empty(); }

 private:
  struct Node {
    int dim = -1;  // -1: leaf
    double cut = 0;
    int left = -1, right = -1;  // child nodes (x[dim] < cut goes left)
    int part = -1;              // leaf: its part
  };
  int buildNode(std::vector<int> parts, const std::vector<Box>& boxes);
  std::vector<Node> nodes_;
};

// Zoltan2 PartitioningProblem with algorithm "rcb" over the given points and weights:
// returns the part (rank) of every point. partSizes (one per rank, any positive scale; empty:
// equal) are the shares of the total weight the parts should get. Collective.
std::vector<int> rcbPartition(const std::vector<double>& xyz, const std::vector<double>& weights,
                              const std::vector<long long>& gids, double imbalanceTolerance,
                              const std::vector<double>& partSizes = {});

}  // namespace shrike

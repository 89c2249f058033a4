#include "core/comm/Rcb.hpp"

#include "core/Comm.hpp"
#include "core/comm/MpiWorld.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <Zoltan2_BasicVectorAdapter.hpp>
#include <Zoltan2_PartitioningProblem.hpp>

#include <algorithm>
#include <limits>
#include <mpi.h>

namespace shrike {

std::vector<int> rcbPartition(const std::vector<double>& xyz, const std::vector<double>& weights,
                              const std::vector<long long>& gids, double imbalanceTolerance,
                              const std::vector<double>& partSizes) {
  using Types = Zoltan2::BasicUserTypes<double, int, long long>;
  using Adapter = Zoltan2::BasicVectorAdapter<Types>;
  const int n = int(gids.size());
  int size = 1;
  MPI_Comm_size(mpiWorld(), &size);
  if (size == 1) return std::vector<int>(size_t(n), 0);
  // Zoltan fails on an empty problem (a model without particles, or without deformable
  // elements): nothing to partition.
  long long local = n, total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, mpiWorld());
  if (total == 0) return {};
  // Fewer items than ranks (a one-element mesh at 2 ranks, two elements at 3): Zoltan's RCB
  // fails when it is asked for more parts than there are items (LB_Partition returns an error,
  // found by the Johnson-Cook damage tests). Ask for one part per item instead; the ranks
  // past them own nothing, which the element and particle plans allow (empty ranks).
  const int numParts = int(std::min<long long>(size, total));
  if (numParts == 1) return std::vector<int>(size_t(n), 0);
  // Zoltan2 reads x, y, z with a stride of 3 from one interleaved array.
  static const double dummy[3] = {0, 0, 0};
  const double* base = n > 0 ? xyz.data() : dummy;
  Adapter adapter(n, gids.data(), base, base + 1, base + 2, 3, 3, 3, true,
                  n > 0 ? weights.data() : dummy, 1);
  Teuchos::ParameterList params("zoltan2");
  params.set("algorithm", "rcb");
  params.set("imbalance_tolerance", imbalanceTolerance);
  params.set("num_global_parts", numParts);
  params.sublist("zoltan_parameters").set("DEBUG_LEVEL", "0");
  // Dots on a cut all go to the same side. Zoltan otherwise splits a plane of equal coordinates
  // (a lattice layer) between the two sides to meet the tolerance; the parts' boxes then touch
  // at that plane, the region tree cannot tell the two halves apart, and the next migration
  // moves one half back, undoing the balance (found by tests/unit/ParallelTest.cpp).
  params.sublist("zoltan_parameters").set("RCB_RECTILINEAR_BLOCKS", "1");
  Teuchos::RCP<const Teuchos::Comm<int>> comm = Teuchos::rcp(new Teuchos::MpiComm<int>(mpiWorld()));
  Zoltan2::PartitioningProblem<Adapter> problem(&adapter, &params, comm);
  // Every rank passes every part's size (Zoltan takes each part id once over all ranks: root
  // gives them, the others none).
  std::vector<int> ids;
  std::vector<double> sizes;
  if (!partSizes.empty() && Comm::world().root())
    for (int r = 0; r < numParts; ++r) ids.push_back(r), sizes.push_back(partSizes[size_t(r)]);
  if (!partSizes.empty()) problem.setPartSizes(int(ids.size()), ids.data(), sizes.data());
  problem.solve();
  const int* parts = problem.getSolution().getPartListView();
  return std::vector<int>(parts, parts + n);
}

void RegionTree::build(const std::vector<Box>& boxes) {
  nodes_.clear();
  std::vector<int> parts;
  for (int r = 0; r < int(boxes.size()); ++r) parts.push_back(r);
  buildNode(parts, boxes);
}

int RegionTree::buildNode(std::vector<int> parts, const std::vector<Box>& boxes) {
  const int id = int(nodes_.size());
  nodes_.push_back({});
  // Parts with no items own no region; the first part of the group takes their place.
  std::vector<int> live;
  for (int p : parts)
    if (!boxes[size_t(p)].empty()) live.push_back(p);
  if (live.size() <= 1) {
    nodes_[size_t(id)].part = live.empty() ? parts.front() : live.front();
    return id;
  }
  // Find the axis and plane separating the live parts into two non-empty groups, choosing the
  // widest gap (the RCB cut lies in it).
  int bestDim = -1;
  double bestGap = -std::numeric_limits<double>::infinity(), bestCut = 0;
  for (int d = 0; d < 3; ++d) {
    std::vector<int> order = live;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return boxes[size_t(a)].lo[size_t(d)] < boxes[size_t(b)].lo[size_t(d)];
    });
    double maxHi = -std::numeric_limits<double>::infinity();
    for (size_t k = 0; k + 1 < order.size(); ++k) {
      maxHi = std::max(maxHi, boxes[size_t(order[k])].hi[size_t(d)]);
      double minLo = std::numeric_limits<double>::infinity();
      for (size_t j = k + 1; j < order.size(); ++j)
        minLo = std::min(minLo, boxes[size_t(order[j])].lo[size_t(d)]);
      const double gap = minLo - maxHi;
      if (gap > bestGap) bestGap = gap, bestDim = d, bestCut = 0.5 * (minLo + maxHi);
    }
  }
  // No separating plane (overlapping boxes: not an RCB result): split at the best overlap
  // anyway; ownership stays well defined, only less tight.
  std::vector<int> left, right;
  for (int p : live)
    (0.5 * (boxes[size_t(p)].lo[size_t(bestDim)] + boxes[size_t(p)].hi[size_t(bestDim)]) < bestCut
         ? left
         : right)
        .push_back(p);
  if (left.empty() || right.empty()) {
    left.assign(live.begin(), live.begin() + long(live.size() / 2));
    right.assign(live.begin() + long(live.size() / 2), live.end());
  }
  nodes_[size_t(id)].dim = bestDim;
  nodes_[size_t(id)].cut = bestCut;
  const int l = buildNode(left, boxes);
  const int r = buildNode(right, boxes);
  nodes_[size_t(id)].left = l;
  nodes_[size_t(id)].right = r;
  return id;
}

int RegionTree::owner(const double* x) const {
  int n = 0;
  while (nodes_[size_t(n)].dim >= 0) {
    const Node& node = nodes_[size_t(n)];
    n = x[node.dim] < node.cut ? node.left : node.right;
  }
  return nodes_[size_t(n)].part;
}

}  // namespace shrike

// The FE decomposition and its node plan (theory.md §6): deformable elements are split between
// the ranks by Zoltan2 RCB on their centroids, once, at set-up; every rank keeps the nodes of its
// elements, and the nodes it shares with other ranks get their elements' forces through this
// plan's slots, added in element order on every copy (theory.md §6.4). Rigid
// bodies are held whole by every rank (their nodes move with the body, which every rank
// advances identically from globally reduced resultants).
#pragma once

#include <memory>
#include <vector>

#include "core/Scheduler.hpp"

namespace shrike {

class MpiNodeExchange : public NodeExchange {
 public:
  // Keeps this rank's share of the elements every rank built; renumbers the nodes; marks the
  // counted copy of every node (the lowest rank holding it). Collective.
  static std::shared_ptr<MpiNodeExchange> distribute(Model& model);
  void assembleSlots(Model& model) override;

 private:
  // The element slots (theory.md §6.4): rows of NodeData::slots sent to each rank (in the order
  // of the elements and their local nodes), rows received from each, and for every slot node
  // its sources in element order.
  void planSlots(Model& model, const std::vector<std::pair<int, int>>& elems,
                 const std::vector<int>& owner,
                 const std::vector<Kokkos::View<int**, Layout, HostSpace>>& conn,
                 const std::vector<int>& localOf, const std::vector<std::vector<int>>& users,
                 const std::vector<int>& newIndex);
  std::vector<int> slotRecvCount_;  // rows received from each rank
  // The plan in device views: the rows sent (rank after rank, from slotSendStart_), the slot
  // nodes, their sources' offsets and sources; the kept buffers and their host mirrors (MPI).
  std::vector<int> slotSendStart_;
  IntView slotSendRows_, slotNodes_, slotOffsets_, slotSources_;
  ScalarView slotOut_, slotIn_;
  HostMirror<ScalarView> slotOutHost_, slotInHost_;
};

}  // namespace shrike

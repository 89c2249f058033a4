#include "core/comm/NodeExchange.hpp"

#include <mpi.h>

#include <algorithm>
#include <iostream>
#include <type_traits>

#include "core/Comm.hpp"
#include "core/comm/Rcb.hpp"

namespace shrike {

namespace {

// Keeps the items keep[k] (old indices, increasing) of a view of `per` entries per item.
template <class V>
void compact(V& view, const std::vector<int>& keep, int per) {
  using Host = typename V::HostMirror;
  auto old = Kokkos::create_mirror_view_and_copy(HostSpace(), view);
  int nc = 1;
  if constexpr (V::rank == 2) nc = int(view.extent(1));
  V fresh;
  if constexpr (V::rank_dynamic == 1)
    fresh = V(view.label(), keep.size() * size_t(per));
  else
    fresh = V(view.label(), keep.size() * size_t(per), size_t(nc));
  Host h = Kokkos::create_mirror_view(fresh);
  for (size_t k = 0; k < keep.size(); ++k)
    for (int j = 0; j < per; ++j) {
      const size_t from = size_t(keep[k]) * size_t(per) + size_t(j),
                   to = k * size_t(per) + size_t(j);
      if constexpr (V::rank == 1)
        h(to) = old(from);
      else
        for (int c = 0; c < nc; ++c) h(to, c) = old(from, c);
    }
  Kokkos::deep_copy(fresh, h);
  view = fresh;
}

}  // namespace

std::shared_ptr<MpiNodeExchange> MpiNodeExchange::distribute(Model& model) {
  const Comm& comm = Comm::world();
  const int me = comm.rank(), P = comm.size();
  auto plan = std::make_shared<MpiNodeExchange>();
  NodeData& N = model.nodes;
  if (N.count == 0) return plan;
  const int nn = N.count;
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
  auto hbody = Kokkos::create_mirror_view_and_copy(HostSpace(), N.body);

  // 1. The deformable elements, numbered block after block; RCB on their centroids. Every rank
  // holds all of them: each hands Zoltan2 one slice and the parts are gathered back.
  std::vector<std::pair<int, int>> elems;  // (block, element)
  std::vector<Kokkos::View<int**, Layout, HostSpace>> conn;
  for (size_t b = 0; b < model.elements.size(); ++b) {
    conn.push_back(
        Kokkos::create_mirror_view_and_copy(HostSpace(), model.elements[b].connectivity));
    if (model.elements[b].body >= 0) continue;
    for (int e = 0; e < model.elements[b].numElements(); ++e) elems.emplace_back(int(b), e);
  }
  const long long ne = (long long)elems.size();
  const long long lo = ne * me / P, hi = ne * (me + 1) / P;
  std::vector<double> xyz, w;
  std::vector<long long> gids;
  for (long long k = lo; k < hi; ++k) {
    const auto [b, e] = elems[size_t(k)];
    const int npe = int(conn[size_t(b)].extent(1));
    double c[3] = {0, 0, 0};
    for (int a = 0; a < npe; ++a)
      for (int d = 0; d < 3; ++d) c[d] += hx(conn[size_t(b)](e, a), d) / npe;
    xyz.insert(xyz.end(), c, c + 3);
    w.push_back(1.0);
    gids.push_back(k);
  }
  const std::vector<int> mine = rcbPartition(xyz, w, gids, 1.02);
  const std::vector<int> owner = comm.allGather(mine);  // slice order = element order

  // 2. Which ranks use each node.
  std::vector<std::vector<int>> users(static_cast<size_t>(nn));
  for (long long k = 0; k < ne; ++k) {
    const auto [b, e] = elems[size_t(k)];
    const int r = owner[size_t(k)];
    for (int a = 0; a < int(conn[size_t(b)].extent(1)); ++a) {
      auto& u = users[size_t(conn[size_t(b)](e, a))];
      if (std::find(u.begin(), u.end(), r) == u.end()) u.push_back(r);
    }
  }
  // Nodes of exterior faces are held by every rank: contact may act on them from any rank's
  // particles, and the node plan sums those forces like the element forces.
  std::vector<int> allRanks(static_cast<size_t>(P));
  for (int r = 0; r < P; ++r) allRanks[size_t(r)] = r;
  for (const auto& E : model.elements) {
    if (E.body >= 0) continue;
    auto hf = Kokkos::create_mirror_view_and_copy(HostSpace(), E.faces);
    for (size_t f = 0; f < hf.extent(0); ++f)
      for (int a = 0; a < 4; ++a) users[size_t(hf(f, a))] = allRanks;
    // An eroding contact's block: its interior faces may become exterior (theory.md §5.5).
    if (E.allFaceNodesEverywhere)
      for (const auto& f : E.allFaces)
        for (int a = 0; a < 4; ++a) users[size_t(f[size_t(a)])] = allRanks;
  }
  // Nodes of deformable elements tied to a rigid body ('Tied Node Set') are held by every rank
  // with the body: their element forces are summed on every copy like a shared node's, so the
  // body's resultant and its drive's work take them all, whichever rank has the elements.
  for (int i = 0; i < nn; ++i)
    if (hbody(i) >= 0 && !users[size_t(i)].empty()) users[size_t(i)] = allRanks;
  for (auto& u : users) std::sort(u.begin(), u.end());

  const std::vector<Kokkos::View<int**, Layout, HostSpace>> connGlobal = conn;  // mesh node numbers
  std::vector<int> localOf(size_t(ne), -1);  // deformable element k -> its index on this rank

  // 3. Keep my elements (all of a rigid block) and their nodes.
  std::vector<int> keepNode;
  std::vector<int> newIndex(size_t(nn), -1);
  for (int i = 0; i < nn; ++i) {
    const auto& u = users[size_t(i)];
    const bool rigid = hbody(i) >= 0;
    const bool used = rigid || std::binary_search(u.begin(), u.end(), me) || (u.empty() && me == 0);
    if (!used) continue;
    newIndex[size_t(i)] = int(keepNode.size());
    keepNode.push_back(i);
  }
  {
    long long k = 0;
    for (size_t b = 0; b < model.elements.size(); ++b) {
      auto& blk = model.elements[b];
      const int per = blk.pointsPerElement();
      std::vector<int> keep;
      for (int e = 0; e < blk.numElements(); ++e) {
        if (blk.body >= 0) {
          keep.push_back(e);
          continue;
        }
        if (owner[size_t(k)] == me) localOf[size_t(k)] = int(keep.size()), keep.push_back(e);
        ++k;
      }
      if (blk.body >= 0) continue;  // rigid blocks stay whole (and take no deformable number)
      auto& c = conn[b];
      auto fresh = Kokkos::View<int**, Layout, HostSpace>("conn", keep.size(), c.extent(1));
      for (size_t j = 0; j < keep.size(); ++j)
        for (size_t a = 0; a < c.extent(1); ++a) fresh(j, a) = c(keep[j], a);
      c = fresh;
      blk.forEachElementField([&](auto& v) { compact(v, keep, 1); });
      blk.forEachPointField([&](auto& v) { compact(v, keep, per); });
    }
  }
  // Connectivity to the new node numbering.
  for (size_t b = 0; b < model.elements.size(); ++b) {
    auto& c = conn[b];
    for (size_t e = 0; e < c.extent(0); ++e)
      for (size_t a = 0; a < c.extent(1); ++a) c(e, a) = newIndex[size_t(c(e, a))];
    auto dev = Int2DView(model.elements[b].name + ".connectivity", c.extent(0), c.extent(1));
    Kokkos::deep_copy(dev, c);
    model.elements[b].connectivity = dev;
    auto hf = Kokkos::create_mirror_view_and_copy(HostSpace(), model.elements[b].faces);
    for (size_t f = 0; f < hf.extent(0); ++f)
      for (int a = 0; a < 4; ++a) hf(f, a) = newIndex[size_t(hf(f, a))];
    auto df = Int2DView(model.elements[b].name + ".faces", hf.extent(0), 4);
    Kokkos::deep_copy(df, hf);
    model.elements[b].faces = df;
    for (auto& f : model.elements[b].allFaces)  // -1: a node this rank does not hold
      for (int a = 0; a < 4; ++a) f[size_t(a)] = newIndex[size_t(f[size_t(a)])];
  }
  N.forEachField([&](auto& v) { compact(v, keepNode, 1); });
  N.count = int(keepNode.size());

  // 4. The counted copy (the lowest rank holding the node; rank 0 for a rigid body's).
  auto counted = Kokkos::create_mirror_view(N.counted);
  for (size_t j = 0; j < keepNode.size(); ++j) {
    const int i = keepNode[j];
    const auto& u = users[size_t(i)];
    if (hbody(i) >= 0 || u.empty())
      counted(j) = me == 0;
    else
      counted(j) = u.front() == me;
  }
  Kokkos::deep_copy(N.counted, counted);
  plan->planSlots(model, elems, owner, connGlobal, localOf, users, newIndex);
  return plan;
}

// 5. The element slots (theory.md §6.4). A node held by several ranks would otherwise get the
// ranks' partial sums of its elements' forces, added in rank order: a sum whose order depends on
// the decomposition. Its elements put their contributions into slots instead, which travel to
// every rank holding the node and are added there one by one in the order of the elements — the
// order in which the elements' kernels add them to an unshared node — so every copy, on any
// number of ranks, gets the same bits.
void MpiNodeExchange::planSlots(Model& model, const std::vector<std::pair<int, int>>& elems,
                                const std::vector<int>& owner,
                                const std::vector<Kokkos::View<int**, Layout, HostSpace>>& conn,
                                const std::vector<int>& localOf,
                                const std::vector<std::vector<int>>& users,
                                const std::vector<int>& newIndex) {
  const Comm& comm = Comm::world();
  const int me = comm.rank(), P = comm.size();
  std::vector<std::vector<int>> slotSend(static_cast<size_t>(P));  // rows sent to each rank
  slotRecvCount_.assign(size_t(P), 0);
  auto isSlotNode = [&](int i) { return users[size_t(i)].size() > 1; };
  // Slot nodes this rank holds, and their sources in element order.
  std::vector<int> slotIndex(users.size(), -1);
  std::vector<std::vector<std::pair<int, int>>> sources;  // (rank, row): rank me = a local row
  std::vector<Kokkos::View<int**, Layout, HostSpace>> blockSlot(model.elements.size());
  int rows = 0;
  for (size_t k = 0; k < elems.size(); ++k) {
    const auto [b, e] = elems[k];
    const int o = owner[k];
    const auto& c = conn[size_t(b)];
    for (int a = 0; a < int(c.extent(1)); ++a) {
      const int i = c(e, a);
      if (!isSlotNode(i)) continue;
      const auto& u = users[size_t(i)];
      const bool held = std::binary_search(u.begin(), u.end(), me);
      if (o != me && !held) continue;
      if (slotIndex[size_t(i)] < 0)
        slotIndex[size_t(i)] = int(sources.size()), sources.emplace_back();
      auto& src = sources[size_t(slotIndex[size_t(i)])];
      if (o == me) {
        auto& bs = blockSlot[size_t(b)];
        if (bs.extent(0) == 0) {
          bs = Kokkos::View<int**, Layout, HostSpace>(
              "slot", size_t(model.elements[size_t(b)].numElements()), c.extent(1));
          Kokkos::deep_copy(bs, -1);
        }
        bs(localOf[k], a) = rows;
        src.emplace_back(me, rows);
        for (int r : u)
          if (r != me) slotSend[size_t(r)].push_back(rows);
        ++rows;
      } else {
        src.emplace_back(o, slotRecvCount_[size_t(o)]++);
      }
    }
  }
  // A slot node of both solid and shell elements: its slots are added in block order, while on
  // one rank the solid and shell solvers add their forces in the order the solvers run, which
  // may differ, so there the sums agree across rank counts to round-off only. Said once.
  long long mixed = 0;
  {
    std::vector<unsigned char> kind(users.size(), 0);  // bit 0: a solid element, bit 1: a shell
    for (size_t k = 0; k < elems.size(); ++k) {
      const auto [b, e] = elems[k];
      const unsigned char bit = model.elements[size_t(b)].type == ElementType::Shell4 ? 2 : 1;
      const auto& c = conn[size_t(b)];
      for (int a = 0; a < int(c.extent(1)); ++a) kind[size_t(c(e, a))] |= bit;
    }
    for (size_t i = 0; i < users.size(); ++i) mixed += slotIndex[i] >= 0 && kind[i] == 3;
  }
  mixed = comm.sumAll(mixed);
  if (mixed > 0 && me == 0)
    std::cout << "note: " << mixed << " node copies are shared by solid and shell elements and by "
              << "several ranks: their element forces are added in block order here and solver by "
              << "solver on one rank, so these results agree with other rank counts to round-off, "
              << "not to the bit (docs/theory.md §6.4)" << std::endl;
  for (size_t b = 0; b < model.elements.size(); ++b) {
    auto& E = model.elements[b];
    if (blockSlot[b].extent(0) == 0) {
      E.slot = Int2DView();
      continue;
    }
    E.slot = Int2DView(E.name + ".slot", blockSlot[b].extent(0), blockSlot[b].extent(1));
    Kokkos::deep_copy(E.slot, blockSlot[b]);
  }
  model.nodes.slots = Kokkos::View<Real* [6], Layout, MemSpace>("nodes.slots", size_t(rows));
  std::vector<int> recvStart(size_t(P) + 1, 0);
  for (int r = 0; r < P; ++r)
    recvStart[size_t(r) + 1] = recvStart[size_t(r)] + slotRecvCount_[size_t(r)];
  // Every slot node, and its sources in element order: a row of slots (>= 0) or -1 - its
  // position in the received rows.
  std::vector<int> slotNode(sources.size(), -1), slotOffset(1, 0), slotSource;
  for (size_t i = 0; i < users.size(); ++i) {
    if (slotIndex[i] < 0) continue;
    slotNode[size_t(slotIndex[i])] = newIndex[i];
  }
  for (const auto& src : sources) {
    for (const auto& [r, row] : src)
      slotSource.push_back(r == me ? row : -1 - (recvStart[size_t(r)] + row));
    slotOffset.push_back(int(slotSource.size()));
  }
  // The plan on the device: the rows sent, rank after rank, and the slot nodes' sources.
  std::vector<int> sendRows;
  slotSendStart_.assign(1, 0);
  for (int r = 0; r < P; ++r) {
    sendRows.insert(sendRows.end(), slotSend[size_t(r)].begin(), slotSend[size_t(r)].end());
    slotSendStart_.push_back(int(sendRows.size()));
  }
  auto toDevice = [](const std::string& label, const std::vector<int>& v) {
    IntView d(label, v.size());
    auto h = Kokkos::create_mirror_view(d);
    for (size_t k = 0; k < v.size(); ++k) h(k) = v[k];
    Kokkos::deep_copy(d, h);
    return d;
  };
  slotSendRows_ = toDevice("nodes.slot_send", sendRows);
  slotNodes_ = toDevice("nodes.slot_node", slotNode);
  slotOffsets_ = toDevice("nodes.slot_offset", slotOffset);
  slotSources_ = toDevice("nodes.slot_source", slotSource);
  slotOut_ = ScalarView("nodes.slot_out", 6 * sendRows.size());
  slotIn_ = ScalarView("nodes.slot_in", 6 * size_t(recvStart[size_t(P)]));
  slotOutHost_ = Kokkos::create_mirror_view(slotOut_);
  slotInHost_ = Kokkos::create_mirror_view(slotIn_);
}

// theory.md §6.4: the slots of the nodes other ranks hold packed and sent to them, the slots
// received, and every slot node's sources added in element order into its force and moment. The
// packing and the sums are kernels; MPI works on host mirrors of the buffers (the same memory
// where the execution space is the host's).
void MpiNodeExchange::assembleSlots(Model& model) {
  const Comm& comm = Comm::world();
  const int P = comm.size();
  NodeData& N = model.nodes;
  if (slotNodes_.extent(0) == 0 && N.slots.extent(0) == 0) return;
  auto slots = N.slots;
  auto rows = slotSendRows_;
  auto out = slotOut_;
  Kokkos::parallel_for(
      "shrike::node_slots_pack", RangePolicy(0, int(rows.extent(0))), KOKKOS_LAMBDA(int k) {
        for (int c = 0; c < 6; ++c) out(6 * k + c) = slots(rows(k), c);
      });
  Kokkos::deep_copy(slotOutHost_, slotOut_);
  std::vector<int> start(size_t(P) + 1, 0);
  for (int r = 0; r < P; ++r)
    start[size_t(r) + 1] = start[size_t(r)] + 6 * slotRecvCount_[size_t(r)];
  std::vector<MPI_Request> req;
  MPI_Comm mpi = *static_cast<MPI_Comm*>(comm.raw());
  for (int r = 0; r < P; ++r) {
    if (slotRecvCount_[size_t(r)] > 0) {
      req.emplace_back();
      MPI_Irecv(slotInHost_.data() + start[size_t(r)], 6 * slotRecvCount_[size_t(r)], MPI_DOUBLE, r,
                72, mpi, &req.back());
    }
    const int n = slotSendStart_[size_t(r) + 1] - slotSendStart_[size_t(r)];
    if (n == 0) continue;
    req.emplace_back();
    MPI_Isend(slotOutHost_.data() + 6 * slotSendStart_[size_t(r)], 6 * n, MPI_DOUBLE, r, 72, mpi,
              &req.back());
  }
  if (!req.empty()) MPI_Waitall(int(req.size()), req.data(), MPI_STATUSES_IGNORE);
  Kokkos::deep_copy(slotIn_, slotInHost_);
  auto in = slotIn_;
  auto node = slotNodes_;
  auto offset = slotOffsets_;
  auto source = slotSources_;
  auto f = N.f;
  auto mt = N.mt;
  Kokkos::parallel_for(
      "shrike::node_slots_add", RangePolicy(0, int(node.extent(0))), KOKKOS_LAMBDA(int s) {
        double sum[6] = {0, 0, 0, 0, 0, 0};
        for (int q = offset(s); q < offset(s + 1); ++q) {
          const int src = source(q);
          for (int c = 0; c < 6; ++c) sum[c] += src >= 0 ? slots(src, c) : in(6 * (-1 - src) + c);
        }
        // The elements added nothing to a slot node: its element part is this sum.
        const int i = node(s);
        for (int d = 0; d < 3; ++d) f(i, d) += sum[d], mt(i, d) += sum[3 + d];
      });
}

}  // namespace shrike

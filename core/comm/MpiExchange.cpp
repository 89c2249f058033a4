#include "core/comm/MpiExchange.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <type_traits>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/io/Checkpoint.hpp"

namespace shrike {

Spec MpiExchange::spec() {
  Spec s("Decomposition of the particles over MPI ranks (Zoltan2 RCB) and its re-balancing.");
  s.real("Imbalance Threshold", 1.10, "",
         "re-partition when the largest rank's work exceeds the mean by this factor")
      .min(1.0);
  s.integer("Check Interval", 5,
            "neighbour-list rebuilds between two imbalance checks (a check is one reduction; "
            "material flowing across a cut can add 1 % of imbalance per rebuild)")
      .min(1);
  s.integer("Force Rebalance Every", 0,
            "re-partition every N rebuilds whatever the imbalance (0: never; for tests)")
      .min(0);
  s.real("Zoltan2 Imbalance Tolerance", 1.02, "", "imbalance_tolerance handed to Zoltan2")
      .min(1.0);
  s.boolean("Log", true, "print a line for every re-partition (step, imbalance, moved)");
  return s;
}

ExchangeOptions MpiExchange::options(const Params& p) {
  ExchangeOptions o;
  o.imbalanceThreshold = p.real("Imbalance Threshold");
  o.checkInterval = p.integer("Check Interval");
  o.forceEvery = p.integer("Force Rebalance Every");
  o.tolerance = p.real("Zoltan2 Imbalance Tolerance");
  o.log = p.boolean("Log");
  return o;
}

namespace {

template <class V>
constexpr int componentsOf(const V& v) {
  if constexpr (V::rank == 1)
    return 1;
  else
    return int(v.extent(1));
}

// Packs the fields of `f`'s group for items idx into buf, field-major; returns doubles/item.
template <class ForFields>
int pack(ForFields&& forFields, const std::vector<int>& idx, std::vector<double>& buf) {
  int per = 0;
  forFields([&](auto& view) { per += componentsOf(view); });
  buf.resize(idx.size() * size_t(per));
  size_t o = 0;
  forFields([&](auto& view) {
    auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), view);
    const int nc = componentsOf(view);
    for (int c = 0; c < nc; ++c)
      for (int i : idx) {
        if constexpr (std::decay_t<decltype(view)>::rank == 1)
          buf[o++] = double(h(i));
        else
          buf[o++] = double(h(i, c));
      }
  });
  return per;
}

// Unpacks n items from buf into rows first..first+n-1.
template <class ForFields>
void unpack(ForFields&& forFields, const std::vector<double>& buf, int first, int n) {
  size_t o = 0;
  forFields([&](auto& view) {
    using V = std::decay_t<decltype(view)>;
    using T = typename V::non_const_value_type;
    auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), view);
    const int nc = componentsOf(view);
    for (int c = 0; c < nc; ++c)
      for (int k = 0; k < n; ++k) {
        if constexpr (V::rank == 1)
          h(first + k) = T(buf[o++]);
        else
          h(first + k, c) = T(buf[o++]);
      }
    Kokkos::deep_copy(view, h);
  });
}

// All-to-all of doubles: sendCounts items of `per` doubles to each rank.
std::vector<double> exchange(const std::vector<double>& send, const std::vector<int>& sendCounts,
                             std::vector<int>& recvCounts, int per) {
  const int size = int(sendCounts.size());
  recvCounts.assign(size_t(size), 0);
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<int> sc(static_cast<size_t>(size)), rc(static_cast<size_t>(size)), sd(static_cast<size_t>(size)), rd(static_cast<size_t>(size));
  int st = 0, rt = 0;
  for (int r = 0; r < size; ++r) {
    sc[size_t(r)] = sendCounts[size_t(r)] * per, sd[size_t(r)] = st, st += sc[size_t(r)];
    rc[size_t(r)] = recvCounts[size_t(r)] * per, rd[size_t(r)] = rt, rt += rc[size_t(r)];
  }
  std::vector<double> recv(static_cast<size_t>(rt));
  MPI_Alltoallv(send.data(), sc.data(), sd.data(), MPI_DOUBLE, recv.data(), rc.data(), rd.data(),
                MPI_DOUBLE, MPI_COMM_WORLD);
  return recv;
}

// Field-major buffers are per destination; reorder a field-major pack of all items into
// per-destination blocks: we simply pack each destination's list separately.
std::vector<double> packByDest(ParticleSet& P, FieldGroup g, const std::vector<int>& idx,
                               const std::vector<int>& counts, int& per) {
  std::vector<double> all, part;
  size_t start = 0;
  per = 0;
  for (int c : counts) {
    std::vector<int> sub(idx.begin() + long(start), idx.begin() + long(start + size_t(c)));
    per = pack([&](auto&& f) { P.forEachFieldOf(g, f); }, sub, part);
    all.insert(all.end(), part.begin(), part.end());
    start += size_t(c);
  }
  if (counts.empty() || per == 0) {
    std::vector<int> none;
    per = pack([&](auto&& f) { P.forEachFieldOf(g, f); }, none, part);
  }
  return all;
}

// Unpacks per-source blocks (each field-major) into consecutive rows from `first`.
void unpackBySource(ParticleSet& P, FieldGroup g, const std::vector<double>& buf,
                    const std::vector<int>& counts, int per, int first) {
  size_t o = 0;
  int row = first;
  for (int c : counts) {
    std::vector<double> part(buf.begin() + long(o), buf.begin() + long(o + size_t(c) * size_t(per)));
    unpack([&](auto&& f) { P.forEachFieldOf(g, f); }, part, row, c);
    o += size_t(c) * size_t(per);
    row += c;
  }
}

}  // namespace

void MpiExchange::send(Model& model, const std::vector<int>& dest) {
  auto& P = model.particles;
  const int size = Comm::world().size(), me = Comm::world().rank();
  P.numGhost = 0;
  std::vector<int> counts(size_t(size), 0), idx, keep;
  for (int r = 0; r < size; ++r)
    for (int i = 0; i < P.numOwned; ++i)
      if (dest[size_t(i)] == r && r != me) idx.push_back(i), counts[size_t(r)]++;
  for (int i = 0; i < P.numOwned; ++i)
    if (dest[size_t(i)] == me) keep.push_back(i);
  int per = 0;
  const std::vector<double> out = packByDest(P, FieldGroup::All, idx, counts, per);
  std::vector<int> recvCounts;
  const std::vector<double> in = exchange(out, counts, recvCounts, per);
  // Compact the particles that stay, then append the arrivals.
  if (keep.size() != size_t(P.numOwned)) {
    IntView perm("migrate.perm", P.numOwned);
    auto hp = Kokkos::create_mirror_view(perm);
    for (int i = 0; i < P.numOwned; ++i) hp(i) = i < int(keep.size()) ? keep[size_t(i)] : 0;
    Kokkos::deep_copy(perm, hp);
    P.permuteOwned(perm);
  }
  const int arrivals = std::accumulate(recvCounts.begin(), recvCounts.end(), 0);
  P.numOwned = int(keep.size());
  if (P.numOwned + arrivals > P.capacity())
    P.resize(std::max(P.numOwned + arrivals, int(1.2 * (P.numOwned + arrivals)) + 16));
  unpackBySource(P, FieldGroup::All, in, recvCounts, per, P.numOwned);
  P.numOwned += arrivals;
}

double MpiExchange::imbalance(const Model& model) const {
  const auto& P = model.particles;
  auto nb = P.neighbours;
  double work = 0;
  Kokkos::parallel_reduce(
      "shrike::exchange_work", RangePolicy(0, P.numOwned),
      KOKKOS_LAMBDA(int i, double& w) { w += 1.0 + nb(i); }, work);
  const Comm& comm = Comm::world();
  const double mx = comm.maxAll(work), total = comm.sumAll(work);
  const double mean = total / comm.size();
  return mean > 0 ? mx / mean : 1.0;
}

void MpiExchange::updateRegions(const Model& model) {
  const auto& P = model.particles;
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  Box mine;
  for (int i = 0; i < P.numOwned; ++i) {
    const double x[3] = {hx(i, 0), hx(i, 1), hx(i, 2)};
    mine.add(x);
  }
  const int size = Comm::world().size();
  std::vector<double> all(size_t(size) * 6);
  double b[6] = {mine.lo[0], mine.lo[1], mine.lo[2], mine.hi[0], mine.hi[1], mine.hi[2]};
  MPI_Allgather(b, 6, MPI_DOUBLE, all.data(), 6, MPI_DOUBLE, MPI_COMM_WORLD);
  std::vector<Box> boxes(static_cast<size_t>(size));
  for (int r = 0; r < size; ++r)
    for (int d = 0; d < 3; ++d)
      boxes[size_t(r)].lo[size_t(d)] = all[size_t(r) * 6 + size_t(d)],
      boxes[size_t(r)].hi[size_t(d)] = all[size_t(r) * 6 + 3 + size_t(d)];
  regions_.build(boxes);
  boxes_ = all;
}

void MpiExchange::saveState(StateWriter& w) const {
  w.values("regions", boxes_);
  w.values("rebuilds", {double(rebuilds_)});
}

void MpiExchange::loadState(const StateReader& r) {
  const std::vector<double> boxes = r.values("regions");
  const int size = Comm::world().size();
  if (boxes.size() != size_t(size) * 6) r.fail("exchange: malformed regions");
  std::vector<Box> b(static_cast<size_t>(size));
  for (int k = 0; k < size; ++k)
    for (int d = 0; d < 3; ++d)
      b[size_t(k)].lo[size_t(d)] = boxes[size_t(k) * 6 + size_t(d)],
      b[size_t(k)].hi[size_t(d)] = boxes[size_t(k) * 6 + 3 + size_t(d)];
  regions_.build(b);
  boxes_ = boxes;
  rebuilds_ = int(r.values("rebuilds").at(0));
}

void MpiExchange::rebalance(Model& model) {
  auto& P = model.particles;
  P.numGhost = 0;
  const double before = imbalance(model);
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  auto hg = Kokkos::create_mirror_view_and_copy(HostSpace(), P.gid);
  auto hn = Kokkos::create_mirror_view_and_copy(HostSpace(), P.neighbours);
  std::vector<double> xyz(size_t(P.numOwned) * 3), w(static_cast<size_t>(P.numOwned));
  std::vector<long long> gids(static_cast<size_t>(P.numOwned));
  for (int i = 0; i < P.numOwned; ++i) {
    for (int d = 0; d < 3; ++d) xyz[size_t(i) * 3 + size_t(d)] = hx(i, d);
    w[size_t(i)] = 1.0 + hn(i);
    gids[size_t(i)] = hg(i);
  }
  const std::vector<int> parts = rcbPartition(xyz, w, gids, opt_.tolerance);
  long long moved = 0;
  for (int i = 0; i < P.numOwned; ++i) moved += parts[size_t(i)] != Comm::world().rank();
  moved = Comm::world().sumAll(moved);
  send(model, parts);
  updateRegions(model);
  const double after = imbalance(model);
  log_.push_back({model.t.step, before, after, moved});
  if (opt_.log && Comm::world().root())
    std::printf("rebalance at step %lld: imbalance %.3f -> %.3f, %lld particles moved\n",
                model.t.step, before, after, moved);
}

void MpiExchange::distribute(Model& model) {
  auto& P = model.particles;
  const Comm& comm = Comm::world();
  // Every rank built every particle: keep the r-th contiguous share, then partition by RCB.
  const long long n = P.numOwned;
  const long long lo = n * comm.rank() / comm.size(), hi = n * (comm.rank() + 1) / comm.size();
  std::vector<int> dest(static_cast<size_t>(n));
  for (long long i = 0; i < n; ++i) dest[size_t(i)] = i >= lo && i < hi ? comm.rank() : -1;
  std::vector<int> keep;
  for (long long i = lo; i < hi; ++i) keep.push_back(int(i));
  IntView perm("distribute.perm", P.numOwned);
  auto hp = Kokkos::create_mirror_view(perm);
  for (int i = 0; i < int(keep.size()); ++i) hp(i) = keep[size_t(i)];
  Kokkos::deep_copy(perm, hp);
  P.permuteOwned(perm);
  P.numOwned = int(keep.size());
  const bool log = opt_.log;
  opt_.log = false;
  rebalance(model);
  opt_.log = log;
  // The views still hold every particle of the model: give back what this rank's share and its
  // ghosts (allocated on demand later) do not need.
  const int used = P.numOwned + P.numGhost;
  if (P.capacity() > used + used / 4 + 64) P.resize(used + used / 5 + 64);
}

void MpiExchange::migrate(Model& model) {
  ++rebuilds_;
  const bool forced = opt_.forceEvery > 0 && rebuilds_ % opt_.forceEvery == 0;
  const bool check = rebuilds_ % opt_.checkInterval == 0;
  if (forced || (check && imbalance(model) > opt_.imbalanceThreshold)) {
    rebalance(model);
    return;
  }
  auto& P = model.particles;
  P.numGhost = 0;
  if (!regions_.valid()) updateRegions(model);
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  std::vector<int> dest(static_cast<size_t>(P.numOwned));
  for (int i = 0; i < P.numOwned; ++i) {
    const double x[3] = {hx(i, 0), hx(i, 1), hx(i, 2)};
    dest[size_t(i)] = regions_.owner(x);
  }
  send(model, dest);
}

void MpiExchange::buildHalo(Model& model, double range) {
  auto& P = model.particles;
  const Comm& comm = Comm::world();
  const int size = comm.size(), me = comm.rank();
  P.numGhost = 0;
  range_ = range;
  // Each rank's owned bounding box, grown by the interaction range: a particle of another rank
  // inside it may interact with one of ours.
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  Box mine;
  for (int i = 0; i < P.numOwned; ++i) {
    const double x[3] = {hx(i, 0), hx(i, 1), hx(i, 2)};
    mine.add(x);
  }
  std::vector<double> all(size_t(size) * 6);
  double b[6] = {mine.lo[0] - range, mine.lo[1] - range, mine.lo[2] - range,
                 mine.hi[0] + range, mine.hi[1] + range, mine.hi[2] + range};
  MPI_Allgather(b, 6, MPI_DOUBLE, all.data(), 6, MPI_DOUBLE, MPI_COMM_WORLD);
  sendIdx_.clear();
  sendCounts_.assign(size_t(size), 0);
  for (int r = 0; r < size; ++r) {
    if (r == me) continue;
    const double* B = &all[size_t(r) * 6];
    for (int i = 0; i < P.numOwned; ++i) {
      bool inside = true;
      for (int d = 0; d < 3; ++d) inside = inside && hx(i, d) >= B[d] && hx(i, d) <= B[3 + d];
      if (inside) sendIdx_.push_back(i), sendCounts_[size_t(r)]++;
    }
  }
  int per = 0;
  const std::vector<double> out = packByDest(P, FieldGroup::All, sendIdx_, sendCounts_, per);
  const std::vector<double> in = exchange(out, sendCounts_, recvCounts_, per);
  const int ghosts = std::accumulate(recvCounts_.begin(), recvCounts_.end(), 0);
  if (P.numOwned + ghosts > P.capacity())
    P.resize(std::max(P.numOwned + ghosts, int(1.2 * (P.numOwned + ghosts)) + 16));
  unpackBySource(P, FieldGroup::All, in, recvCounts_, per, P.numOwned);
  P.numGhost = ghosts;
}

void MpiExchange::refresh(FieldGroup group, Model& model) {
  auto& P = model.particles;
  int per = 0;
  const std::vector<double> out = packByDest(P, group, sendIdx_, sendCounts_, per);
  std::vector<int> recv;
  const std::vector<double> in = exchange(out, sendCounts_, recv, per);
  if (recv != recvCounts_) throw std::logic_error("halo refresh: receive counts changed");
  unpackBySource(P, group, in, recvCounts_, per, P.numOwned);
}

int MpiExchange::numGhostsSent() const { return int(sendIdx_.size()); }

std::vector<std::vector<int>> MpiExchange::haloSendLists() const {
  std::vector<std::vector<int>> lists;
  size_t o = 0;
  for (int c : sendCounts_) {
    lists.emplace_back(sendIdx_.begin() + long(o), sendIdx_.begin() + long(o + size_t(c)));
    o += size_t(c);
  }
  return lists;
}

}  // namespace shrike

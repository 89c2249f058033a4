#include "core/comm/MpiExchange.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/Comm.hpp"
#include "core/comm/MpiWorld.hpp"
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
  s.real("Zoltan2 Imbalance Tolerance", 1.02, "", "imbalance_tolerance handed to Zoltan2").min(1.0);
  s.string("Balance By", "Work",
           "'Work': the imbalance is max/mean of the ranks' neighbour work and the partition "
           "equalises it (deterministic: runs repeat bitwise); 'Time': the imbalance is "
           "max/mean of the ranks' measured compute time since the last check, and the "
           "partition gives each rank work in proportion to its measured speed (cores of "
           "unequal speed, work the neighbour counts miss; the partition, and so the round-off, "
           "then differs from run to run)")
      .oneOf({"Work", "Time"});
  s.boolean("Log", true, "print a line for every re-partition (step, imbalance, moved)");
  s.boolean("Reproducible", true,
            "sum every particle's pair terms in an order fixed by the particles' global ids "
            "(theory.md §6.4), so that a run gives the same bits on any number of ranks; false: "
            "in the order of the particles in memory (the neighbour-search sort), which depends "
            "on the decomposition. The time history's global sums are exact (the same bits) "
            "either way");
  return s;
}

ExchangeOptions MpiExchange::options(const Params& p) {
  ExchangeOptions o;
  o.imbalanceThreshold = p.real("Imbalance Threshold");
  o.checkInterval = p.integer("Check Interval");
  o.forceEvery = p.integer("Force Rebalance Every");
  o.tolerance = p.real("Zoltan2 Imbalance Tolerance");
  o.byTime = p.string("Balance By") == "Time";
  o.log = p.boolean("Log");
  return o;
}

namespace {

// The doubles one item of group g takes in a transfer buffer.
int perItem(ParticleSet& P, FieldGroup g) {
  int per = 0;
  P.forEachFieldOf(g, [&](auto& view) { per += componentsOf(view); });
  return per;
}

// Packs field f of the items idx(0..n-1) into buf at `offset` of each item's record of `per`
// doubles. A function template, not the body of forEachFieldOf's generic lambda: CUDA takes no
// device lambda inside a generic lambda.
template <class V>
void packField(const V& f, const IntView& idx, int n, const ScalarView& buf, int per, int o) {
  const int nc = componentsOf(f);
  Kokkos::parallel_for(
      "shrike::halo_pack", RangePolicy(0, n), KOKKOS_LAMBDA(int j) {
        const int i = idx(j);
        for (int c = 0; c < nc; ++c) buf(size_t(j) * per + o + c) = double(component(f, i, c));
      });
}

// Unpacks field f of n items of buf (packField's layout) into rows first .. first + n - 1.
template <class V>
void unpackField(const V& f, const ScalarView& buf, int first, int n, int per, int o) {
  using T = typename V::non_const_value_type;
  const int nc = componentsOf(f);
  Kokkos::parallel_for(
      "shrike::halo_unpack", RangePolicy(0, n), KOKKOS_LAMBDA(int j) {
        for (int c = 0; c < nc; ++c) component(f, first + j, c) = T(buf(size_t(j) * per + o + c));
      });
}

// Packs group g's fields of the items idx(0..n-1) into buf, item-major (item j's record of `per`
// doubles from j * per, g's fields from `offset` within it, in forEachFieldOf's order): items
// grouped by destination give one contiguous block per destination. One kernel per field;
// returns the offset after g's fields.
int packGroup(ParticleSet& P, FieldGroup g, const IntView& idx, int n, const ScalarView& buf,
              int per, int offset = 0) {
  P.forEachFieldOf(g, [&](auto& view) {
    packField(view, idx, n, buf, per, offset);
    offset += componentsOf(view);
  });
  return offset;
}

// Unpacks n items of buf (packGroup's layout) into rows first .. first + n - 1.
int unpackGroup(ParticleSet& P, FieldGroup g, const ScalarView& buf, int first, int n, int per,
                int offset = 0) {
  P.forEachFieldOf(g, [&](auto& view) {
    unpackField(view, buf, first, n, per, offset);
    offset += componentsOf(view);
  });
  return offset;
}

int total(const std::vector<int>& counts) {
  return std::accumulate(counts.begin(), counts.end(), 0);
}

// The number of items each rank sends to this one, from the numbers this one sends to each.
std::vector<int> receiveCounts(const std::vector<int>& sendCounts) {
  std::vector<int> recv(sendCounts.size(), 0);
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recv.data(), 1, MPI_INT, mpiWorld());
  return recv;
}

// Point-to-point exchange of per-rank blocks (ranks with nothing to send or receive exchange no
// message): sendCounts[r] items of `per` doubles to rank r, recvCounts[r] from it, in rank order.
void exchangeBlocks(const ScalarView& sendBuf, const std::vector<int>& sendCounts,
                    const ScalarView& recvBuf, const std::vector<int>& recvCounts, int per) {
  // MPI counts are ints: a block of more doubles (a migration of tens of millions of particles
  // from one rank to another) would need to be split.
  for (const auto* counts : {&sendCounts, &recvCounts})
    for (int c : *counts)
      if (double(c) * per > double(std::numeric_limits<int>::max()))
        throw std::runtime_error("particle exchange: a message of " + std::to_string(c) +
                                 " particles exceeds MPI's count limit; use more ranks");
  // The used parts of the buffers (kept larger between exchanges) where MPI reads and writes.
  const auto used = [&](const ScalarView& v, const std::vector<int>& counts) {
    return Kokkos::subview(v, std::make_pair(size_t(0), size_t(total(counts)) * size_t(per)));
  };
  const auto send = used(sendBuf, sendCounts), recv = used(recvBuf, recvCounts);
  auto hs = Kokkos::create_mirror_view(HostSpace(), send);
  auto hr = Kokkos::create_mirror_view(HostSpace(), recv);
  Kokkos::deep_copy(hs, send);  // a no-op where the views live on the host
  std::vector<MPI_Request> requests;
  // One message per rank with a non-empty block, receives posted first.
  auto post = [&](const std::vector<int>& counts, double* data, bool receive) {
    size_t o = 0;
    for (int r = 0; r < int(counts.size()); ++r) {
      const int n = counts[size_t(r)] * per;
      if (n == 0) continue;
      requests.emplace_back();
      if (receive)
        MPI_Irecv(data + o, n, MPI_DOUBLE, r, 7, mpiWorld(), &requests.back());
      else
        MPI_Isend(data + o, n, MPI_DOUBLE, r, 7, mpiWorld(), &requests.back());
      o += size_t(n);
    }
  };
  post(recvCounts, hr.data(), true);
  post(sendCounts, hs.data(), false);
  MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  Kokkos::deep_copy(recv, hr);
}

IntView deviceIndices(const std::vector<int>& idx, const char* label) {
  IntView v(Kokkos::view_alloc(std::string(label), Kokkos::WithoutInitializing), idx.size());
  auto h = Kokkos::create_mirror_view(v);
  for (size_t k = 0; k < idx.size(); ++k) h(k) = idx[k];
  Kokkos::deep_copy(v, h);
  return v;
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
  const std::vector<int> recvCounts = receiveCounts(counts);
  const int per = perItem(P, FieldGroup::All), arrivals = total(recvCounts);
  // Buffers of this migration only: the first distribution moves much of the model, and the
  // halo's kept buffers should not keep that size.
  const ScalarView out(Kokkos::view_alloc("migrate.send", Kokkos::WithoutInitializing),
                       idx.size() * size_t(per));
  const ScalarView in(Kokkos::view_alloc("migrate.recv", Kokkos::WithoutInitializing),
                      size_t(arrivals) * size_t(per));
  packGroup(P, FieldGroup::All, deviceIndices(idx, "migrate.idx"), int(idx.size()), out, per);
  exchangeBlocks(out, counts, in, recvCounts, per);
  // Compact the particles that stay, then append the arrivals.
  if (keep.size() != size_t(P.numOwned)) {
    std::vector<int> perm = keep;
    perm.resize(size_t(P.numOwned), 0);  // rows past the kept ones are overwritten or unused
    P.permuteOwned(deviceIndices(perm, "migrate.perm"));
  }
  P.numOwned = int(keep.size());
  if (P.numOwned + arrivals > P.capacity())
    P.resize(std::max(P.numOwned + arrivals, int(1.2 * (P.numOwned + arrivals)) + 16));
  unpackGroup(P, FieldGroup::All, in, P.numOwned, arrivals, per);
  P.numOwned += arrivals;
}

namespace {
double ownedWork(const ParticleSet& P) {
  auto nb = P.neighbours;
  double work = 0;
  Kokkos::parallel_reduce(
      "shrike::exchange_work", RangePolicy(0, P.numOwned),
      KOKKOS_LAMBDA(int i, double& w) { w += 1.0 + nb(i); }, work);
  return work;
}
}  // namespace

double MpiExchange::imbalance(const Model& model, const std::vector<double>& speeds) const {
  const Comm& comm = Comm::world();
  double load = ownedWork(model.particles);
  if (!speeds.empty()) load /= speeds[size_t(comm.rank())];
  const double mx = comm.maxAll(load), mean = comm.sumAll(load) / comm.size();
  return mean > 0 ? mx / mean : 1.0;
}

std::vector<double> MpiExchange::speeds(const Model& model) {
  const double seconds = computeSeconds_ - windowStart_;
  windowStart_ = computeSeconds_;
  // The work the window's time was spent on: the mean of its ends (material flowing across a
  // cut changes a rank's work during the window).
  const double now = ownedWork(model.particles);
  const double work = windowWork_ > 0 ? 0.5 * (now + windowWork_) : now;
  windowWork_ = now;
  std::vector<double> s =
      Comm::world().allGather(std::vector<double>{seconds > 0 ? work / seconds : 0.0});
  for (double v : s)
    if (!(v > 0)) return {};
  return s;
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
  MPI_Allgather(b, 6, MPI_DOUBLE, all.data(), 6, MPI_DOUBLE, mpiWorld());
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

void MpiExchange::rebalance(Model& model, const std::vector<double>& speeds) {
  auto& P = model.particles;
  P.numGhost = 0;
  const double before = imbalance(model, speeds);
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
  // theory.md §6: each rank's share of the work in proportion to its speed (equal without).
  const std::vector<int> parts = rcbPartition(xyz, w, gids, opt_.tolerance, speeds);
  long long moved = 0;
  for (int i = 0; i < P.numOwned; ++i) moved += parts[size_t(i)] != Comm::world().rank();
  moved = Comm::world().sumAll(moved);
  send(model, parts);
  updateRegions(model);
  const double after = imbalance(model, speeds);
  log_.push_back({model.t.step, before, after, moved});
  if (opt_.log && Comm::world().root())
    std::printf("rebalance at step %lld: %simbalance %.3f -> %.3f, %lld particles moved\n",
                model.t.step, speeds.empty() ? "" : "time ", before, after, moved);
}

void MpiExchange::distribute(Model& model) {
  auto& P = model.particles;
  const Comm& comm = Comm::world();
  // Every rank built every particle: keep the r-th contiguous share, then partition by RCB.
  const long long n = P.numOwned;
  const long long lo = n * comm.rank() / comm.size(), hi = n * (comm.rank() + 1) / comm.size();
  std::vector<int> perm(size_t(n), 0);  // the share first; the rows after it are dropped
  for (long long i = lo; i < hi; ++i) perm[size_t(i - lo)] = int(i);
  P.permuteOwned(deviceIndices(perm, "distribute.perm"));
  P.numOwned = int(hi - lo);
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
  if (forced || check) {
    // Balance By = Time: the time imbalance of the window since the last check (after a
    // re-partition the window starts anew), and the speeds that re-partition by.
    const std::vector<double> s = opt_.byTime ? speeds(model) : std::vector<double>();
    if (forced || imbalance(model, s) > opt_.imbalanceThreshold) {
      rebalance(model, s);
      windowWork_ = ownedWork(model.particles);  // the next window starts with the new share
      return;
    }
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
  MPI_Allgather(b, 6, MPI_DOUBLE, all.data(), 6, MPI_DOUBLE, mpiWorld());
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
  recvCounts_ = receiveCounts(sendCounts_);
  sendIdxView_ = deviceIndices(sendIdx_, "halo.idx");
  const int ghosts = total(recvCounts_);
  if (P.numOwned + ghosts > P.capacity())
    P.resize(std::max(P.numOwned + ghosts, int(1.2 * (P.numOwned + ghosts)) + 16));
  P.numGhost = ghosts;
  transfer({FieldGroup::All}, P);
}

void MpiExchange::refresh(const std::vector<FieldGroup>& groups, Model& model) {
  transfer(groups, model.particles);
}

// The halo plan applied to field groups: the owners' values into their ghosts' rows, every
// group in one record per ghost and one message per neighbouring rank.
void MpiExchange::transfer(const std::vector<FieldGroup>& groups, ParticleSet& P) {
  int per = 0;
  for (FieldGroup g : groups) per += perItem(P, g);
  const int ghosts = total(recvCounts_), sent = int(sendIdx_.size());
  if (P.numGhost < ghosts) throw std::logic_error("halo refresh: ghost rows missing");
  reserveBuffers(size_t(sent) * size_t(per), size_t(ghosts) * size_t(per));
  int o = 0;
  for (FieldGroup g : groups) o = packGroup(P, g, sendIdxView_, sent, sendBuf_, per, o);
  exchangeBlocks(sendBuf_, sendCounts_, recvBuf_, recvCounts_, per);
  o = 0;
  for (FieldGroup g : groups) o = unpackGroup(P, g, recvBuf_, P.numOwned, ghosts, per, o);
}

void MpiExchange::reserveBuffers(size_t send, size_t recv) {
  if (sendBuf_.extent(0) < send)
    sendBuf_ = ScalarView(Kokkos::view_alloc("exchange.send", Kokkos::WithoutInitializing),
                          send + send / 4);
  if (recvBuf_.extent(0) < recv)
    recvBuf_ = ScalarView(Kokkos::view_alloc("exchange.recv", Kokkos::WithoutInitializing),
                          recv + recv / 4);
}

int MpiExchange::numGhostsSent() const {
  return int(sendIdx_.size());
}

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

// The particle exchange on MPI ranks (theory.md §6), checked against brute force over the
// particles of every rank: migration and re-balancing conserve the particles (count, mass, global
// ids, part and set membership) and leave every particle inside its owner's region, a forced
// re-partition balances the work (also once the regions take over), the halo holds exactly the
// other ranks' particles inside the owned bounding box grown by the interaction range (so every
// interacting cross-rank pair is present, also between rebuilds), and ghosts carry their
// owners' current fields.
//
// At 1 rank there is no exchange (Simulation creates one only on more ranks): the conservation
// checks still hold through the scheduler's re-sorting of the owned particles at every rebuild,
// the halo is empty and so is its reference; the cross-rank expectations are skipped there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/Comm.hpp"
#include "core/Simulation.hpp"
#include "core/comm/MpiExchange.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;
using namespace shrike::verification;

namespace {

MpiExchange* mpiExchange(Simulation& sim) {
  return dynamic_cast<MpiExchange*>(sim.scheduler().exchange());
}

int partIndex(const Model& model, const std::string& name) {
  const auto& n = model.partNames;
  const auto it = std::find(n.begin(), n.end(), name);
  return it == n.end() ? -1 : int(it - n.begin());
}

bool bitwiseEqual(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// One particle as its owner holds it.
struct Item {
  long long gid = 0;
  int rank = 0;  // owner
  int part = 0;
  long long sets = 0;  // particle-set bits
  int status = 0;
  double x[3]{}, v[3]{}, vs[3]{}, h = 0, m = 0, rho = 0, p = 0, c = 0, S[6]{}, Binv[9]{};
};
constexpr int kDoubles = 3 + 3 + 3 + 1 + 1 + 1 + 1 + 1 + 6 + 9;
constexpr int kInts = 4;  // gid, part, sets, status

// Rows [first, first + n) of P, in row order.
std::vector<Item> rows(const ParticleSet& P, int first, int n) {
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), P.v);
  auto vs = Kokkos::create_mirror_view_and_copy(HostSpace(), P.vs);
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), P.h);
  auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
  auto rho = Kokkos::create_mirror_view_and_copy(HostSpace(), P.rho);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), P.p);
  auto c = Kokkos::create_mirror_view_and_copy(HostSpace(), P.c);
  auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), P.S);
  auto B = Kokkos::create_mirror_view_and_copy(HostSpace(), P.Binv);
  auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), P.gid);
  auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), P.part);
  auto sets = Kokkos::create_mirror_view_and_copy(HostSpace(), P.sets);
  auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), P.status);
  std::vector<Item> out(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const int i = first + k;
    Item& it = out[size_t(k)];
    it.gid = (long long)gid(i), it.rank = Comm::world().rank(), it.part = part(i);
    it.sets = (long long)sets(i), it.status = st(i);
    for (int d = 0; d < 3; ++d) it.x[d] = x(i, d), it.v[d] = v(i, d), it.vs[d] = vs(i, d);
    it.h = h(i), it.m = m(i), it.rho = rho(i), it.p = p(i), it.c = c(i);
    for (int d = 0; d < 6; ++d) it.S[d] = S(i, d);
    for (int d = 0; d < 9; ++d) it.Binv[d] = B(i, d);
  }
  return out;
}

void flatten(const std::vector<Item>& items, std::vector<double>& d, std::vector<long long>& l) {
  d.clear(), l.clear();
  for (const Item& it : items) {
    d.insert(d.end(), it.x, it.x + 3), d.insert(d.end(), it.v, it.v + 3);
    d.insert(d.end(), it.vs, it.vs + 3);
    d.push_back(it.h), d.push_back(it.m), d.push_back(it.rho), d.push_back(it.p);
    d.push_back(it.c);
    d.insert(d.end(), it.S, it.S + 6), d.insert(d.end(), it.Binv, it.Binv + 9);
    l.push_back(it.gid), l.push_back(it.part), l.push_back(it.sets), l.push_back(it.status);
  }
}

std::vector<Item> unflatten(const std::vector<double>& d, const std::vector<long long>& l,
                            const std::vector<long long>& counts) {
  std::vector<Item> out(l.size() / kInts);
  size_t k = 0;
  for (int r = 0; r < int(counts.size()); ++r)
    for (long long j = 0; j < counts[size_t(r)]; ++j, ++k) {
      Item& it = out[k];
      const double* a = &d[k * kDoubles];
      const long long* b = &l[k * kInts];
      std::copy(a, a + 3, it.x), std::copy(a + 3, a + 6, it.v), std::copy(a + 6, a + 9, it.vs);
      it.h = a[9], it.m = a[10], it.rho = a[11], it.p = a[12], it.c = a[13];
      std::copy(a + 14, a + 20, it.S), std::copy(a + 20, a + 29, it.Binv);
      it.gid = b[0], it.part = int(b[1]), it.sets = b[2], it.status = int(b[3]), it.rank = r;
    }
  return out;
}

// Every rank's owned particles, in rank order: on every rank (all = true) or on rank 0 only
// (Comm::gather; empty elsewhere).
std::vector<Item> gatherOwned(const Model& model, bool all) {
  const Comm& comm = Comm::world();
  const auto& P = model.particles;
  std::vector<double> d;
  std::vector<long long> l;
  flatten(rows(P, 0, P.numOwned), d, l);
  const std::vector<long long> n = {(long long)P.numOwned};
  if (all) return unflatten(comm.allGather(d), comm.allGather(l), comm.allGather(n));
  const auto counts = comm.gather(n);
  const auto dd = comm.gather(d);
  const auto ll = comm.gather(l);
  return unflatten(dd, ll, counts);
}

// ------------------------------------------------------------- migration, conservation ---

// The particles as the migration test tracks them, by global id (rank 0).
struct Census {
  std::string error;          // the first violation found, empty when none
  std::vector<int> owner;     // by gid
  std::vector<Item> byGid;    // sorted by gid
  double massInGidOrder = 0;  // sum of m in gid order: independent of the decomposition
};

Census census(const Model& model, long long expected) {
  Census c;
  std::vector<Item> items = gatherOwned(model, false);
  if (!Comm::world().root()) return c;
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.gid < b.gid; });
  std::ostringstream err;
  if ((long long)items.size() != expected)
    err << items.size() << " particles gathered, expected " << expected << "; ";
  for (size_t k = 0; k < items.size(); ++k) {
    if (k > 0 && items[k].gid == items[k - 1].gid) {
      err << "global id " << items[k].gid << " on ranks " << items[k - 1].rank << " and "
          << items[k].rank << "; ";
      break;
    }
    if (items[k].gid != (long long)k + 1) {
      err << "global ids are not 1..N: position " << k << " holds " << items[k].gid << "; ";
      break;
    }
  }
  c.error = err.str();
  c.owner.assign(size_t(expected) + 1, -1);
  for (const Item& it : items) {
    if (it.gid >= 1 && it.gid <= expected) c.owner[size_t(it.gid)] = it.rank;
    c.massInGidOrder += it.m;
  }
  c.byGid = std::move(items);
  return c;
}

}  // namespace

TEST(Parallel, MigrationConservesParticles) {
  const Comm& comm = Comm::world();
  const ScratchDirectory dir("parallel-migration");
  Simulation sim(inputFile("parallel_flight.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  MpiExchange* exchange = mpiExchange(sim);
  EXPECT_EQ(exchange != nullptr, comm.size() > 1) << "an exchange exactly when there are ranks";
  const int flyer = partIndex(model, "flyer"), target = partIndex(model, "target");
  // Particle sets: each part's own, and the generated lattice's node set "<part>_all".
  const int flyerBit = model.particleSetBit("flyer"), targetBit = model.particleSetBit("target");
  const int flyerAll = model.particleSetBit("flyer_all");
  const int targetAll = model.particleSetBit("target_all");
  ASSERT_TRUE(flyer >= 0 && target >= 0);
  ASSERT_TRUE(flyerBit >= 0 && targetBit >= 0 && flyerAll >= 0 && targetAll >= 0);
  const long long flyerMask = (1ll << flyerBit) | (1ll << flyerAll);
  const long long targetMask = (1ll << targetBit) | (1ll << targetAll);

  const long long n0 = comm.sumAll((long long)model.particles.numOwned);
  const double mass0 = sim.sums().mass;
  EXPECT_EQ(n0, 3400);
  const Census c0 = census(model, n0);
  EXPECT_EQ(c0.error, "") << "after setup";
  // The part A (flyer) particles: the first 1000 global ids, each with its part id and bit.
  long long flyers = 0, badMembership0 = 0;
  for (const Item& it : c0.byGid) {
    const bool isFlyer = it.gid <= 1000;
    flyers += isFlyer;
    badMembership0 +=
        it.part != (isFlyer ? flyer : target) || it.sets != (isFlyer ? flyerMask : targetMask);
  }
  if (comm.root()) {
    EXPECT_EQ(flyers, 1000);
  }
  EXPECT_EQ(badMembership0, 0);

  const int kSteps = 200;
  std::string firstError;
  long long rebuilds = 0, ownerChangesAtRebalance = 0, ownerChangesByRegion = 0;
  long long flyersChanged = 0, outsideAfterRebalance = 0, outsideAfterMigration = 0;
  double worstMassRel = 0;
  std::vector<int> prevOwner = c0.owner, everMoved(size_t(n0) + 1, 0);
  double flyerX0 = 0, flyerX1 = 0;
  for (const Item& it : c0.byGid)
    if (it.part == flyer) flyerX0 += it.x[0] / 1000;
  for (int s = 1; s <= kSteps; ++s) {
    const size_t rebalancesBefore = exchange ? exchange->rebalances().size() : 0;
    sim.scheduler().step(model);
    rebuilds += model.rebuild;
    const bool rebalanced = exchange && exchange->rebalances().size() > rebalancesBefore;
    // Just after a migration (or a re-partition) every owned particle lies in its own rank's
    // region: else the next migration would move it although it did not move.
    long long outside = 0;
    if (exchange) {
      const auto& P = model.particles;
      auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
      for (int i = 0; i < P.numOwned; ++i) {
        const double xi[3] = {hx(i, 0), hx(i, 1), hx(i, 2)};
        outside += exchange->regionOwner(xi) != comm.rank();
      }
    }
    outside = comm.sumAll(outside);
    (rebalanced ? outsideAfterRebalance : outsideAfterMigration) += outside;
    // Count and mass over ranks, as the time history reduces them.
    const long long n = comm.sumAll((long long)model.particles.numOwned);
    const GlobalSums sums = sim.sums();
    worstMassRel = std::max(worstMassRel, std::fabs(sums.mass - mass0) / mass0);
    // Every particle by global id on rank 0.
    const Census c = census(model, n0);
    if (!comm.root()) continue;
    std::ostringstream err;
    if (n != n0) err << "global particle count " << n << " != " << n0 << "; ";
    if (sums.particles != n0) err << "GlobalSums::particles " << sums.particles << "; ";
    err << c.error;
    if (!bitwiseEqual(c.massInGidOrder, c0.massInGidOrder))
      err << "total mass (summed in gid order) " << c.massInGidOrder << " != " << c0.massInGidOrder
          << "; ";
    if (c.byGid.size() == c0.byGid.size()) {
      long long massBad = 0, partBad = 0, setsBad = 0;
      for (size_t k = 0; k < c.byGid.size(); ++k) {
        const Item &a = c.byGid[k], &b = c0.byGid[k];
        massBad += !bitwiseEqual(a.m, b.m);
        partBad += a.part != b.part || a.part != (a.gid <= 1000 ? flyer : target);
        setsBad += a.sets != b.sets || a.sets != (a.gid <= 1000 ? flyerMask : targetMask);
      }
      if (massBad + partBad + setsBad > 0)
        err << massBad << " masses, " << partBad << " part ids, " << setsBad
            << " set masks differ from the initial ones; ";
    }
    if (firstError.empty() && !err.str().empty())
      firstError = "step " + std::to_string(s) + ": " + err.str();
    // Ownership changes since the previous step: by re-partition or by region migration.
    long long changed = 0;
    for (size_t g = 1; g < c.owner.size() && g < prevOwner.size(); ++g)
      if (c.owner[g] != prevOwner[g]) {
        ++changed;
        if (!everMoved[g] && g <= 1000) ++flyersChanged;
        everMoved[g] = 1;
      }
    (rebalanced ? ownerChangesAtRebalance : ownerChangesByRegion) += changed;
    prevOwner = c.owner;
    if (s == kSteps)
      for (const Item& it : c.byGid)
        if (it.part == flyer) flyerX1 += it.x[0] / 1000;
  }
  const size_t rebalances = exchange ? exchange->rebalances().size() : 0;
  long long movedByRebalance = 0;  // by the re-partitions during the steps
  if (exchange)
    for (const auto& r : exchange->rebalances()) movedByRebalance += r.step > 0 ? r.moved : 0;
  if (comm.root())
    std::printf(
        "[ Parallel ] %d ranks, %d steps, %lld rebuilds, %zu re-partitions (%lld "
        "particles moved by them); owner changes: %lld at re-partitions, %lld by region "
        "migration; %lld flyer particles changed rank; flyer mean x %.2f -> %.2f; max "
        "|mass(t) - mass(0)| / mass(0) = %.1e; owned particles outside their rank's "
        "region: %lld after re-partitions, %lld after migrations\n",
        comm.size(), kSteps, rebuilds, rebalances, movedByRebalance, ownerChangesAtRebalance,
        ownerChangesByRegion, flyersChanged, flyerX0, flyerX1, worstMassRel, outsideAfterRebalance,
        outsideAfterMigration);
  if (comm.root()) {
    EXPECT_EQ(firstError, "");
    EXPECT_GT(flyerX1 - flyerX0, 25.0) << "the flyer flew through the domain";
  }
  EXPECT_EQ(rebuilds, kSteps) << "a rebuild (migration) at every step";
  EXPECT_LE(worstMassRel, 1e-15);
  if (exchange) {
    // Forced every 2nd rebuild (+ the initial distribution): the re-partitions happened, and
    // they and the region migration between them really moved particles across the cut.
    EXPECT_GE(rebalances, size_t(kSteps / 2));
    EXPECT_GT(movedByRebalance, 0);
    EXPECT_EQ(outsideAfterRebalance, 0) << "the regions do not reproduce the partition";
    EXPECT_EQ(outsideAfterMigration, 0) << "migration left particles outside their regions";
    if (comm.root()) {
      EXPECT_EQ(ownerChangesAtRebalance, movedByRebalance)
          << "the particles a re-partition reports moved are those that changed rank";
      EXPECT_GT(ownerChangesAtRebalance, 0);
      EXPECT_GT(ownerChangesByRegion, 0);
      EXPECT_GT(flyersChanged, 500) << "most of the flyer crossed the cut";
    }
  }
}

// ------------------------------------------------------------------------------ balance ---

TEST(Parallel, BalanceAfterRebalance) {
  const Comm& comm = Comm::world();
  const ScratchDirectory dir("parallel-balance");
  Simulation sim(inputFile("parallel_balance.xml"), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  MpiExchange* exchange = mpiExchange(sim);
  const double threshold = model.input.sublist("Parallel").real("Imbalance Threshold");
  EXPECT_EQ(threshold, 1.10);
  if (!exchange) {
    // One rank: all the work is here, so max/mean is 1 by definition (degenerate but true).
    EXPECT_EQ(comm.size(), 1);
    MpiExchange standalone(MpiExchange::options(model.input.sublist("Parallel")));
    EXPECT_EQ(standalone.imbalance(model), 1.0);
    GTEST_SKIP() << "no exchange at 1 rank: nothing is re-partitioned";
  }
  // Forced every 25th rebuild, never by the threshold (Check Interval 10^6): the flyer drifts
  // across the fixed regions in between, so the partition goes out of balance, and every forced
  // re-partition must bring it back under the threshold.
  const int kSteps = 100;
  double worstAfterStep = 0, worstNextStep = 0, worstBefore = 0;
  int checked = 0;
  bool previousRebalanced = false;
  for (int s = 1; s <= kSteps; ++s) {
    const size_t before = exchange->rebalances().size();
    sim.scheduler().step(model);
    const bool rebalanced = exchange->rebalances().size() > before;
    if (rebalanced) {
      // Measured again after the step: with the neighbour counts of the new neighbour lists.
      worstAfterStep = std::max(worstAfterStep, exchange->imbalance(model));
      ++checked;
    } else if (previousRebalanced) {
      // And after the first migration by the new regions: the balance must survive it.
      worstNextStep = std::max(worstNextStep, exchange->imbalance(model));
    }
    previousRebalanced = rebalanced;
  }
  double worstAfter = 0;
  for (const auto& r : exchange->rebalances()) {
    worstAfter = std::max(worstAfter, r.after);
    if (r.step > 0) worstBefore = std::max(worstBefore, r.before);
  }
  if (comm.root()) {
    std::printf("[ Parallel ] %zu re-partitions over %d steps:", exchange->rebalances().size(),
                kSteps);
    for (const auto& r : exchange->rebalances())
      std::printf(" step %lld %.3f -> %.3f (%lld moved);", r.step, r.before, r.after, r.moved);
    std::printf(" worst after the step %.3f, after the next migration %.3f\n", worstAfterStep,
                worstNextStep);
  }
  EXPECT_GE(checked, 3);
  EXPECT_GT(worstBefore, threshold) << "the partition had drifted out of balance";
  EXPECT_LT(worstAfter, threshold);
  EXPECT_LT(worstAfterStep, threshold);
  EXPECT_LT(worstNextStep, threshold);
}

// Balance By = Time: the partition gives each rank work in proportion to its speed. The speeds
// are given here (1 and 3: rank 1 three times as fast), so the check is deterministic; the run
// afterwards re-partitions by the measured speeds and must conserve the particles as always.
TEST(Parallel, BalanceBySpeed) {
  const Comm& comm = Comm::world();
  if (comm.size() != 2) GTEST_SKIP() << "two ranks of different speeds";
  const ScratchDirectory dir("parallel-balance-time");
  const std::string file =
      editedInput(dir, "parallel_balance_time.xml", inputFile("parallel_balance.xml"),
                  {{"<Parameter name=\"Log\" type=\"bool\" value=\"false\"/>",
                    "<Parameter name=\"Log\" type=\"bool\" value=\"false\"/>"
                    "<Parameter name=\"Balance By\" type=\"string\" value=\"Time\"/>"}});
  Simulation sim(file, quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  MpiExchange* exchange = mpiExchange(sim);
  ASSERT_NE(exchange, nullptr);
  auto work = [&] {
    auto nb = Kokkos::create_mirror_view_and_copy(HostSpace(), model.particles.neighbours);
    double w = 0;
    for (int i = 0; i < model.particles.numOwned; ++i) w += 1.0 + nb(i);
    return w;
  };
  const std::vector<double> speeds = {1.0, 3.0};
  // Equal work: rank 0 needs three times as long as rank 1, max/mean = 1 / (2/3) = 1.5 (to the
  // lattice layer the equal split can be off by).
  const double shareBefore = work() / comm.sumAll(work());
  const double timeBefore = exchange->imbalance(model, speeds);
  exchange->rebalance(model, speeds);
  const double shareAfter = work() / comm.sumAll(work());
  const double timeAfter = exchange->imbalance(model, speeds);
  if (comm.root())
    std::printf(
        "[ Parallel ] speeds 1 : 3: rank 0's share of the work %.3f -> %.3f, time "
        "imbalance %.3f -> %.3f\n",
        shareBefore, shareAfter, timeBefore, timeAfter);
  if (comm.rank() == 0) {
    EXPECT_NEAR(shareBefore, 0.5, 0.03);
    EXPECT_NEAR(shareAfter, 0.25, 0.03) << "a quarter of the work for the slower rank";
  }
  EXPECT_NEAR(timeBefore, 1.5, 0.1);
  EXPECT_LT(timeAfter, 1.10);
  // Stepping with the measured speeds (forced re-partitions every 25th rebuild): nothing lost.
  const long long n0 = comm.sumAll((long long)model.particles.numOwned);
  const double m0 = sim.sums().mass;
  const size_t before = exchange->rebalances().size();
  for (int s = 1; s <= 60; ++s) {
    sim.scheduler().step(model);
    ASSERT_EQ(census(model, n0).error, "") << "step " << s;
    ASSERT_NEAR(sim.sums().mass, m0, 1e-12 * m0) << "step " << s;
  }
  EXPECT_GE(exchange->rebalances().size(), before + 2);
  // The components' reductions are timed (and taken out of the compute time balanced).
  const double r0 = model.reductionSeconds();
  std::vector<double> one = {1.0};
  model.sumAll(one);
  EXPECT_EQ(one[0], 2.0);
  EXPECT_GT(model.reductionSeconds(), r0);
}

// -------------------------------------------------------------------------------- halo ---

namespace {

struct HaloCheck {
  long long ghosts = 0, sent = 0, duplicates = 0, ownedAsGhost = 0;
  long long missing = 0, extra = 0;             // against the bounding-box reference
  long long withinRange = 0, rangeMissing = 0;  // other ranks' particles within `range`
  long long pairs = 0, pairsMissing = 0;        // cross-rank pairs inside the kernel support
  void reduce() {
    const Comm& c = Comm::world();
    for (long long* v : {&ghosts, &sent, &duplicates, &ownedAsGhost, &missing, &extra, &withinRange,
                         &rangeMissing, &pairs, &pairsMissing})
      *v = c.sumAll(*v);
  }
};

// This rank's halo against every rank's owned particles. With range >= 0 (just after a
// rebuild, with the range the plan was built for): the ghosts must be exactly the other ranks'
// particles inside the owned bounding box grown by `range`, and hold every one within `range`
// of an owned particle. Always: every other rank's particle within the kernel support
// 2 max(h_i, h_k) of an owned particle i (a pair that interacts now) must be a ghost.
HaloCheck checkHalo(const Model& model, const MpiExchange* exchange, double range) {
  const Comm& comm = Comm::world();
  const auto& P = model.particles;
  const std::vector<Item> all = gatherOwned(model, true);
  const std::vector<Item> owned = rows(P, 0, P.numOwned), ghosts = rows(P, P.numOwned, P.numGhost);
  HaloCheck hc;
  hc.ghosts = P.numGhost;
  hc.sent = exchange ? exchange->numGhostsSent() : 0;
  std::unordered_set<long long> ghostIds, ownedIds;
  for (const Item& o : owned) ownedIds.insert(o.gid);
  for (const Item& g : ghosts) {
    hc.duplicates += !ghostIds.insert(g.gid).second;
    hc.ownedAsGhost += ownedIds.count(g.gid) > 0;
  }
  // The owned bounding box, and the largest h anywhere (for a cheap pre-filter of the pairs).
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, hmax = 0;
  for (const Item& o : owned)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], o.x[d]), hi[d] = std::max(hi[d], o.x[d]);
  for (const Item& it : all) hmax = std::max(hmax, it.h);
  const double reach = std::max(2 * hmax, range);
  std::unordered_set<long long> reference;
  for (const Item& k : all) {
    if (k.rank == comm.rank()) continue;
    if (range >= 0) {
      bool inside = true;  // the same arithmetic as the plan: lo - range <= x <= hi + range
      for (int d = 0; d < 3; ++d)
        inside = inside && k.x[d] >= lo[d] - range && k.x[d] <= hi[d] + range;
      if (inside) reference.insert(k.gid);
    }
    bool near = true;
    for (int d = 0; d < 3; ++d) near = near && k.x[d] >= lo[d] - reach && k.x[d] <= hi[d] + reach;
    if (!near) continue;
    bool inRange = false, interacts = false;
    for (const Item& i : owned) {
      const double dx = i.x[0] - k.x[0], dy = i.x[1] - k.x[1], dz = i.x[2] - k.x[2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double support = 2 * std::max(i.h, k.h);
      interacts = interacts || r2 < support * support;
      inRange = inRange || (range >= 0 && r2 < range * range);
      if (interacts && (inRange || range < 0)) break;
    }
    const bool isGhost = ghostIds.count(k.gid) > 0;
    hc.pairs += interacts, hc.pairsMissing += interacts && !isGhost;
    hc.withinRange += inRange, hc.rangeMissing += inRange && !isGhost;
  }
  if (range >= 0) {
    for (long long g : reference) hc.missing += ghostIds.count(g) == 0;
    for (long long g : ghostIds) hc.extra += reference.count(g) == 0;
  }
  hc.reduce();
  return hc;
}

}  // namespace

namespace {

struct HaloRun {
  long long states = 0, rebuilt = 0, worstMismatch = 0, firstBadStep = -1;
  HaloCheck total;
};

// Steps `input`, checking the halo after setup (a rebuild: the state at t = 0) and every step.
HaloRun haloRun(const std::string& input, int steps) {
  const Comm& comm = Comm::world();
  const ScratchDirectory dir("parallel-halo");
  Simulation sim(inputFile(input), quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const MpiExchange* exchange = mpiExchange(sim);
  HaloRun run;
  for (int s = 0; s <= steps; ++s) {
    if (s > 0) sim.scheduler().step(model);
    const bool rebuilt = s == 0 || model.rebuild;
    const double range = rebuilt ? (exchange ? exchange->haloRange() : 0.0) : -1.0;
    const HaloCheck hc = checkHalo(model, exchange, range);
    ++run.states, run.rebuilt += rebuilt;
    const long long bad = hc.duplicates + hc.ownedAsGhost + hc.missing + hc.extra +
                          hc.rangeMissing + hc.pairsMissing + (hc.sent != hc.ghosts);
    if (bad > 0 && run.firstBadStep < 0) {
      run.firstBadStep = s;
      if (comm.root())
        std::printf(
            "[ Parallel ] %s, halo at step %d: %lld ghosts (%lld sent), %lld duplicates, "
            "%lld owned also as ghosts, %lld missing and %lld extra against the "
            "bounding-box reference, %lld/%lld within the range and %lld/%lld "
            "interacting pairs missing\n",
            input.c_str(), s, hc.ghosts, hc.sent, hc.duplicates, hc.ownedAsGhost, hc.missing,
            hc.extra, hc.rangeMissing, hc.withinRange, hc.pairsMissing, hc.pairs);
    }
    run.worstMismatch = std::max(run.worstMismatch, bad);
    run.total.ghosts += hc.ghosts, run.total.pairs += hc.pairs;
    run.total.withinRange += hc.withinRange;
  }
  if (comm.root())
    std::printf(
        "[ Parallel ] %s: halo checked at %lld states (%lld just after a rebuild): %lld "
        "ghosts, %lld cross-rank particles within the range, %lld interacting\n",
        input.c_str(), run.states, run.rebuilt, run.total.ghosts, run.total.withinRange,
        run.total.pairs);
  return run;
}

}  // namespace

TEST(Parallel, HaloEqualsBruteForce) {
  const bool ranks = Comm::world().size() > 1;
  // The fast flyer: a rebuild at every step, the partition and the halo change all the time.
  const HaloRun flight = haloRun("parallel_flight.xml", 60);
  EXPECT_EQ(flight.worstMismatch, 0) << "flight: first at step " << flight.firstBadStep;
  EXPECT_EQ(flight.rebuilt, flight.states);
  // The same flyer straddling the cut: off-lattice distances across it, so that the halo's
  // width is checked to the particle (over the resting lattice alone, any width in [2, 3) mm
  // gives the same ghosts).
  const HaloRun straddle = haloRun("parallel_balance.xml", 60);
  EXPECT_EQ(straddle.worstMismatch, 0) << "straddle: first at step " << straddle.firstBadStep;
  // Colliding blocks: few rebuilds, so between them the plan of the last rebuild, refreshed,
  // must still hold every pair that interacts as the particles move and the interface closes.
  const HaloRun collision = haloRun("collision.xml", 60);
  EXPECT_EQ(collision.worstMismatch, 0) << "collision: first at step " << collision.firstBadStep;
  EXPECT_GT(collision.states - collision.rebuilt, 30) << "steps between rebuilds";
  for (const HaloRun* r : {&flight, &straddle, &collision}) {
    if (ranks) {
      EXPECT_GT(r->total.ghosts, 0);
      EXPECT_GT(r->total.pairs, 0) << "particles interact across ranks";
    } else {
      EXPECT_EQ(r->total.ghosts, 0) << "one rank, no symmetry planes: no ghosts";
    }
  }
}

// ------------------------------------------------------------------------ ghost fields ---

namespace {

// Steps `file`, comparing every ghost's fields with its owner's after every step. B^{-1} is
// compared where the solver reads it on ghosts (`withCorrection`: the renormalized form).
void checkGhostFields(const std::string& file, bool withCorrection) {
  const Comm& comm = Comm::world();
  const ScratchDirectory dir("parallel-ghosts");
  Simulation sim(file, quietRun(dir));
  sim.setup();
  Model& model = sim.model();
  const char* names[] = {"x", "v", "vs", "h", "rho", "p", "c", "S", "status", "Binv"};
  const int kFields = withCorrection ? 10 : 9;
  const int kSteps = 60;
  long long bad[10] = {}, ghostsSeen = 0, missingOwner = 0, rebuilds = 0, refreshOnly = 0;
  long long changedRho = 0, changedP = 0;
  std::unordered_map<long long, Item> previous;  // ghosts of the previous step, by gid
  for (int s = 1; s <= kSteps; ++s) {
    sim.scheduler().step(model);
    const auto& P = model.particles;
    const std::vector<Item> all = gatherOwned(model, true);
    std::unordered_map<long long, const Item*> byGid;
    for (const Item& it : all) byGid[it.gid] = &it;
    const std::vector<Item> ghosts = rows(P, P.numOwned, P.numGhost);
    ghostsSeen += (long long)ghosts.size();
    (model.rebuild ? rebuilds : refreshOnly) += 1;
    std::unordered_map<long long, Item> now;
    for (const Item& g : ghosts) {
      const auto it = byGid.find(g.gid);
      if (it == byGid.end()) {
        ++missingOwner;
        continue;
      }
      const Item& o = *it->second;
      bool diff[10] = {};
      for (int d = 0; d < 3; ++d) {
        diff[0] |= g.x[d] != o.x[d];
        diff[1] |= g.v[d] != o.v[d];
        diff[2] |= g.vs[d] != o.vs[d];
      }
      diff[3] = g.h != o.h, diff[4] = g.rho != o.rho, diff[5] = g.p != o.p, diff[6] = g.c != o.c;
      for (int d = 0; d < 6; ++d) diff[7] |= g.S[d] != o.S[d];
      diff[8] = g.status != o.status;
      for (int d = 0; d < 9; ++d) diff[9] |= g.Binv[d] != o.Binv[d];
      for (int f = 0; f < kFields; ++f) bad[f] += diff[f];
      const auto prev = previous.find(g.gid);
      if (prev != previous.end()) {
        changedRho += prev->second.rho != g.rho;
        changedP += prev->second.p != g.p;
      }
      now[g.gid] = g;
    }
    previous = std::move(now);
  }
  ghostsSeen = comm.sumAll(ghostsSeen), missingOwner = comm.sumAll(missingOwner);
  changedRho = comm.sumAll(changedRho), changedP = comm.sumAll(changedP);
  for (long long& b : bad) b = comm.sumAll(b);
  if (comm.root()) {
    std::printf(
        "[ Parallel ] %d steps (%lld with a rebuild, %lld refresh only), %lld ghost "
        "states compared (rho changed %lld times, p %lld times between steps); "
        "differing from the owner:",
        kSteps, rebuilds, refreshOnly, ghostsSeen, changedRho, changedP);
    for (int f = 0; f < kFields; ++f) std::printf(" %s %lld", names[f], bad[f]);
    std::printf("\n");
  }
  EXPECT_EQ(missingOwner, 0) << "ghosts of particles no rank owns";
  for (int f = 0; f < kFields; ++f) EXPECT_EQ(bad[f], 0) << "ghost field " << names[f];
  if (comm.size() > 1) {
    EXPECT_GT(ghostsSeen, 0);
    EXPECT_GT(rebuilds, 0);
    EXPECT_GT(refreshOnly, 0);
    EXPECT_GT(changedRho, 0) << "the compared fields change, so a stale ghost would show";
    EXPECT_GT(changedP, 0);
  } else {
    EXPECT_EQ(ghostsSeen, 0) << "one rank, no symmetry planes: no ghosts";
  }
}

}  // namespace

TEST(Parallel, GhostFieldsRefreshed) {
  // Two blocks colliding: density and pressure change at every step near the interface, where
  // the RCB cut runs, and the neighbours are rebuilt only now and then, so most steps see the
  // ghosts through the field-group refreshes alone. The standard form reads no partner's
  // B^{-1}; the renormalized form does, and then the ghosts' must be their owners'.
  checkGhostFields(inputFile("collision.xml"), false);
  const ScratchDirectory dir("parallel-ghosts-renormalized");
  checkGhostFields(editedInput(dir, "collision_renormalized.xml", inputFile("collision.xml"),
                               {{"<ParameterList name=\"Time\">",
                                 "<ParameterList name=\"SPH\"><Parameter name=\"Form\" "
                                 "type=\"string\" value=\"Renormalized\"/></ParameterList>"
                                 "<ParameterList name=\"Time\">"}}),
                   true);
}

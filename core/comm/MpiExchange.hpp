// The particle exchange on MPI ranks (theory.md §6): Zoltan2 RCB decomposition and dynamic
// re-balancing, migration of owned particles to the rank owning their region, and the halo
// plan that keeps ghost copies of the particles other ranks interact with. The plan is built
// once per rebuild and applied to named field groups between phases.
#pragma once

#include <string>
#include <vector>

#include "core/Parameters.hpp"
#include "core/Scheduler.hpp"
#include "core/comm/Rcb.hpp"

namespace shrike {

struct ExchangeOptions {
  double imbalanceThreshold = 1.10;  // re-partition when max/mean work exceeds this
  int checkInterval = 5;             // rebuilds between imbalance checks
  int forceEvery = 0;                // re-partition every N rebuilds regardless (tests); 0: off
  double tolerance = 1.02;           // Zoltan2's imbalance tolerance
  bool byTime = false;               // balance measured compute time instead of neighbour work
  bool log = true;
};

struct RebalanceRecord {
  long long step;
  double before, after;
  long long moved;
};

class MpiExchange : public ParticleExchange {
 public:
  explicit MpiExchange(ExchangeOptions o) : opt_(o) {}
  static Spec spec();  // the "Parallel" input section
  static ExchangeOptions options(const Params& p);

  // Every rank holds every particle after the parts are built: keep a share, partition by RCB.
  void distribute(Model& model);
  void migrate(Model& model) override;
  void buildHalo(Model& model, double range) override;
  void refresh(const std::vector<FieldGroup>& groups, Model& model) override;
  void sendTo(Model& model, const std::vector<int>& dest) override { send(model, dest); }
  void noteComputeSeconds(double s) override { computeSeconds_ = s; }
  void saveState(StateWriter& w) const override;
  void loadState(const StateReader& r) override;

  // Re-partitions now (Zoltan2 RCB, weighted by work) and migrates. With `speeds` (work per
  // second of each rank; empty: all equal) each rank's share of the work is proportional to
  // its speed. Collective.
  void rebalance(Model& model, const std::vector<double>& speeds = {});
  // max/mean over ranks of the owned particles' work (neighbours + 1), each rank's divided by
  // its speed where `speeds` are given (then: of the ranks' times for that work). Collective.
  double imbalance(const Model& model, const std::vector<double>& speeds = {}) const;
  // Balance By = Time: every rank's speed, its work (neighbours + 1) per compute second since
  // the last check (so imbalance(model, speeds) is max/mean of those seconds), and starts the
  // next window; empty when a rank measured no time. Collective.
  std::vector<double> speeds(const Model& model);
  const std::vector<RebalanceRecord>& rebalances() const { return log_; }
  int numGhostsSent() const;
  // The interaction range the current halo plan was built for (tests).
  double haloRange() const { return range_; }
  // The rank whose region holds x: where migration sends a particle at x (tests).
  int regionOwner(const double* x) const { return regions_.owner(x); }
  // The owned indices sent to each rank by the current halo plan (tests).
  std::vector<std::vector<int>> haloSendLists() const;

 private:
  void send(Model& model, const std::vector<int>& dest);  // moves owned particles to dest ranks
  void updateRegions(const Model& model);
  void transfer(const std::vector<FieldGroup>& groups, ParticleSet& P);  // the halo plan
  void reserveBuffers(size_t sendDoubles, size_t recvDoubles);

  ExchangeOptions opt_;
  RegionTree regions_;
  std::vector<double> boxes_;  // the parts' boxes the regions were built from (6 per rank)
  int rebuilds_ = 0;
  double computeSeconds_ = 0, windowStart_ = 0;  // compute time told, and at the last check
  double windowWork_ = 0;                        // this rank's work at the last check
  double range_ = 0;                             // of the current halo plan
  std::vector<RebalanceRecord> log_;
  // Halo plan: owned indices to send, grouped by destination rank; receive counts by source.
  std::vector<int> sendIdx_, sendCounts_, recvCounts_;
  IntView sendIdxView_;           // sendIdx_ where the kernels run
  ScalarView sendBuf_, recvBuf_;  // transfer buffers, kept between exchanges
};

}  // namespace shrike

// Values combined over the ranks between two stages of a component's work (theory.md §8): the
// component declares this rank's part, core combines it on every rank at once, and the
// component's next stage reads the result. Components never start a collective themselves
// (core/Component.hpp); the scheduler, which runs every rank through the same stages, does, one
// combination for everything a stage declared.
#pragma once

#include <vector>

#include "core/ExactSum.hpp"

namespace shrike {

class Collective {
 public:
  // This rank's part, declared by a stage; after the combination, the result on every rank.
  // Exact sums, element-wise: the same bits on any number of ranks (theory.md §6.4).
  void sum(std::vector<ExactSum> v) { sums_ = std::move(v), hasSums_ = true; }
  // The largest over the ranks, element-wise (exact as well).
  void max(std::vector<double> v) { maxima_ = std::move(v), hasMaxima_ = true; }
  // Every rank's records one after another in rank order; a stage may declare several lists
  // (records(0), records(1), ... in the order declared).
  void gather(std::vector<double> v) {
    if (!hasRecords_) records_.clear();  // the last stage's results
    records_.push_back(std::move(v)), hasRecords_ = true;
  }

  const std::vector<ExactSum>& sums() const { return sums_; }
  const std::vector<double>& maxima() const { return maxima_; }
  const std::vector<double>& records(size_t list = 0) const { return records_.at(list); }
  // True when the stage declared something to combine.
  bool declared() const { return hasSums_ || hasMaxima_ || hasRecords_; }

  // core only (the scheduler, through Model::combine): the collectives the declarations ask
  // for, in place. The results stay readable until the next stage declares anew.
  void combine();

 private:
  std::vector<ExactSum> sums_;
  std::vector<double> maxima_;
  std::vector<std::vector<double>> records_;
  bool hasSums_ = false, hasMaxima_ = false, hasRecords_ = false;
};

}  // namespace shrike

#include "core/Collective.hpp"

#include "core/Comm.hpp"

namespace shrike {

void Collective::combine() {
  const Comm& comm = Comm::world();
  if (hasSums_) comm.sumAll(sums_);
  if (hasMaxima_) comm.maxAll(maxima_);
  if (hasRecords_ && comm.size() > 1) {
    // One gather for every list: each rank sends its lists' lengths, then the lists.
    const size_t k = records_.size();
    std::vector<double> mine;
    for (const auto& r : records_) mine.push_back(double(r.size()));
    for (const auto& r : records_) mine.insert(mine.end(), r.begin(), r.end());
    const std::vector<double> all = comm.allGather(mine);
    for (auto& r : records_) r.clear();
    for (size_t at = 0; at < all.size();) {
      size_t data = at + k;
      for (size_t j = 0; j < k; ++j) {
        const size_t n = size_t(all[at + j]);
        records_[j].insert(records_[j].end(), all.begin() + long(data),
                           all.begin() + long(data + n));
        data += n;
      }
      at = data;
    }
  }
  // The next stage declares anew.
  hasSums_ = hasMaxima_ = hasRecords_ = false;
}

}  // namespace shrike

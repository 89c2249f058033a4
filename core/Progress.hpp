// The progress line on rank 0: step, time, dt, % done, throughput and ETA, a few times a minute.
#pragma once

#include <chrono>
#include <string>

namespace shrike {

class Progress {
 public:
  Progress(double endTime, double intervalSeconds);
  // Prints when the interval has passed (or `force`); returns the line printed, "" otherwise.
  std::string update(long long step, double time, double dt, long long itemsPerStep,
                     bool force = false);
  double elapsed() const;
  static std::string formatDuration(double seconds);

 private:
  double endTime_, interval_;
  std::chrono::steady_clock::time_point start_, last_;
  long long startStep_ = -1;
  double startTime_ = 0;
};

}  // namespace shrike

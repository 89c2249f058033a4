// Wall-clock timers: the scheduler's per-phase timers and the model's reductions.
#pragma once

#include <chrono>
#include <string>

namespace shrike {

struct Timer {
  std::string name;
  double seconds = 0;
  long long calls = 0;
};

// Adds the wall time of its scope to a Timer.
class ScopedTimer {
 public:
  explicit ScopedTimer(Timer& t) : t_(t), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    t_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    t_.calls++;
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  Timer& t_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace shrike

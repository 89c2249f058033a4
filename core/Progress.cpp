#include "core/Progress.hpp"

#include <cmath>
#include <cstdio>

namespace shrike {

Progress::Progress(double endTime, double intervalSeconds)
    : endTime_(endTime), interval_(intervalSeconds) {
  start_ = last_ = std::chrono::steady_clock::now();
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::formatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--:--";
  long long t = (long long)std::llround(s);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

std::string Progress::update(long long step, double time, double dt, long long items, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (startStep_ < 0) startStep_ = step, startTime_ = time;
  if (!force && std::chrono::duration<double>(now - last_).count() < interval_) return "";
  last_ = now;
  const double wall = elapsed();
  const double steps = double(step - startStep_);
  const double rate = wall > 0 ? steps * double(items) / wall : 0;
  const double frac = endTime_ > 0 ? std::min(1.0, time / endTime_) : 1.0;
  const double simRate = wall > 0 ? (time - startTime_) / wall : 0;
  const double eta = simRate > 0 ? (endTime_ - time) / simRate : NAN;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "step %8lld  t = %.4e (%5.1f%%)  dt = %.3e  %.3g item-steps/s  elapsed %s  ETA %s",
                step, time, 100 * frac, dt, rate, formatDuration(wall).c_str(),
                formatDuration(eta).c_str());
  return buf;
}

}  // namespace shrike

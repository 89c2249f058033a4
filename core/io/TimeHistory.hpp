// The time history: one CSV row of global quantities per history interval, written by rank 0
// and flushed at every row, so a run that stops keeps its history.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "core/Model.hpp"

namespace shrike {

class TimeHistory {
 public:
  // Columns: time, dt, step, the energies, the momentum, then `extra` names.
  TimeHistory(const std::string& file, const std::vector<std::string>& extra, bool append);
  ~TimeHistory();
  TimeHistory(const TimeHistory&) = delete;
  TimeHistory& operator=(const TimeHistory&) = delete;
  void write(const TimeState& t, const GlobalSums& s);
  const std::string& file() const { return file_; }
  static std::vector<std::string> baseColumns();
  // A restart: drops the rows of `file` after step `step` (of the interrupted run), so that the
  // continued run appends where the checkpoint was taken. RunError when the file is unreadable
  // or its header has other columns; nothing happens when the file does not exist.
  static void truncateAfter(const std::string& file, long long step,
                            const std::vector<std::string>& extra);

 private:
  std::string file_;
  std::FILE* f_ = nullptr;
  size_t numExtra_ = 0;
};

}  // namespace shrike

// What a simulation writes as it runs (internal to core/Simulation*.cpp): the results, the
// history, the progress line, and when the next frame, row and checkpoint are due.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/Progress.hpp"
#include "core/Simulation.hpp"
#include "core/io/Results.hpp"
#include "core/io/TimeHistory.hpp"

namespace shrike {

struct Simulation::Outputs {
  std::unique_ptr<Results> results;
  std::unique_ptr<TimeHistory> history;
  std::unique_ptr<Progress> progress;
  std::vector<std::string> globalNames;
  double interval = 0, historyInterval = 0, nextFrame = 0, nextHistory = 0;
  std::string writeError;  // the first failed write (a fault then writes nothing more)
  bool faulted = false;    // a non-finite global sum stopped the run (not checked again)
  long long lastFrameStep = -1, lastHistoryStep = -1;
  double lastFrameTime = -1e300;
  // Checkpoints.
  int checkpointSteps = 0, keep = 2;
  double checkpointWall = 0, wallLimit = 0;  // s
};

}  // namespace shrike

// A run: read and validate the input, build the model from its parts, march in time with the
// scheduler, write results, history and progress.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "core/InputSections.hpp"
#include "core/Model.hpp"
#include "core/Scheduler.hpp"

namespace shrike {

class StopSignals;

struct RunOptions {
  bool checkOnly = false;       // validate input and mesh, build the model, do not step
  std::string outputDirectory;  // overrides Output/Directory when not empty
  bool quiet = false;           // no progress lines
  std::string restartFile;      // continue from this checkpoint (shrike --restart FILE)
};

// The exit code of a run stopped by a signal (SIGTERM, SIGINT, SIGUSR1, SIGUSR2) or before its
// wall time limit after its last checkpoint (EX_TEMPFAIL: the run can be continued with
// --restart).
constexpr int kExitInterrupted = 75;

class Simulation {
 public:
  Simulation(const std::string& inputFile, RunOptions options = {});
  ~Simulation();
  // Builds the model (mesh, parts, conditions) and opens the outputs.
  void setup();
  // Marches to the end time. Returns the number of steps taken.
  long long run();

  Model& model() { return model_; }
  Scheduler& scheduler() { return scheduler_; }
  GlobalSums sums() const;  // over all ranks
  const std::string& outputPrefix() const { return prefix_; }
  std::string resultsFile() const;
  std::string historyFile() const;
  // True when run() stopped at a signal or before the wall time limit (after writing a
  // checkpoint and the last frame).
  bool interrupted() const { return interrupted_; }
  // Writes a checkpoint of the current state now (collective); returns its path.
  std::string writeCheckpoint();
  // The directory the checkpoints go to.
  std::string checkpointDirectory() const;

 private:
  void output(bool force);
  void restore(const std::string& file);  // the state of a checkpoint, after the model is built
  std::string onFault();                  // last frame and history row; what was written
  std::string writeFaultCheckpoint();     // the checkpoint writer's hook (issue 8)
  struct Outputs;                         // core/SimulationOutputs.hpp
  bool interrupted_ = false;
  RunOptions options_;
  std::chrono::steady_clock::time_point started_;  // the wall time limit counts from here
  std::unique_ptr<StopSignals> signals_;           // from setup() on
  Model model_;
  Scheduler scheduler_;
  std::unique_ptr<Outputs> out_;
  std::string prefix_;
};

}  // namespace shrike

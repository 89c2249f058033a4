// A run: read and validate the input, build the model from its parts, march in time with the
// scheduler, write results, history and progress.
#pragma once

#include <memory>
#include <string>

#include "core/Model.hpp"
#include "core/Scheduler.hpp"

namespace shrike {

// The Spec of the whole input file: core's sections plus every registered "Section".
Spec inputSpec();

// Reads `file` on rank 0, broadcasts it, parses and validates it on every rank.
Params readInput(const std::string& file);

// Registers a top-level input section (e.g. "SPH") that a module reads.
bool registerSection(const std::string& name, const std::string& doc,
                     std::function<Spec()> spec);

struct RunOptions {
  bool checkOnly = false;        // validate input and mesh, build the model, do not step
  std::string outputDirectory;   // overrides Output/Directory when not empty
  bool quiet = false;            // no progress lines
};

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

 private:
  void output(bool force);
  std::string onFault();               // last frame and history row; what was written
  std::string writeFaultCheckpoint();  // the checkpoint writer's hook (issue 8)
  struct Outputs;
  RunOptions options_;
  Model model_;
  Scheduler scheduler_;
  std::unique_ptr<Outputs> out_;
  std::string prefix_;
};

}  // namespace shrike

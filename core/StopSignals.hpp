// The signals that stop a run cleanly (SIGTERM, SIGINT, SIGUSR1, SIGUSR2: what batch systems
// and launchers send; README "Signals"): their handlers for the lifetime of a simulation, and
// the first one received, which the time loop reads once per step.
#pragma once

#include <string>

namespace shrike {

class StopSignals {
 public:
  // Installs the handlers (when `on`; the previous ones are restored after), installed when a
  // simulation is set up: a signal during the set-up stops the run after its first step.
  explicit StopSignals(bool on);
  // A run told to stop (a signal, the wall time limit) keeps ignoring the signals to its end:
  // one more (a batch system or a user repeating it) while MPI_Finalize runs would otherwise
  // end the rank by the default action, with 143 instead of 75.
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  // The run is stopping (for a signal or the wall time limit).
  void stopping() { stopping_ = true; }
  // The first stop signal received since the handlers were installed, 0 for none.
  static int received();
  // "SIGTERM", ..., or "signal N".
  static std::string name(int sig);

 private:
  struct Saved;
  bool on_, stopping_ = false;
  Saved* old_ = nullptr;  // the previous handlers
};

}  // namespace shrike

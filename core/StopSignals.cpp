#include "core/StopSignals.hpp"

#include <csignal>
#include <iterator>

namespace shrike {

namespace {
// Set by the signal handler only (to the first signal of a run: a second one, also one that
// arrives while the checkpoint is written, changes nothing); the time loop reads it once per
// step.
volatile std::sig_atomic_t gSignal = 0;
extern "C" void onSignal(int sig) {
  if (gSignal == 0) gSignal = sig;
}

// The signals that stop a run cleanly: what batch systems and launchers send. Open MPI's
// mpirun forwards SIGUSR1 and SIGUSR2 to the ranks; on SIGTERM or SIGINT it sends the ranks
// SIGCONT, then SIGTERM and SIGKILL, each after odls_base_sigkill_timeout seconds (README,
// "Signals"). Slurm's srun sends SIGTERM to every rank, its --signal option SIGUSR1 or another
// signal ahead of the time limit.
constexpr int kStopSignals[] = {SIGTERM, SIGINT, SIGUSR1, SIGUSR2};

std::string signalNameOf(int sig) {
  switch (sig) {
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    case SIGUSR1:
      return "SIGUSR1";
    case SIGUSR2:
      return "SIGUSR2";
    default:
      return "signal " + std::to_string(sig);
  }
}
}  // namespace

struct StopSignals::Saved {
  struct sigaction handlers[std::size(kStopSignals)]{};
};

StopSignals::StopSignals(bool on) : on_(on) {
  if (!on_) return;
  old_ = new Saved;
  gSignal = 0;
  struct sigaction a {};
  a.sa_handler = onSignal;
  sigemptyset(&a.sa_mask);
  a.sa_flags = SA_RESTART;
  for (size_t k = 0; k < std::size(kStopSignals); ++k)
    sigaction(kStopSignals[k], &a, &old_->handlers[k]);
}

StopSignals::~StopSignals() {
  if (!on_) return;
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  const bool told = stopping_ || gSignal != 0;
  for (size_t k = 0; k < std::size(kStopSignals); ++k)
    sigaction(kStopSignals[k], told ? &ignore : &old_->handlers[k], nullptr);
  delete old_;
}

int StopSignals::received() {
  return int(gSignal);
}

std::string StopSignals::name(int sig) {
  return signalNameOf(sig);
}

}  // namespace shrike

#pragma once
// Stopping a run cleanly on SIGINT (Ctrl-C) and SIGTERM (kill, a batch system's time limit):
// the first signal is recorded and the trial loops stop at their next check (between trials,
// and at each stage of a trial: harness::StageClock::lap); a second signal ends the process at
// once. The run then removes its staging directory, keeps its finished trials for --resume and
// exits 128 + the signal (130, 143).
#include <stdexcept>
#include <string>

namespace tabletop {

/// A run stopped by a signal. Not a bad-input Error: the CLI exits 128 + signal().
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// SIGINT and SIGTERM handlers for a scope (a run); the previous handlers come back at its end.
/// The first signal writes one line to stderr and is recorded; a second one gets the default
/// action (the process ends; the next run removes what it left).
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

/// The signal recorded since the scope began (0: none).
int interrupt_signal();
/// Throws Interrupted when a signal was recorded.
void check_interrupt();
/// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int signal);

/// Test hook: records `signal` as if it had arrived (0 clears).
void set_interrupt_for_testing(int signal);

}  // namespace tabletop

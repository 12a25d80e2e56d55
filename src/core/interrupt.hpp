#pragma once
// Ctrl-C and SIGTERM handling: the first signal asks the run to stop after the current step, so
// that every output file is left complete; a second signal terminates at once.
//
// A run holds an InterruptScope for its duration: it forgets a signal of an earlier run in the
// same process (a library user, a test), installs the handler and puts the previous handlers
// back when the run ends (a Python interpreter keeps its own Ctrl-C handling between runs).
#include <csignal>

namespace riley::core {

class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  using Handler = void (*)(int);
  Handler previous_interrupt_;
  Handler previous_terminate_;
};

bool interrupt_requested();
// The signal number that was received (0 if none), to compute the exit status 128 + signal.
int interrupt_signal();
// Forgets a received signal (InterruptScope does it when a run starts).
void clear_interrupt_request();

}  // namespace riley::core

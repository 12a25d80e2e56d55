#include "core/interrupt.hpp"

#include <csignal>

namespace riley::core {
namespace {
volatile std::sig_atomic_t received_signal = 0;

extern "C" void on_signal(int signal_number) {
  if (received_signal != 0) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  received_signal = signal_number;
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() {
  return received_signal != 0;
}
int interrupt_signal() {
  return received_signal;
}

}  // namespace riley::core

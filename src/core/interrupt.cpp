#include "core/interrupt.hpp"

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

InterruptScope::InterruptScope() {
  clear_interrupt_request();
  previous_interrupt_ = std::signal(SIGINT, on_signal);
  previous_terminate_ = std::signal(SIGTERM, on_signal);
}

InterruptScope::~InterruptScope() {
  std::signal(SIGINT, previous_interrupt_ == SIG_ERR ? SIG_DFL : previous_interrupt_);
  std::signal(SIGTERM, previous_terminate_ == SIG_ERR ? SIG_DFL : previous_terminate_);
}

bool interrupt_requested() {
  return received_signal != 0;
}

int interrupt_signal() {
  return received_signal;
}

void clear_interrupt_request() {
  received_signal = 0;
}

}  // namespace riley::core

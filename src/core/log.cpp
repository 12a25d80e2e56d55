#include "core/log.hpp"

#include <atomic>
#include <cstdio>

namespace riley::core {
namespace {
std::atomic<Verbosity> current_verbosity{Verbosity::normal};
}

void set_verbosity(Verbosity v) {
  current_verbosity = v;
}
Verbosity verbosity() {
  return current_verbosity;
}

void print_info(std::string_view message) {
  if (current_verbosity == Verbosity::quiet) return;
  std::fprintf(stderr, "%.*s\n", static_cast<int>(message.size()), message.data());
}

// Warnings are printed even in quiet mode: they may change how results are read.
void print_warning(std::string_view message) {
  std::fprintf(stderr, "warning: %.*s\n", static_cast<int>(message.size()), message.data());
}

}  // namespace riley::core

#pragma once
// What every run receives besides the case: where outputs go and how to report.
#include <filesystem>

namespace riley::sim {

struct RunContext {
  std::filesystem::path output_directory;  // created after the whole case is validated
  bool quiet = false;                      // no report or progress on stderr
  int threads = 0;                         // OpenMP threads (0: OpenMP's default)
};

}  // namespace riley::sim

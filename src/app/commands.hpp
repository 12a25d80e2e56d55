#pragma once
// The commands of the `riley` program. `run` dispatches on [simulation] type to a runner.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace riley::app {

struct RunOptions {
  std::string case_file;
  std::string output_directory;        // empty: [output] directory of the case
  std::vector<std::string> overrides;  // --set key=value
  bool quiet = false;
  int threads = 0;
};

int run_command(const RunOptions& options);

// Commands other than `run` (check, kernel-fit, recover, ...) register themselves here.
void register_extra_commands(CLI::App& cli);
int run_extra_command(CLI::App& cli);

}  // namespace riley::app

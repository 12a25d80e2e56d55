// `riley run`: reads the case with the command line's overrides and hands it to the simulation
// core (sim::run_case), which picks the run type of [simulation] type. Errors map to exit codes
// in main.cpp.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "io/case_file.hpp"
#include "sim/run_case.hpp"

namespace riley::app {

int run_command(const RunOptions& options) {
  // --output DIR is the same as --set output.directory="DIR", so it lands in the resolved case.
  std::vector<std::string> overrides = options.overrides;
  if (!options.output_directory.empty()) {
    overrides.push_back(fmt::format("output.directory=\"{}\"", options.output_directory));
  }
  io::CaseFile c = io::CaseFile::load(options.case_file, overrides);
  return sim::run_case(c, sim::RunSettings{options.quiet, options.threads});
}

}  // namespace riley::app

#include "sim/run_scaffold.hpp"

#include "core/log.hpp"

namespace riley::sim {

RunScaffold::RunScaffold(const RunContext& context, double start_time, double end_time,
                         bool show_progress)
    : context_(context), progress_(start_time, end_time, show_progress && !context.quiet) {}

int RunScaffold::finish(const std::vector<std::string>& summary) const {
  for (const std::string& line : summary) core::print_info(line);
  core::info("riley: results in {}/", context_.output_directory.string());
  return core::interrupt_requested() ? 128 + core::interrupt_signal() : 0;
}

}  // namespace riley::sim

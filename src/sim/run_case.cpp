#include "sim/run_case.hpp"

#include <omp.h>

#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "core/log.hpp"
#include "sim/run_type_registry.hpp"

namespace riley::sim {

int run_case(io::CaseFile& c, const RunSettings& settings) {
  core::set_verbosity(settings.quiet ? core::Verbosity::quiet : core::Verbosity::normal);
  if (settings.threads > 0) omp_set_num_threads(settings.threads);

  std::vector<std::string_view> names;
  for (const RunType& type : run_types()) names.push_back(type.name);
  const std::string name = c.choice("simulation.type", names.front(), names);

  RunContext context;
  context.quiet = settings.quiet;
  context.threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  const std::filesystem::path case_path(c.source_name());
  context.output_directory =
      c.text("output.directory", (std::filesystem::path("out") / case_path.stem()).string());
  return find_run_type(name)->compose(c, context)->run();
}

}  // namespace riley::sim

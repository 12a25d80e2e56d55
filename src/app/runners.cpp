#include "app/runners.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "riley/version.hpp"

#if __has_include("app/fluid_run.hpp")
#include "app/fluid_run.hpp"
#define RILEY_HAS_FLUID_RUNNER 1
#endif
#if __has_include("app/dem_case.hpp")
#include "app/dem_case.hpp"
#define RILEY_HAS_DEM_RUNNER 1
#endif
#if __has_include("app/coupled_run.hpp")
#include "app/coupled_run.hpp"
#define RILEY_HAS_COUPLED_RUNNER 1
#endif

namespace riley::app {

namespace {
struct NamedRunner {
  std::string_view type;
  Runner run;
};

const std::vector<NamedRunner>& all_runners() {
  static const std::vector<NamedRunner> runners{
      {"particles", run_particle_case},
#ifdef RILEY_HAS_FLUID_RUNNER
      {"fluid", run_fluid_case},
#endif
#ifdef RILEY_HAS_DEM_RUNNER
      {"dem", run_dem_case},
#endif
#ifdef RILEY_HAS_COUPLED_RUNNER
      {"frozen_flow", run_frozen_flow_case},
      {"coupled", run_coupled_case},
#endif
  };
  return runners;
}
}  // namespace

std::vector<std::string_view> runner_types() {
  std::vector<std::string_view> types;
  for (const NamedRunner& r : all_runners()) types.push_back(r.type);
  return types;
}

Runner find_runner(std::string_view type) {
  for (const NamedRunner& r : all_runners()) {
    if (r.type == type) return r.run;
  }
  throw std::logic_error(fmt::format("no runner for simulation type '{}'", type));
}

void prepare_output(const io::CaseFile& c, const RunContext& context) {
  std::filesystem::create_directories(context.output_directory);
  const auto now = std::chrono::system_clock::now();
  const std::string header = fmt::format(
      "# Resolved case: {} with every default filled in.\n"
      "# Written by riley {} (commit {}) on {:%Y-%m-%d %H:%M:%S} UTC.\n"
      "# Re-run it with: riley run case.resolved.toml\n",
      c.source_name(), kVersion, kGitCommit,
      fmt::gmtime(std::chrono::system_clock::to_time_t(now)));
  io::write_text_atomically(context.output_directory / "case.resolved.toml",
                            header + c.resolved_text());
}

}  // namespace riley::app

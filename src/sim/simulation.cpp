#include "sim/simulation.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "io/atomic_file.hpp"
#include "riley/version.hpp"
#include "sim/run_scaffold.hpp"

namespace riley::sim {

double TimeLine::time_of(long n) const {
  return steady ? start : start + static_cast<double>(n) * step;
}

Simulation::Simulation(const TimeLine& time_line, RunContext context)
    : time_line_(time_line), context_(std::move(context)) {}

Simulation::~Simulation() {
  stages_.clear();
  while (!kept_.empty()) kept_.pop_back();  // the reverse order of keep()
}

void Simulation::add_stage(Slot slot, std::unique_ptr<Stage> stage) {
  const auto after = std::upper_bound(
      stages_.begin(), stages_.end(), slot,
      [](Slot s, const std::pair<Slot, std::unique_ptr<Stage>>& entry) { return s < entry.first; });
  stages_.emplace(after, slot, std::move(stage));
}

std::vector<std::pair<Slot, const Stage*>> Simulation::stages() const {
  std::vector<std::pair<Slot, const Stage*>> list;
  for (const auto& [slot, stage] : stages_) list.emplace_back(slot, stage.get());
  return list;
}

void Simulation::write_resolved_case(const io::CaseFile& c) const {
  std::filesystem::create_directories(context_.output_directory);
  const auto now = std::chrono::system_clock::now();
  const std::string header = fmt::format(
      "# Resolved case: {} with every default filled in.\n"
      "# Written by riley {} (commit {}) on {:%Y-%m-%d %H:%M:%S} UTC.\n"
      "# Re-run it with: riley run case.resolved.toml\n",
      c.source_name(), kVersion, kGitCommit,
      fmt::gmtime(std::chrono::system_clock::to_time_t(now)));
  io::write_text_atomically(context_.output_directory / "case.resolved.toml",
                            header + c.resolved_text());
}

int Simulation::run() {
  RunScaffold scaffold(context_, time_line_.start, time_line_.end, !time_line_.steady);
  StepState state;
  state.time = time_line_.start;
  // Wall time per stage, summed into the phases at the end.
  std::vector<double> seconds(stages_.size(), 0.0);
  auto timed = [&](std::size_t k, void (Stage::*call)(const StepState&)) {
    const core::WallTimer timer;
    (stages_[k].second.get()->*call)(state);
    seconds[k] += timer.seconds();
  };

  for (std::size_t k = 0; k < stages_.size(); ++k) timed(k, &Stage::start);
  try {
    for (long n = 1; n <= time_line_.step_count; ++n) {
      state.step = n;
      state.time = time_line_.time_of(n);
      state.last = false;
      std::size_t k = 0;
      for (; k < stages_.size() && stages_[k].first < Slot::outputs; ++k) timed(k, &Stage::step);
      // The step is done: the run ends here if it was the last or a signal came.
      state.interrupted = scaffold.interrupted();
      state.last = n == time_line_.step_count || state.interrupted;
      for (; k < stages_.size(); ++k) timed(k, &Stage::step);
      scaffold.progress(state.time, n);
      if (state.last) break;
    }
  } catch (const core::SolverError&) {
    scaffold.end_progress();
    for (auto& [slot, stage] : stages_) stage->fail(state);
    throw;
  }
  scaffold.end_progress();
  RunReport report;
  report.interrupted = scaffold.interrupted();
  report.steps = state.step;
  report.time = state.time;
  report.loop_seconds = scaffold.wall_seconds();
  for (std::size_t k = 0; k < stages_.size(); ++k) timed(k, &Stage::finish);
  report.total_seconds = scaffold.wall_seconds();
  core::PhaseTimers& phases = scaffold.phases();
  for (std::size_t k = 0; k < stages_.size(); ++k)
    phases.add(stages_[k].second->phase(), seconds[k]);
  report.phases = &phases;
  return scaffold.finish(summary_ ? summary_(report) : std::vector<std::string>{});
}

}  // namespace riley::sim

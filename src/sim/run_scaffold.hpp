#pragma once
// What every run does around its time loop, written once: Ctrl-C and SIGTERM (the step is
// finished, every file is complete, the exit status is 128 + the signal: 130 or 143), the
// progress line on stderr, the wall time of each phase, and the summary lines.
#include <string>
#include <vector>

#include "core/interrupt.hpp"
#include "core/phase_timers.hpp"
#include "core/progress.hpp"
#include "core/timer.hpp"
#include "sim/run_context.hpp"

namespace riley::sim {

class RunScaffold {
 public:
  // `show_progress`: a progress line from `start_time` to `end_time` (off with --quiet).
  RunScaffold(const RunContext& context, double start_time, double end_time, bool show_progress);

  bool interrupted() const { return core::interrupt_requested(); }
  void progress(double t, long steps) { progress_.update(t, steps); }
  void end_progress() { progress_.finish(); }
  core::PhaseTimers& phases() { return phases_; }
  const core::PhaseTimers& phases() const { return phases_; }
  double wall_seconds() const { return wall_.seconds(); }

  // Prints the summary lines and "riley: results in DIR/"; returns the exit status: 0, or
  // 128 + the signal of an interrupted run.
  int finish(const std::vector<std::string>& summary) const;

 private:
  const RunContext& context_;
  core::InterruptScope interrupts_;
  core::ProgressLine progress_;
  core::WallTimer wall_;
  core::PhaseTimers phases_;
};

}  // namespace riley::sim

#pragma once
// The time loop of every run (like LAMMPS' Verlet::run with its fixes): a run is a composition of
// stages (sim/stage.hpp) in the slots fluid → recovery → particles → backward_coupling → outputs
// → checkpoints; new physics adds a stage, not a new loop. The run types (sim/run_types/) build
// a Simulation from a case; tests drive it in-process.
//
//   Simulation sim(time_line, context);
//   auto& fluid = sim.add<FluidStage>(Slot::fluid, ...);     // physics, before any output
//   sim.write_resolved_case(case_file);                      // after every check
//   sim.add<FluidOutputs>(Slot::outputs, ..., fluid);        // outputs open their files
//   sim.set_summary([&](const RunReport& r) { return lines; });
//   return sim.run();                                        // exit status: 0, 130 or 143
//
// One step n: every stage's step() in slot order; then the run ends if n is the last step or a
// signal came (the step is always finished, so files are complete and the state is whole); the
// outputs and checkpoints see that as StepState::last. After the loop every stage's finish().
// A core::SolverError thrown by a stage calls every stage's fail() and is rethrown.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/phase_timers.hpp"
#include "io/case_file.hpp"
#include "sim/run_context.hpp"
#include "sim/stage.hpp"

namespace riley::sim {

// The time axis of a run.
struct TimeLine {
  double start = 0;     // s
  double end = 0;       // s
  double step = 0;      // the step of the loop (s): the fluid step, or the particle step
  long step_count = 0;  // steps of the loop
  bool steady = false;  // one steady solve (step_count 1, no time advance, no progress line)

  // t at the end of step n: start + n step, as the particle engine counts it.
  double time_of(long n) const;
};

// What the summary lines are made of.
struct RunReport {
  bool interrupted = false;
  long steps = 0;            // steps done
  double time = 0;           // s, at the end of the last step done
  double loop_seconds = 0;   // wall time of the time loop with its outputs (s)
  double total_seconds = 0;  // ... and of the final outputs (s)
  const core::PhaseTimers* phases = nullptr;
};

class Simulation {
 public:
  Simulation(const TimeLine& time_line, RunContext context);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // A stage in `slot` (after the slot's earlier stages); the Simulation owns it.
  template <class S, class... Args>
  S& add(Slot slot, Args&&... args) {
    auto stage = std::make_unique<S>(std::forward<Args>(args)...);
    S& reference = *stage;
    add_stage(slot, std::move(stage));
    return reference;
  }
  void add_stage(Slot slot, std::unique_ptr<Stage> stage);

  // An object the stages use (a mesh, a solver, a flow): kept until the stages are gone, and
  // destroyed in the reverse order of keep() calls.
  template <class T>
  T& keep(std::unique_ptr<T> object) {
    T& reference = *object;
    kept_.emplace_back(std::move(object));
    return reference;
  }

  // Creates the output directory and writes case.resolved.toml (atomically): call it after
  // the whole case is validated and before any output stage is made.
  void write_resolved_case(const io::CaseFile& c) const;

  void set_summary(std::function<std::vector<std::string>(const RunReport&)> summary) {
    summary_ = std::move(summary);
  }

  // Runs the loop; returns the exit status (0, or 128 + the signal of an interrupted run).
  int run();

  const TimeLine& time_line() const { return time_line_; }
  const RunContext& context() const { return context_; }
  // Stages in run order (for tests and reports).
  std::vector<std::pair<Slot, const Stage*>> stages() const;

 private:
  TimeLine time_line_;
  RunContext context_;
  std::vector<std::shared_ptr<void>> kept_;  // before stages_: destroyed after them
  std::vector<std::pair<Slot, std::unique_ptr<Stage>>> stages_;  // sorted by slot, stable
  std::function<std::vector<std::string>(const RunReport&)> summary_;
};

}  // namespace riley::sim

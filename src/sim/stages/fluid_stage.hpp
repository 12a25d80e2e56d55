#pragma once
// The fluid slot of the time loop: the P1/P1 VMS Navier–Stokes solver (module fem) advances
// tⁿ⁻¹ → tⁿ by one Bossak step with Picard iterations (thesis §4.3, Algorithm 6), or solves the
// steady problem once. A failed step (diverging Picard iterations, a failed linear solve) writes
// the last converged state to DIR/last_good.vtu and throws core::SolverError naming the step, the
// failed time and that file (the solver leaves its state unchanged when a step throws).
#include <filesystem>

#include "fem/fluid_case.hpp"
#include "fem/fluid_solver.hpp"
#include "sim/stage.hpp"

namespace riley::sim {

// The length of the steps.
enum class FluidSteps {
  last_ends_at_end_time,  // time.step, the last one shortened to end at time.end (fluid runs)
  all_equal,              // time.step each (coupled runs: the span is a whole number of steps)
};

class FluidStage final : public Stage {
 public:
  // The solver must outlive the stage; its time is the start time.
  FluidStage(fem::FluidSolver& solver, const fem::FluidCase& fc, FluidSteps steps,
             std::filesystem::path output_directory);
  std::string_view phase() const override { return "fluid"; }
  void step(const StepState& state) override;

  const fem::FluidSolver& solver() const { return solver_; }
  bool steady() const { return steady_; }
  // The Picard report of the last step.
  const fem::PicardReport& last_report() const { return report_; }
  long picard_iterations() const { return picard_total_; }
  long linear_iterations() const { return linear_total_; }

 private:
  fem::FluidSolver& solver_;
  bool steady_;
  FluidSteps steps_;
  double time_step_, end_time_;
  std::filesystem::path output_directory_;
  fem::PicardReport report_;
  long picard_total_ = 0, linear_total_ = 0;
};

}  // namespace riley::sim

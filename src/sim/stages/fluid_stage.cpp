#include "sim/stages/fluid_stage.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.hpp"
#include "fem/fluid_output.hpp"
#include "io/vtk_xml.hpp"

namespace riley::sim {

FluidStage::FluidStage(fem::FluidSolver& solver, const fem::FluidCase& fc, FluidSteps steps,
                       std::filesystem::path output_directory)
    : solver_(solver),
      steady_(fc.settings.steady),
      steps_(steps),
      time_step_(fc.time_step),
      end_time_(fc.end_time),
      output_directory_(std::move(output_directory)) {}

void FluidStage::step(const StepState& state) {
  double dt = steady_ ? 0.0 : time_step_;
  if (!steady_ && steps_ == FluidSteps::last_ends_at_end_time) {
    dt = std::min(time_step_, end_time_ - solver_.time());
  }
  try {
    report_ = steady_ ? solver_.solve_steady() : solver_.advance(dt);
  } catch (const core::SolverError& e) {
    io::write_vtu(output_directory_ / "last_good.vtu", fem::fluid_grid(solver_));
    throw core::SolverError(fmt::format(
        "step {} (t = {} s): {}; the last converged state (t = {} s) is in {}/last_good.vtu",
        steady_ ? 0 : state.step, solver_.time() + dt, e.what(), solver_.time(),
        output_directory_.string()));
  }
  picard_total_ += report_.iterations;
  linear_total_ += report_.linear_iterations;
}

}  // namespace riley::sim

// The runner of [simulation] type = "fluid". Outputs (all in the output directory): those of
// app/fluid_outputs.hpp (fluid.pvd, forces.csv, probes.csv, solver.csv) and case.resolved.toml,
// the case with every default filled in.
// A failed step (diverging Picard iterations, a failed linear solve) stops the run with exit
// status 2; the outputs written so far stay, and last_good.vtu holds the last converged state.
#include "app/fluid_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "app/fluid_outputs.hpp"
#include "app/runners.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "core/timer.hpp"
#include "fem/fluid_case.hpp"
#include "fem/fluid_solver.hpp"
#include "mesh/gmsh_reader.hpp"

namespace riley::app {

int run_fluid_case(io::CaseFile& c, const RunContext& context) {
  fem::FluidCase fc = fem::read_fluid_case(c);
  c.reject_unknown_keys();

  // Everything that can be wrong with the input is checked before any output is written.
  const mesh::Mesh mesh = fem::read_case_mesh(c, fc.mesh_file, fc.mesh_options);
  const std::vector<fem::BoundaryCondition> conditions = fem::resolve_boundaries(c, fc, mesh);
  std::vector<LocatedProbe> probes = check_fluid_outputs(c, fc, mesh, conditions);
  fem::FluidSolver solver(mesh, fc.settings, conditions);
  solver.set_time(fc.start_time);
  fem::set_case_initial_state(c, fc, solver);

  core::info(
      "riley: fluid on {} ({} nodes, {} {}), {} unknowns; {} {}, {}",
      fc.mesh_file.filename().string(), mesh.node_count(), mesh.element_count(),
      mesh.dimension == 2 ? "triangles" : "tetrahedra", solver.unknown_count(),
      fc.settings.stabilization == fem::Stabilization::asgs ? "ASGS" : "OSS",
      fc.settings.steady ? "steady" : fmt::format("{} steps of {} s", fc.step_count, fc.time_step),
      solver.linear_solver_description());

  prepare_output(c, context);
  FluidOutputs outputs(context.output_directory, fc, std::move(probes));
  core::install_interrupt_handler();
  core::WallTimer timer;
  long picard_total = 0, linear_total = 0;

  auto fail = [&](const core::SolverError& e, long step, double failed_time) {
    fail_step(outputs, solver, e, step, failed_time, context.output_directory);
  };

  if (fc.settings.steady) {
    fem::PicardReport report;
    try {
      report = solver.solve_steady();
    } catch (const core::SolverError& e) {
      fail(e, 0, solver.time());
    }
    picard_total += report.iterations;
    linear_total += report.linear_iterations;
    outputs.write_solver_row(solver.time(), 0, report);
    outputs.write_series(solver);
    outputs.write_fields(solver, 0);
  } else {
    outputs.write_fields(solver, 0);
    core::ProgressLine progress(fc.start_time, fc.end_time, !context.quiet);
    for (long step = 1; step <= fc.step_count; ++step) {
      const double dt = std::min(fc.time_step, fc.end_time - solver.time());
      fem::PicardReport report;
      try {
        report = solver.advance(dt);
      } catch (const core::SolverError& e) {
        progress.finish();
        fail(e, step, solver.time() + dt);
      }
      picard_total += report.iterations;
      linear_total += report.linear_iterations;
      outputs.write_solver_row(solver.time(), step, report);
      if (step % fc.output.forces_every == 0 || step == fc.step_count) outputs.write_series(solver);
      const bool last = step == fc.step_count || core::interrupt_requested();
      if (last || (fc.output.every > 0 && step % fc.output.every == 0)) {
        outputs.write_fields(solver, step);
      }
      progress.update(solver.time(), step);
      if (core::interrupt_requested()) break;
    }
    progress.finish();
  }
  core::info("riley: {} at t = {} s in {:.3g} s wall: {} Picard iterations, {} linear iterations",
             core::interrupt_requested() ? "interrupted" : "done", solver.time(), timer.seconds(),
             picard_total, linear_total);
  core::info("riley: results in {}/", context.output_directory.string());
  if (core::interrupt_requested()) return 128 + core::interrupt_signal();
  return 0;
}

}  // namespace riley::app

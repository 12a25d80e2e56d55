// [simulation] type = "fluid": the P1/P1 VMS Navier–Stokes solver on a gmsh mesh (module fem;
// case keys: docs/case-reference/fluid.md). Stages: FluidStage (one Bossak step per loop step, or
// one steady solve) → FluidOutputs (fluid.pvd, forces.csv, probes.csv, solver.csv).
// A failed step stops the run with exit status 2; the outputs written so far stay, and
// last_good.vtu holds the last converged state.
#include <fmt/format.h>

#include "core/log.hpp"
#include "fem/fluid_case.hpp"
#include "fem/fluid_solver.hpp"
#include "mesh/gmsh_reader.hpp"
#include "sim/case_schema.hpp"
#include "sim/outputs/fluid_outputs.hpp"
#include "sim/run_type_registry.hpp"
#include "sim/stages/fluid_stage.hpp"

namespace riley::sim {

namespace {

std::unique_ptr<Simulation> compose(io::CaseFile& c, const RunContext& context) {
  auto fc = std::make_unique<fem::FluidCase>(fem::read_fluid_case(c));
  reject_unused_keys(c, fluid_run_type());

  // Everything that can be wrong with the input is checked before any output is written.
  TimeLine time_line{fc->start_time, fc->end_time, fc->time_step, fc->step_count};
  if (fc->settings.steady) time_line = TimeLine{fc->start_time, fc->start_time, 0.0, 1, true};
  auto run = std::make_unique<Simulation>(time_line, context);
  Simulation& sim = *run;
  const fem::FluidCase& kept = sim.keep(std::move(fc));
  const mesh::Mesh& mesh = sim.keep(
      std::make_unique<mesh::Mesh>(fem::read_case_mesh(c, kept.mesh_file, kept.mesh_options)));
  const std::vector<fem::BoundaryCondition> conditions = fem::resolve_boundaries(c, kept, mesh);
  std::vector<LocatedProbe> probes = check_fluid_outputs(c, kept, mesh, conditions);
  auto& solver = sim.keep(std::make_unique<fem::FluidSolver>(mesh, kept.settings, conditions));
  solver.set_time(kept.start_time);
  fem::set_case_initial_state(c, kept, solver);

  core::info("riley: fluid on {} ({} nodes, {} {}), {} unknowns; {} {}, {}",
             kept.mesh_file.filename().string(), mesh.node_count(), mesh.element_count(),
             mesh.dimension == 2 ? "triangles" : "tetrahedra", solver.unknown_count(),
             kept.settings.stabilization == fem::Stabilization::asgs ? "ASGS" : "OSS",
             kept.settings.steady
                 ? "steady"
                 : fmt::format("{} steps of {} s", kept.step_count, kept.time_step),
             solver.linear_solver_description());

  auto& fluid = sim.add<FluidStage>(Slot::fluid, solver, kept, FluidSteps::last_ends_at_end_time,
                                    context.output_directory);
  sim.write_resolved_case(c);
  sim.add<FluidOutputs>(Slot::outputs, context.output_directory, kept, std::move(probes), fluid);
  sim.set_summary([&fluid](const RunReport& r) {
    return std::vector<std::string>{fmt::format(
        "riley: {} at t = {} s in {:.3g} s wall: {} Picard iterations, {} linear iterations",
        r.interrupted ? "interrupted" : "done", fluid.solver().time(), r.total_seconds,
        fluid.picard_iterations(), fluid.linear_iterations())};
  });
  return run;
}

std::vector<const core::KeyGroup*> key_groups() {
  return {&fem::fluid_key_group(), &fem::fluid_solver_key_group(), &fem::fluid_boundary_key_group(),
          &fem::fluid_output_key_group()};
}
}  // namespace

const RunType& fluid_run_type() {
  static const RunType type{
      "fluid", "the stabilized P1/P1 finite-element fluid on a gmsh mesh (thesis §4.3)", compose,
      key_groups};
  return type;
}

}  // namespace riley::sim

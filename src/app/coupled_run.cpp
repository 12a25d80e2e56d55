// The coupled runner ([simulation] type = "coupled"): the fluid solved in time and the particles
// carried by it, one-way (thesis Algorithm 5, §4.5, "updated fluid" strategy of §4.5.2). Each
// fluid step:
//   1. the fluid solver advances tⁿ → tⁿ⁺¹ (Bossak, Picard; app/fluid_run.cpp does the same);
//   2. the nodal derivatives of uⁿ⁺¹ are recovered (flow.recovery) and ∂u/∂t estimated by the
//      second-order backward difference (coupling::VelocityRate), giving the state at tⁿ⁺¹;
//   3. the particles advance to tⁿ⁺¹ in particles.substeps steps, the flow linear in time between
//      the states at tⁿ and tⁿ⁺¹ (coupling::MeshFlow), with DEM contacts if [dem] is given.
// The particles do not act on the fluid (α_f ≡ 1, no force back: one-way coupling).
// Outputs: those of app/fluid_outputs.hpp and app/tracking_outputs.hpp together, and
// case.resolved.toml. Every key is documented in docs/case-reference/coupling.md.
#include "app/coupled_run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <vector>

#include "app/fluid_outputs.hpp"
#include "app/particle_case.hpp"
#include "app/runners.hpp"
#include "app/tracking_case.hpp"
#include "app/tracking_outputs.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "core/timer.hpp"
#include "coupling/mesh_boundaries.hpp"
#include "coupling/mesh_flow.hpp"
#include "coupling/nodal_flow_state.hpp"
#include "coupling/particle_tracker.hpp"
#include "coupling/velocity_rate.hpp"
#include "fem/fluid_case.hpp"
#include "fem/fluid_solver.hpp"
#include "mesh/gmsh_reader.hpp"
#include "recovery/method.hpp"
#include "recovery/recovery.hpp"

namespace riley::app {

namespace {

// The case checks that only a coupled run has: a transient Newtonian fluid whose time span is a
// whole number of fluid steps.
void check_coupled_fluid(io::CaseFile& c, const fem::FluidCase& fc) {
  if (fc.settings.steady) {
    c.fail("fluid.solver.steady",
           "a coupled run advances the fluid in time; for particles in a steady flow solve it "
           "with type = \"fluid\" and track them through the stored solution with type = "
           "\"frozen_flow\"");
  }
  if (fc.settings.rheology.model != fem::RheologyModel::newtonian) {
    c.fail("fluid.rheology",
           "the particle forces (Maxey–Riley, thesis Ch. 3) are those of a Newtonian fluid: a "
           "coupled run needs rheology = \"newtonian\"");
  }
  const double steps = (fc.end_time - fc.start_time) / fc.time_step;
  if (std::abs(steps - std::round(steps)) > 1e-6) {
    c.fail("time.step",
           fmt::format("time.end − time.start = {} s is not a whole number of fluid steps of {} s "
                       "({:.6g}): the particles substep each fluid step, so every step must have "
                       "the same length",
                       fc.end_time - fc.start_time, fc.time_step, steps));
  }
}

// The nodal velocities of the solver, 3 per node.
std::vector<double> nodal_velocity(const fem::FluidSolver& solver, const mesh::Mesh& mesh) {
  std::vector<double> u(3 * static_cast<std::size_t>(mesh.node_count()));
  for (mesh::Index n = 0; n < mesh.node_count(); ++n) {
    const Vec3 v = solver.velocity(n);
    for (int i = 0; i < 3; ++i) u[3 * static_cast<std::size_t>(n) + i] = v[i];
  }
  return u;
}

}  // namespace

int run_coupled_case(io::CaseFile& c, const RunContext& context) {
  using io::NumberRule;
  // The fluid: every key of a fluid case (docs/case-reference/fluid.md).
  fem::FluidCase fc = fem::read_fluid_case(c);
  check_coupled_fluid(c, fc);
  const long substeps = c.integer("particles.substeps", 1, 1, 1'000'000);
  const double fluid_step = fc.time_step;
  const double particle_step = fluid_step / static_cast<double>(substeps);

  // The particles: the forces of a particle case, in the fluid of [fluid].
  particles::MreModel model;
  model.fluid.density = fc.settings.rheology.density;
  model.fluid.kinematic_viscosity = fc.settings.rheology.viscosity;
  model.forces = read_forces(c);
  model.history = read_history(c, particle_step);
  const bool contact_walls = read_contact_walls(c);
  std::vector<std::string_view> methods;
  for (const auto& info : recovery::recovery_methods()) methods.push_back(info.name);
  const std::string method = c.choice("flow.recovery", "ppr", methods);

  // Everything that can be wrong with the input is checked before any output is written.
  const mesh::Mesh mesh = fem::read_case_mesh(c, fc.mesh_file, fc.mesh_options);
  if (mesh.dimension != 3) {
    c.fail("mesh.file", "a coupled run needs a 3D mesh of tetrahedra (particles move in 3D)");
  }
  const std::vector<fem::BoundaryCondition> conditions = fem::resolve_boundaries(c, fc, mesh);
  std::vector<LocatedProbe> probes = check_fluid_outputs(c, fc, mesh, conditions);
  const coupling::MeshBoundaries boundaries(mesh, read_boundary_roles(c, contact_walls));

  fem::FluidSolver solver(mesh, fc.settings, conditions);
  solver.set_time(fc.start_time);
  fem::set_case_initial_state(c, fc, solver);
  const bool laplacian = model.forces.faxen;
  auto recovery =
      recovery::make_recovery(recovery::parse_method(method, c.where("flow.recovery")), mesh);
  const std::vector<double> initial_velocity = nodal_velocity(solver, mesh);
  coupling::MeshFlow flow(mesh);
  // The start state, Du/Dt = u·∇u until the first fluid step gives ∂u/∂t at the start.
  coupling::NodalFlowState start_state =
      coupling::recover_flow_state(*recovery, initial_velocity, fc.start_time, laplacian);
  flow.set_steady(start_state);

  std::unique_ptr<DemCase> dem;  // contacts; declared first: it outlives the tracker
  coupling::ParticleTracker tracker(boundaries, flow, model, particle_step, fc.start_time);
  dem = add_tracked_particles(c, tracker, boundaries, model, fc.start_time, fc.end_time,
                              particle_step, contact_walls,
                              {"particles.substeps", "raise particles.substeps"});
  const long counts_every = c.integer("output.counts", 10, 0, 1'000'000'000);
  const long vtp_every = c.integer("output.vtp", 100, 0, 1'000'000'000);
  c.reject_unknown_keys();
  tracker.prepare();
  if (dem) check_dem_start(*dem, tracker.integrator(), c, particle_step, "particles.substeps");

  core::info(
      "riley: coupled run on {} ({} nodes, {} tetrahedra), {} unknowns; {} fluid steps of {} s, "
      "{} particle steps each; {} particles; {}",
      fc.mesh_file.filename().string(), mesh.node_count(), mesh.element_count(),
      solver.unknown_count(), fc.step_count, fluid_step, substeps, tracker.planned_count(),
      solver.linear_solver_description());
  prepare_output(c, context);
  FluidOutputs fluid_outputs(context.output_directory, fc, std::move(probes));
  TrackingOutputs particle_outputs(context.output_directory, boundaries);
  core::install_interrupt_handler();
  core::ProgressLine progress(fc.start_time, fc.end_time, !context.quiet);
  core::WallTimer timer;
  double fluid_seconds = 0, recovery_seconds = 0, particle_seconds = 0, particle_steps = 0;
  fluid_outputs.write_fields(solver, 0);
  particle_outputs.write_counts(tracker);
  if (vtp_every > 0) particle_outputs.write_vtp(tracker, 0);

  auto after_particle_step = [&](const coupling::ParticleTracker& t) {
    const long step = t.integrator().step_count();
    particle_steps += static_cast<double>(t.counts().inside);
    if (counts_every > 0 && step % counts_every == 0) particle_outputs.write_counts(t);
    if (vtp_every > 0 && step % vtp_every == 0) particle_outputs.write_vtp(t, step);
    return !core::interrupt_requested();
  };
  coupling::VelocityRate rate(initial_velocity);
  long step = 0;
  while (step < fc.step_count && !core::interrupt_requested()) {
    ++step;
    core::WallTimer phase;
    fem::PicardReport report;
    try {
      report = solver.advance(fluid_step);
    } catch (const core::SolverError& e) {
      progress.finish();
      particle_outputs.write_particles(tracker);
      fail_step(fluid_outputs, solver, e, step, solver.time() + fluid_step,
                context.output_directory);
    }
    fluid_seconds += phase.seconds();
    fluid_outputs.write_solver_row(solver.time(), step, report);
    if (step % fc.output.forces_every == 0 || step == fc.step_count)
      fluid_outputs.write_series(solver);
    if (step == fc.step_count || (fc.output.every > 0 && step % fc.output.every == 0))
      fluid_outputs.write_fields(solver, step);

    // The fluid state at tⁿ⁺¹ (and, after the first step, the start state with its rate).
    phase.restart();
    const std::vector<double> u = nodal_velocity(solver, mesh);
    const std::span<const double> dudt = rate.push(u, fluid_step);
    coupling::NodalFlowState later =
        coupling::recover_flow_state(*recovery, u, solver.time(), laplacian, dudt);
    if (step == 1) {
      const std::span<const double> start_rate = rate.initial_rate();
      for (std::size_t i = 0; i < start_rate.size(); ++i)
        start_state.material_derivative[i] += start_rate[i];
      flow.set_interval(start_state, later);
      // The particles released at the start see the start's acceleration only now.
      tracker.restart_with_new_flow();
    } else {
      flow.advance(later);
    }
    recovery_seconds += phase.seconds();

    phase.restart();
    tracker.run(solver.time(), after_particle_step);
    particle_seconds += phase.seconds();
    progress.update(solver.time(), step);
  }
  progress.finish();
  if (core::interrupt_requested() && fluid_outputs.last_fields() != step)
    fluid_outputs.write_fields(solver, step);
  particle_outputs.write_counts(tracker);
  if (vtp_every > 0) particle_outputs.write_vtp(tracker, tracker.integrator().step_count());
  particle_outputs.write_particles(tracker);

  const coupling::FateCounts counts = tracker.counts();
  core::info(
      "riley: {} at t = {} s in {:.3g} s wall (fluid {:.3g} s, recovery {:.3g} s, particles "
      "{:.3g} s: {:.3g} particle-steps/s)",
      core::interrupt_requested() ? "interrupted" : "done", solver.time(), timer.seconds(),
      fluid_seconds, recovery_seconds, particle_seconds,
      particle_seconds > 0 ? particle_steps / particle_seconds : 0.0);
  core::info("riley: {} particles injected: {} inside, {} exited, {} deposited, {} lost",
             counts.injected, counts.inside, counts.total_exited(), counts.total_deposited(),
             counts.lost);
  core::info("riley: results in {}/", context.output_directory.string());
  if (core::interrupt_requested()) return 128 + core::interrupt_signal();
  return 0;
}

}  // namespace riley::app

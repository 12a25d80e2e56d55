// [simulation] type = "coupled": the fluid solved in time and the particles carried by it,
// one-way (thesis Algorithm 5, §4.5, "updated fluid" strategy of §4.5.2). Each loop step is a
// fluid step:
//   fluid      FluidStage: the fluid solver advances tⁿ⁻¹ → tⁿ (Bossak, Picard);
//   recovery   FlowRecoveryStage: the nodal derivatives of uⁿ (flow.recovery) and ∂u/∂t by the
//              second-order backward difference (coupling::VelocityRate): the flow between the
//              states at tⁿ⁻¹ and tⁿ (coupling::MeshFlow);
//   particles  TrackedParticles: particles.substeps particle steps to tⁿ, with DEM contacts if
//              [dem] is given;
//   outputs    FluidOutputs, TrackingOutputs and, with [dem], DemRecords.
// With coupling.mode = "one_way" (the default) the particles do not act on the fluid (α_f ≡ 1,
// no force back). With "two_way" (thesis §4.8, Algorithm 7) the fluid is solved in its
// volume-averaged form and
//   backward_coupling  BackwardCouplingStage: the particles' volume and drag projected onto the
//                      mesh (α_f, ∂α_f/∂t and the momentum source of the next fluid step; α_f
//                      for the particles' dense drag laws).
// Every key is documented in docs/case-reference/coupling.md.
#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <span>

#include "core/error.hpp"
#include "core/log.hpp"
#include "coupling/backward_coupling.hpp"
#include "coupling/mesh_boundaries.hpp"
#include "coupling/mesh_flow.hpp"
#include "coupling/particle_tracker.hpp"
#include "fem/fluid_case.hpp"
#include "fem/fluid_solver.hpp"
#include "sim/case_schema.hpp"
#include "sim/cases/mesh_flow_case.hpp"
#include "sim/cases/particle_case.hpp"
#include "sim/cases/tracking_case.hpp"
#include "sim/cases/two_way_case.hpp"
#include "sim/outputs/bed_records.hpp"
#include "sim/outputs/dem_records.hpp"
#include "sim/outputs/fluid_outputs.hpp"
#include "sim/outputs/tracking_outputs.hpp"
#include "sim/run_type_registry.hpp"
#include "sim/stages/backward_coupling_stage.hpp"
#include "sim/stages/flow_recovery_stage.hpp"
#include "sim/stages/fluid_stage.hpp"
#include "sim/stages/particle_stages.hpp"

namespace riley::sim {

namespace {

const core::IntegerKey& substeps_key() {
  static const core::IntegerKey key{
      "particles.substeps",
      1,
      1,
      1'000'000,
      "",
      "particle steps per fluid step: the particle step is time.step / substeps; below τ_D of "
      "every release and, with [dem], the Hertz limit (errors name this key)"};
  return key;
}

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

std::unique_ptr<Simulation> compose(io::CaseFile& c, const RunContext& context) {
  // The fluid: every key of a fluid case (docs/case-reference/fluid.md).
  auto fluid_case = std::make_unique<fem::FluidCase>(fem::read_fluid_case(c));
  check_coupled_fluid(c, *fluid_case);
  const long substeps = c.get(substeps_key());
  const double fluid_step = fluid_case->time_step;
  const double particle_step = fluid_step / static_cast<double>(substeps);
  const std::optional<TwoWaySettings> two_way = read_two_way(c, substeps);
  // Two-way: the fluid carries α_f (the volume-averaged form, thesis Eqs. 4.131–4.132).
  if (two_way) {
    fluid_case->settings.volume_averaged = true;
    fluid_case->settings.whole_pressure_gradient =
        two_way->fluid_force == particles::FedBackForce::drag_and_stress;
  }

  // The particles: the forces of a particle case, in the fluid of [fluid].
  particles::MreModel model;
  model.fluid.density = fluid_case->settings.rheology.density;
  model.fluid.kinematic_viscosity = fluid_case->settings.rheology.viscosity;
  model.forces = read_forces(c);
  model.history = read_history(c, particle_step);
  const bool contact_walls = read_contact_walls(c);

  auto run = std::make_unique<Simulation>(
      TimeLine{fluid_case->start_time, fluid_case->end_time, fluid_step, fluid_case->step_count},
      context);
  Simulation& sim = *run;
  const fem::FluidCase& fc = sim.keep(std::move(fluid_case));
  // Everything that can be wrong with the input is checked before any output is written.
  const mesh::Mesh& mesh =
      sim.keep(std::make_unique<mesh::Mesh>(fem::read_case_mesh(c, fc.mesh_file, fc.mesh_options)));
  if (mesh.dimension != 3) {
    c.fail("mesh.file", "a coupled run needs a 3D mesh of tetrahedra (particles move in 3D)");
  }
  auto recovery = read_recovery(c, mesh);
  const std::vector<fem::BoundaryCondition> conditions = fem::resolve_boundaries(c, fc, mesh);
  std::vector<LocatedProbe> probes = check_fluid_outputs(c, fc, mesh, conditions);
  const auto& boundaries = sim.keep(
      std::make_unique<coupling::MeshBoundaries>(mesh, read_boundary_roles(c, contact_walls)));

  auto& solver = sim.keep(std::make_unique<fem::FluidSolver>(mesh, fc.settings, conditions));
  solver.set_time(fc.start_time);
  fem::set_case_initial_state(c, fc, solver);
  auto& flow = sim.keep(std::make_unique<coupling::MeshFlow>(mesh));
  // The flow at the start (recovered from the initial state) before the particles see it.
  auto recovery_stage = std::make_unique<FlowRecoveryStage>(solver, std::move(recovery),
                                                            model.forces.faxen, fluid_step, flow);

  // The DEM contacts (if any) outlive the tracker that uses them.
  std::unique_ptr<DemCase>& dem = sim.keep(std::make_unique<std::unique_ptr<DemCase>>());
  auto& tracker = sim.keep(std::make_unique<coupling::ParticleTracker>(
      boundaries, flow, model, particle_step, fc.start_time));
  dem = add_tracked_particles(c, tracker, boundaries, model, fc.start_time, fc.end_time,
                              particle_step, contact_walls, "coupled",
                              {"particles.substeps", "raise particles.substeps"});
  const TrackingOutputSettings tracking = read_tracking_outputs(c);
  std::optional<ColumnSection> column;
  if (const std::optional<std::string> inlet = read_bed_inlet(c)) {
    try {
      column = column_section(mesh, *inlet);
    } catch (const core::InputError& e) {
      c.fail("output.bed.inlet", e.what());
    }
  }
  reject_unused_keys(c, coupled_run_type());
  if (two_way) tracker.set_record_drag(true, two_way->fluid_force);
  tracker.prepare();
  if (dem) check_dem_start(*dem, tracker.integrator(), c, particle_step, "particles.substeps");
  coupling::BackwardCoupling* backward = nullptr;
  if (two_way) {
    const particles::ParticleStore& store = tracker.integrator().particles();
    const std::size_t released = tracker.integrator().active_count();
    check_two_way_particles(
        c, *two_way, tracker.largest_radius(),
        coupling::largest_diameter_to_element_size(
            mesh, std::span(store.radius).first(released), std::span(store.host).first(released)));
    backward = &sim.keep(std::make_unique<coupling::BackwardCoupling>(mesh, two_way->backward));
    // The particle step against a dense drag law where the initial particles are densest: the
    // first projection's smallest α_f (the run's own first projection repeats it, ∂α_f/∂t = 0).
    // Only a dense law reads α_f: without one there is nothing to check and no projection.
    if (particles::uses_fluid_fraction(model.forces.drag)) {
      const coupling::BackwardCouplingReport& first =
          backward->update(store, released, fc.start_time);
      check_time_step_in_suspension(
          c, model, particle_step, tracker, {"particles.substeps", "raise particles.substeps"},
          std::max(first.smallest_fraction, two_way->backward.fluid_fraction_floor));
    }
  }

  core::info(
      "riley: coupled run on {} ({} nodes, {} tetrahedra), {} unknowns; {} fluid steps of {} s, "
      "{} particle steps each; {} particles; {}",
      fc.mesh_file.filename().string(), mesh.node_count(), mesh.element_count(),
      solver.unknown_count(), fc.step_count, fluid_step, substeps, tracker.planned_count(),
      solver.linear_solver_description());

  auto& fluid =
      sim.add<FluidStage>(Slot::fluid, solver, fc, FluidSteps::all_equal, context.output_directory);
  recovery_stage->set_tracker(tracker);
  sim.add_stage(Slot::recovery, std::move(recovery_stage));
  auto& particles = sim.add<TrackedParticles>(Slot::particles, tracker);
  BackwardCouplingStage* backward_stage = nullptr;
  if (backward) {
    backward_stage = &sim.add<BackwardCouplingStage>(Slot::backward_coupling, *backward, particles,
                                                     two_way->back_coupling_every, substeps, flow,
                                                     solver, two_way->drag_exchange);
  }
  sim.write_resolved_case(c);
  auto& fluid_outputs =
      sim.add<FluidOutputs>(Slot::outputs, context.output_directory, fc, std::move(probes), fluid);
  if (backward) {
    // α_f and the particles' force on the fluid in every fluid VTU.
    fluid_outputs.add_fields([backward](io::UnstructuredGrid& grid) {
      const auto alpha = backward->fluid_fraction();
      const auto source = backward->momentum_source();
      grid.point_data.push_back({"fluid_fraction", 1, std::vector<double>(alpha.begin(), alpha.end())});
      grid.point_data.push_back({"particle_force", 3, std::vector<double>(source.begin(), source.end())});
    });
  }
  sim.add<TrackingOutputs>(Slot::outputs, context.output_directory, tracking, particles);
  if (dem) sim.add<DemRecords>(Slot::outputs, context.output_directory, *dem, particles);
  BedRecords* bed = nullptr;
  if (column) {
    const bool filter =
        two_way && two_way->backward.projection.method == coupling::ProjectionMethod::filter;
    bed = &sim.add<BedRecords>(Slot::outputs, context.output_directory, solver, std::move(*column),
                               particles, fc.output.forces_every,
                               filter ? two_way->backward.projection.filter_radius : 0.0);
  }
  sim.set_summary([&solver, &tracker, &particles, backward_stage, bed](const RunReport& r) {
    const core::PhaseTimers& phases = *r.phases;
    const double particle_seconds = phases.seconds("particles");
    std::vector<std::string> lines{
        fmt::format("riley: {} at t = {} s in {:.3g} s wall (fluid {:.3g} s, recovery {:.3g} s, "
                    "particles {:.3g} s: {:.3g} particle-steps/s)",
                    r.interrupted ? "interrupted" : "done", solver.time(), r.total_seconds,
                    phases.seconds("fluid"), phases.seconds("recovery"), particle_seconds,
                    particle_seconds > 0 ? particles.particle_steps() / particle_seconds : 0.0),
        "riley: " + fates_summary(tracker.counts())};
    if (backward_stage) {
      const coupling::BackwardCoupling& b = backward_stage->coupling();
      lines.push_back(fmt::format(
          "riley: two-way: {} projections ({:.3g} s), smallest 1 − α_p {:.4g}, at most {} nodes "
          "at the fluid-fraction floor {}",
          b.updates(), phases.seconds("backward_coupling"), backward_stage->smallest_fraction(),
          backward_stage->most_floored_nodes(), b.settings().fluid_fraction_floor));
    }
    if (bed) {
      const BedState& b = bed->last();
      lines.push_back(fmt::format(
          "riley: bed: superficial velocity {:.5g} m/s, pressure drop {:.6g} Pa, height {:.5g} "
          "m, porosity {:.4f} (bed.csv)",
          b.superficial_velocity, b.pressure_drop, b.bed_height, b.porosity));
    }
    return lines;
  });
  return run;
}

std::vector<const core::KeyGroup*> key_groups() {
  static const core::KeyGroup coupled{
      "coupled", "The particle substeps of a coupled run", {substeps_key().spec()}};
  std::vector<const core::KeyGroup*> groups{
      &fem::fluid_key_group(), &fem::fluid_solver_key_group(), &fem::fluid_boundary_key_group(),
      &fem::fluid_output_key_group(), &coupled, &two_way_key_group(), &bed_key_group(),
      &recovery_key_group(),
      &tracking_key_group(),
      &injection_key_group(), &forces_key_group(), &history_key_group()};
  for (const core::KeyGroup* g : dem_key_groups()) groups.push_back(g);
  return groups;
}
}  // namespace

const RunType& coupled_run_type() {
  static const RunType type{"coupled",
                            "the fluid solved in time with the particles carried by it, one-way "
                            "(thesis Algorithm 5)",
                            compose, key_groups};
  return type;
}

}  // namespace riley::sim

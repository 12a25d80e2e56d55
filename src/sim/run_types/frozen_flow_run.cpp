// [simulation] type = "frozen_flow": particles tracked through a stored fluid solution on a mesh
// (thesis §4.6: the T-junction workflow — solve the flow once, then many particle runs), walls
// capturing the particles or, with particles.walls = "contact" and [dem], DEM contact walls.
// Stages: TrackedParticles (one particle step per loop step) → TrackingOutputs (fates.csv,
// particles.csv, particles.pvd) and, with [dem], DemRecords. Keys: docs/case-reference/coupling.md.
#include <fmt/format.h>

#include <cmath>

#include "core/log.hpp"
#include "coupling/mesh_boundaries.hpp"
#include "coupling/mesh_flow.hpp"
#include "coupling/particle_tracker.hpp"
#include "sim/cases/mesh_flow_case.hpp"
#include "sim/cases/particle_case.hpp"
#include "sim/cases/tracking_case.hpp"
#include "sim/outputs/dem_records.hpp"
#include "sim/outputs/tracking_outputs.hpp"
#include "sim/run_type_registry.hpp"
#include "sim/stages/particle_stages.hpp"

namespace riley::sim {

namespace {

using io::NumberRule;

std::unique_ptr<Simulation> compose(io::CaseFile& c, const RunContext& context) {
  const double start = c.number("time.start", 0.0, NumberRule::any(), "s");
  const double end = c.number("time.end", NumberRule::any(), "s");
  const double dt = c.number("time.step", NumberRule::positive(), "s");
  if (end <= start) c.fail("time.end", "must be later than time.start");
  const long step_count = static_cast<long>(std::ceil((end - start) / dt - 1e-9));

  particles::MreModel model;
  model.fluid.density = c.number("fluid.density", NumberRule::positive(), "kg/m^3");
  model.fluid.kinematic_viscosity = c.number("fluid.viscosity", NumberRule::positive(), "m^2/s");
  model.forces = read_forces(c);
  model.history = read_history(c, dt);

  auto run = std::make_unique<Simulation>(TimeLine{start, end, dt, step_count}, context);
  Simulation& sim = *run;
  const mesh::Mesh& mesh = sim.keep(std::make_unique<mesh::Mesh>(read_tracking_mesh(c)));
  const bool contact_walls = read_contact_walls(c);
  const auto& boundaries = sim.keep(std::make_unique<coupling::MeshBoundaries>(
      mesh, read_boundary_roles(c, contact_walls)));
  auto& flow = sim.keep(std::make_unique<coupling::MeshFlow>(mesh));
  flow.set_steady(read_flow_state(c, mesh, model));

  // The DEM contacts (if any) outlive the tracker that uses them.
  std::unique_ptr<DemCase>& dem = sim.keep(std::make_unique<std::unique_ptr<DemCase>>());
  auto& tracker = sim.keep(
      std::make_unique<coupling::ParticleTracker>(boundaries, flow, model, dt, start));
  dem = add_tracked_particles(c, tracker, boundaries, model, start, end, dt, contact_walls,
                              "frozen_flow");
  const TrackingOutputSettings outputs{c.integer("output.counts", 10, 0, 1'000'000'000),
                                       c.integer("output.vtp", 100, 0, 1'000'000'000)};
  c.reject_unknown_keys();

  core::info("riley: {} particles through a frozen flow on {} elements, {} steps of {} s",
             tracker.planned_count(), mesh.element_count(), step_count, dt);
  tracker.prepare();
  // Initial overlaps and a time step above the Hertz limit are refused before any output.
  if (dem) check_dem_start(*dem, tracker.integrator(), c, dt);

  auto& particles = sim.add<TrackedParticles>(Slot::particles, tracker);
  sim.write_resolved_case(c);
  sim.add<TrackingOutputs>(Slot::outputs, context.output_directory, outputs, particles);
  if (dem) sim.add<DemRecords>(Slot::outputs, context.output_directory, *dem, particles);
  sim.set_summary([&tracker, &particles](const RunReport& r) {
    const double wall = r.loop_seconds;  // the time loop (with its outputs), not the final write
    return std::vector<std::string>{
        fmt::format("riley: {}; time loop {:.3g} s wall, {:.3g} particle-steps/s",
                    fates_summary(tracker.counts()), wall,
                    wall > 0 ? particles.particle_steps() / wall : 0.0)};
  });
  return run;
}

}  // namespace

const RunType& frozen_flow_run_type() {
  static const RunType type{"frozen_flow",
                            "particles tracked through a stored (steady) flow on a mesh, with "
                            "inlets, outlets and walls (thesis §4.6)",
                            compose};
  return type;
}

}  // namespace riley::sim

// [simulation] type = "dem": a particle case (time, fluid, particles, forces, output) whose
// particles collide with each other and with walls ([dem], thesis App. A), integrated by the
// particle engine's semi-implicit Adams–Bashforth scheme (thesis Eq. A.2).
// Stages: AnalyticParticles (the contacts are the integrator's external forces) →
// ParticleOutputs (trajectories.csv with the spins, statistics.csv, particles.pvd) and
// DemRecords (dem.csv, fluxes.csv, impacts.h5, fluxes.h5, wear_<wall>.vtu).
#include <fmt/format.h>

#include "core/log.hpp"
#include "sim/case_schema.hpp"
#include "sim/cases/dem_case.hpp"
#include "sim/cases/particle_case.hpp"
#include "sim/outputs/dem_records.hpp"
#include "sim/outputs/particle_outputs.hpp"
#include "sim/run_type_registry.hpp"
#include "sim/stages/particle_stages.hpp"

namespace riley::sim {

namespace {

std::unique_ptr<Simulation> compose(io::CaseFile& c, const RunContext& context) {
  auto pc = std::make_unique<ParticleCase>(read_particle_case(c));
  std::unique_ptr<DemCase> dem_case = read_dem_case(c, pc->model);
  if (!dem_case) c.fail("dem", "a [simulation] type = \"dem\" case needs a [dem] table");
  reject_unused_keys(c, dem_run_type());

  auto run = std::make_unique<Simulation>(
      TimeLine{pc->start_time, pc->end_time, pc->time_step, pc->step_count}, context);
  Simulation& sim = *run;
  const ParticleCase& kept = sim.keep(std::move(pc));
  DemCase& dem = sim.keep(std::move(dem_case));
  auto& integrator = sim.keep(std::make_unique<particles::MreIntegrator>(
      *kept.flow, kept.model, kept.time_step, kept.start_time));
  std::vector<std::string> release_keys;
  for (std::size_t r = 0; r < kept.releases.size(); ++r) {
    integrator.add_release(kept.releases[r]);
    release_keys.push_back(release_positions_key(c, r));
  }
  set_dem_particles(dem, kept.releases, release_keys);
  integrator.set_external_forces(dem.model.get());
  integrator.prepare();
  check_dem_start(dem, integrator, c, kept.time_step);  // refuses before any output
  core::info("riley: {} particles, {} walls, {} flux surfaces; {} steps of {} s to t = {} s",
             integrator.particles().size(), dem.model->walls().size(), dem.fluxes.size(),
             kept.step_count, kept.time_step, kept.end_time);

  auto& particles = sim.add<AnalyticParticles>(Slot::particles, integrator);
  sim.write_resolved_case(c);
  sim.add<ParticleOutputs>(Slot::outputs, context.output_directory, kept.output,
                           TrajectoryColumns::motion_and_spin, particles);
  auto& records = sim.add<DemRecords>(Slot::outputs, context.output_directory, dem, particles,
                                      kept.output.steps);
  sim.set_summary([&integrator, &records, &dem](const RunReport& r) {
    const double wall = r.loop_seconds;
    return std::vector<std::string>{fmt::format(
        "riley: {} {} steps in {:.3g} s wall, {:.3g} contacts/s; {} impacts recorded ({} lost)",
        r.interrupted ? "interrupted after" : "done:", integrator.step_count(), wall,
        wall > 0 ? records.contact_steps() / wall : 0.0, dem.model->impacts().records().size(),
        dem.model->impacts().lost_impacts())};
  });
  return run;
}

std::vector<const core::KeyGroup*> key_groups() {
  std::vector<const core::KeyGroup*> groups{
      &fluid_properties_key_group(), &analytic_flow_key_group(), &particle_key_group(),
      &forces_key_group(),           &history_key_group(),       &particle_output_key_group()};
  for (const core::KeyGroup* g : dem_key_groups()) groups.push_back(g);
  return groups;
}
}  // namespace

const RunType& dem_run_type() {
  static const RunType type{
      "dem", "particles with DEM contacts and walls in an analytic flow (thesis App. A)", compose,
      key_groups};
  return type;
}

}  // namespace riley::sim

// [simulation] type = "particles": Maxey–Riley particles in an analytic flow (thesis Ch. 3).
// Stages: AnalyticParticles (one particle step per loop step) → ParticleOutputs
// (trajectories.csv, statistics.csv, particles.pvd; sim/outputs/particle_outputs.hpp).
// The applicability report of thesis Ch. 2 opens the run (`riley check` prints the same).
#include <fmt/format.h>

#include <cstdio>

#include "core/log.hpp"
#include "sim/case_schema.hpp"
#include "sim/cases/particle_case.hpp"
#include "sim/cases/validity_case.hpp"
#include "sim/outputs/particle_outputs.hpp"
#include "sim/run_type_registry.hpp"
#include "sim/stages/particle_stages.hpp"

namespace riley::sim {

namespace {

std::unique_ptr<Simulation> compose(io::CaseFile& c, const RunContext& context) {
  auto pc = std::make_unique<ParticleCase>(read_particle_case(c));
  const ValidityHints hints = read_validity_hints(c);
  reject_unused_keys(c, particles_run_type());
  if (!context.quiet) std::fputs(validity_text(assess_particle_case(*pc, hints)).c_str(), stderr);

  auto run = std::make_unique<Simulation>(
      TimeLine{pc->start_time, pc->end_time, pc->time_step, pc->step_count}, context);
  Simulation& sim = *run;
  const ParticleCase& kept = sim.keep(std::move(pc));
  auto& integrator = sim.keep(std::make_unique<particles::MreIntegrator>(
      *kept.flow, kept.model, kept.time_step, kept.start_time));
  std::size_t particle_count = 0;
  for (const particles::Release& r : kept.releases) {
    integrator.add_release(r);
    particle_count += r.positions.size();
  }
  // The initial state (the releases due at the start) is there before the first output.
  integrator.prepare();
  core::info("riley: {} particle{} in a {} flow, {} steps of {} s to t = {} s", particle_count,
             particle_count == 1 ? "" : "s", kept.flow->name(), kept.step_count, kept.time_step,
             kept.end_time);

  auto& particles = sim.add<AnalyticParticles>(Slot::particles, integrator);
  sim.write_resolved_case(c);
  sim.add<ParticleOutputs>(Slot::outputs, context.output_directory, kept.output,
                           TrajectoryColumns::motion, particles);
  sim.set_summary([&integrator, &particles, particle_count](const RunReport& r) {
    const double wall = r.loop_seconds;
    return std::vector<std::string>{fmt::format(
        "riley: {} {} steps ({} particle{}) in {:.3g} s wall, {:.3g} particle-steps/s; "
        "history state {} B/particle",
        r.interrupted ? "interrupted after" : "done:", integrator.step_count(), particle_count,
        particle_count == 1 ? "" : "s", wall, wall > 0 ? particles.particle_steps() / wall : 0.0,
        integrator.history_bytes_per_particle())};
  });
  return run;
}

std::vector<const core::KeyGroup*> key_groups() {
  return {&fluid_properties_key_group(), &analytic_flow_key_group(), &particle_key_group(),
          &forces_key_group(),           &history_key_group(),       &particle_output_key_group(),
          &validity_key_group()};
}
}  // namespace

const RunType& particles_run_type() {
  static const RunType type{"particles", "Maxey–Riley particles in an analytic flow (thesis Ch. 3)",
                            compose, key_groups};
  return type;
}

}  // namespace riley::sim

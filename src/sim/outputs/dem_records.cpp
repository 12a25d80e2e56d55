#include "sim/outputs/dem_records.hpp"

#include <fmt/format.h>

#include "core/sphere.hpp"
#include "dem/dem_output.hpp"

namespace riley::sim {

DemRecords::DemRecords(const std::filesystem::path& directory, DemCase& dem,
                       ParticleStage& particles, std::vector<long> extra_steps)
    : directory_(directory),
      dem_(dem),
      particles_(particles),
      due_{dem.summary_every, std::move(extra_steps)},
      summary_(directory / "dem.csv",
               "t,contacts,wall_contacts,kinetic_energy,elastic_energy,impacts,wall_impacts,"
               "neighbour_builds"),
      fluxes_(directory / "fluxes.csv", "t,surface,crossings_positive,crossings_negative,net") {
  particles.on_substep([this](const particles::MreIntegrator& m) {
    dem_.fluxes.observe(m.particles(), m.active_count(), m.time());
    contact_steps_ += static_cast<double>(dem_.model->contact_count());
    if (due_.due(m.step_count(), false)) write_summary_row();
  });
}

void DemRecords::start(const StepState&) {
  const particles::MreIntegrator& m = particles_.integrator();
  dem_.fluxes.observe(m.particles(), m.active_count(), m.time());
  if (due_.due(0, false)) write_summary_row();
}

void DemRecords::step(const StepState& state) {
  if (state.last && last_row_step_ != particles_.integrator().step_count()) write_summary_row();
}

void DemRecords::write_summary_row() {
  const particles::MreIntegrator& m = particles_.integrator();
  const particles::ParticleStore& s = m.particles();
  double kinetic = 0;
  for (std::size_t p = 0; p < m.active_count(); ++p) {
    // Translation and rotation, ½ m v² + ½ I ω² with I = (2/5) m a².
    const double a = s.radius[p];
    const double mass = core::sphere_mass(a, s.density[p]);
    const double v2 = s.vx[p] * s.vx[p] + s.vy[p] * s.vy[p] + s.vz[p] * s.vz[p];
    const double w2 =
        s.tracks_rotation() ? s.wx[p] * s.wx[p] + s.wy[p] * s.wy[p] + s.wz[p] * s.wz[p] : 0.0;
    kinetic += 0.5 * mass * v2 + 0.2 * mass * a * a * w2;
  }
  const dem::ContactModel& model = *dem_.model;
  summary_.field(m.time());
  summary_.field(static_cast<long long>(model.contact_count()));
  summary_.field(static_cast<long long>(model.wall_contact_count()));
  summary_.field(kinetic);
  summary_.field(model.elastic_energy());
  summary_.field(static_cast<long long>(model.impacts().records().size()));
  summary_.field(static_cast<long long>(model.wall_impact_count()));
  summary_.field(static_cast<long long>(model.neighbours().build_count()));
  summary_.end_row();
  summary_.commit();
  for (const dem::FluxSurface& f : dem_.fluxes.surfaces()) {
    fluxes_.field(m.time());
    fluxes_.field(f.name);
    fluxes_.field(static_cast<long long>(f.crossings_positive));
    fluxes_.field(static_cast<long long>(f.crossings_negative));
    fluxes_.field(static_cast<long long>(f.crossings_positive - f.crossings_negative));
    fluxes_.end_row();
  }
  fluxes_.commit();
  last_row_step_ = m.step_count();
}

void DemRecords::finish(const StepState&) {
  const dem::ContactModel& model = *dem_.model;
  std::vector<std::string> wall_names;
  for (const dem::Wall& wall : model.walls()) wall_names.push_back(wall.name);
  dem::write_impacts_hdf5(directory_ / "impacts.h5", model.impacts().records(),
                          static_cast<long>(model.impacts().analytic_count()),
                          model.impacts().lost_impacts(), wall_names);
  dem::write_fluxes_hdf5(directory_ / "fluxes.h5", dem_.fluxes.surfaces());
  const double t = particles_.integrator().time();
  for (std::size_t w = 0; w < model.walls().size(); ++w) {
    const dem::Wall& wall = model.walls()[w];
    if (wall.kind != dem::WallKind::triangles || !wall.record_wear) continue;
    dem::write_wear_vtu(directory_ / fmt::format("wear_{}.vtu", wall.name), *wall.surface,
                        dem::Placement(wall.motion, t), model.wear(static_cast<int>(w)));
  }
}

}  // namespace riley::sim

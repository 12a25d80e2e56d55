// The runner of [simulation] type = "dem": a particle case (time, fluid, particles, forces,
// output) whose particles collide with each other and with walls ([dem], thesis App. A),
// integrated by the particle engine's semi-implicit Adams–Bashforth scheme (thesis Eq. A.2).
// Outputs (in the output directory):
//   trajectories.csv   t,id,x,y,z,vx,vy,vz,wx,wy,wz (SI), every output.trajectories steps
//   (every series also at the steps of [output] times and at the last step)
//   dem.csv            t,contacts,wall_contacts,kinetic_energy,elastic_energy,impacts,
//                      wall_impacts,neighbour_builds, every dem.output.summary steps
//   fluxes.csv         t,surface,crossings_positive,crossings_negative,net (same steps)
//   particles.pvd      index of particles/particles_NNNNNNNN.vtp, every output.vtp steps
//   impacts.h5         impacts of the analytic particles (layout: src/dem/dem_output.hpp)
//   fluxes.h5          crossings of the flux surfaces (same)
//   wear_<wall>.vtu    impact wear of the triangulated walls with wear = true (Eq. A.3)
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "app/dem_case.hpp"
#include "app/runners.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "core/timer.hpp"
#include "dem/dem_output.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk_xml.hpp"

namespace riley::app {

namespace {

class DemOutputs {
 public:
  DemOutputs(const std::filesystem::path& dir, const ParticleOutputSettings& settings,
             const DemCase& dem)
      : dir_(dir),
        settings_(settings),
        dem_(dem),
        trajectories_(dir / "trajectories.csv", "t,id,x,y,z,vx,vy,vz,wx,wy,wz"),
        summary_(dir / "dem.csv",
                 "t,contacts,wall_contacts,kinetic_energy,elastic_energy,impacts,wall_impacts,"
                 "neighbour_builds"),
        fluxes_(dir / "fluxes.csv", "t,surface,crossings_positive,crossings_negative,net"),
        pvd_(dir / "particles.pvd") {
    std::filesystem::create_directories(dir / "particles");
  }

  void write(const particles::MreIntegrator& m, long step, bool last) {
    // [output] times add output steps to every series (as in the particle runner).
    const bool extra = std::binary_search(settings_.steps.begin(), settings_.steps.end(), step);
    auto due = [&](long every) { return last || extra || (every > 0 && step % every == 0); };
    if (due(settings_.trajectories_every)) write_trajectories(m);
    if (due(dem_.summary_every)) write_summary(m);
    if (due(settings_.vtp_every)) write_vtp(m, step);
    if (last) write_records(m);
  }

 private:
  void write_trajectories(const particles::MreIntegrator& m) {
    const particles::ParticleStore& s = m.particles();
    for (std::size_t p = 0; p < m.active_count(); ++p) {
      trajectories_.field(m.time());
      trajectories_.field(static_cast<long long>(s.id[p]));
      for (double v :
           {s.x[p], s.y[p], s.z[p], s.vx[p], s.vy[p], s.vz[p], s.wx[p], s.wy[p], s.wz[p]}) {
        trajectories_.field(v);
      }
      trajectories_.end_row();
    }
    trajectories_.commit();
  }

  void write_summary(const particles::MreIntegrator& m) {
    const particles::ParticleStore& s = m.particles();
    double kinetic = 0;
    for (std::size_t p = 0; p < m.active_count(); ++p) {
      const double a = s.radius[p];
      const double mass = s.density[p] * 4.0 / 3.0 * std::numbers::pi * a * a * a;
      kinetic += 0.5 * mass * (s.vx[p] * s.vx[p] + s.vy[p] * s.vy[p] + s.vz[p] * s.vz[p]) +
                 0.2 * mass * a * a * (s.wx[p] * s.wx[p] + s.wy[p] * s.wy[p] + s.wz[p] * s.wz[p]);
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
  }

  void write_vtp(const particles::MreIntegrator& m, long step) {
    const particles::ParticleStore& s = m.particles();
    const std::size_t n = m.active_count();
    io::PolyData data;
    std::vector<double> velocity, spin,
        radius(s.radius.begin(), s.radius.begin() + static_cast<std::ptrdiff_t>(n));
    std::vector<std::int64_t> id(s.id.begin(), s.id.begin() + static_cast<std::ptrdiff_t>(n));
    for (std::size_t p = 0; p < n; ++p) {
      data.points.insert(data.points.end(), {s.x[p], s.y[p], s.z[p]});
      velocity.insert(velocity.end(), {s.vx[p], s.vy[p], s.vz[p]});
      spin.insert(spin.end(), {s.wx[p], s.wy[p], s.wz[p]});
    }
    data.point_data.push_back({"id", 1, std::move(id)});
    data.point_data.push_back({"velocity", 3, std::move(velocity)});
    data.point_data.push_back({"angular_velocity", 3, std::move(spin)});
    data.point_data.push_back({"radius", 1, std::move(radius)});
    const auto file = dir_ / "particles" / fmt::format("particles_{:08d}.vtp", step);
    io::write_vtp(file, data);
    pvd_.add(m.time(), file);
  }

  void write_records(const particles::MreIntegrator& m) {
    const dem::ContactModel& model = *dem_.model;
    dem::write_impacts_hdf5(dir_ / "impacts.h5", model.impacts().records(),
                            static_cast<long>(model.impacts().analytic_count()),
                            model.impacts().lost_impacts(), dem_.wall_names);
    dem::write_fluxes_hdf5(dir_ / "fluxes.h5", dem_.fluxes.surfaces());
    for (std::size_t w = 0; w < model.walls().size(); ++w) {
      const dem::Wall& wall = model.walls()[w];
      if (wall.kind != dem::WallKind::triangles || !wall.record_wear) continue;
      dem::write_wear_vtu(dir_ / fmt::format("wear_{}.vtu", dem_.wall_names[w]), *wall.surface,
                          dem::Placement(wall.motion, m.time()), model.wear(static_cast<int>(w)));
    }
  }

  std::filesystem::path dir_;
  ParticleOutputSettings settings_;
  const DemCase& dem_;
  io::CsvSeries trajectories_, summary_, fluxes_;
  io::PvdSeries pvd_;
};

}  // namespace

int run_dem_case(io::CaseFile& c, const RunContext& context) {
  ParticleCase pc = read_particle_case(c);
  std::unique_ptr<DemCase> dem = read_dem_case(c, pc);
  if (!dem) c.fail("dem", "a [simulation] type = \"dem\" case needs a [dem] table");
  c.reject_unknown_keys();

  particles::MreIntegrator integrator(*pc.flow, pc.model, pc.time_step, pc.start_time);
  for (const particles::Release& r : pc.releases) integrator.add_release(r);
  attach_dem(*dem, integrator, pc);
  integrator.prepare();
  check_dem_start(*dem, integrator, c, pc.time_step);  // refuses before any output
  core::info("riley: {} particles, {} walls, {} flux surfaces; {} steps of {} s to t = {} s",
             integrator.particles().size(), dem->model->walls().size(), dem->fluxes.size(),
             pc.step_count, pc.time_step, pc.end_time);

  prepare_output(c, context);
  DemOutputs outputs(context.output_directory, pc.output, *dem);
  core::install_interrupt_handler();
  core::ProgressLine progress(pc.start_time, pc.end_time, !context.quiet);
  core::WallTimer timer;
  double contacts = 0;
  dem->fluxes.observe(integrator.particles(), integrator.active_count(), integrator.time());
  outputs.write(integrator, 0, false);
  integrator.run(std::numeric_limits<double>::infinity(), [&](const particles::MreIntegrator& m) {
    dem->fluxes.observe(m.particles(), m.active_count(), m.time());
    contacts += static_cast<double>(dem->model->contact_count());
    const bool done = m.step_count() >= pc.step_count;
    const bool interrupted = core::interrupt_requested();
    outputs.write(m, m.step_count(), done || interrupted);
    progress.update(m.time(), m.step_count());
    return !done && !interrupted;
  });
  progress.finish();
  const double wall = timer.seconds();
  core::info(
      "riley: {} {} steps in {:.3g} s wall, {:.3g} contacts/s; {} impacts recorded ({} lost)",
      core::interrupt_requested() ? "interrupted after" : "done:", integrator.step_count(), wall,
      wall > 0 ? contacts / wall : 0.0, dem->model->impacts().records().size(),
      dem->model->impacts().lost_impacts());
  core::info("riley: results in {}/", context.output_directory.string());
  if (core::interrupt_requested()) return 128 + core::interrupt_signal();
  return 0;
}

}  // namespace riley::app

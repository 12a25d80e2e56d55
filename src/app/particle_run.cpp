// The runner of [simulation] type = "particles": Maxey–Riley particles in an analytic flow.
// Outputs (all in the output directory):
//   trajectories.csv   t,id,x,y,z,vx,vy,vz (SI)
//   statistics.csv     t,count,mean_x,...  (one row per output step, see docs/user-guide.md)
//   particles.pvd      index of particles/particles_NNNNNN.vtp (binary VTK PolyData)
//   case.resolved.toml the case with every default filled in
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#if __has_include("app/check_command.hpp")
#include "app/check_command.hpp"
#define RILEY_HAS_CHECK 1
#endif
#include "app/particle_case.hpp"
#include "app/runners.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "core/timer.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk_xml.hpp"

namespace riley::app {

namespace {

class ParticleOutputs {
 public:
  ParticleOutputs(const std::filesystem::path& dir, const ParticleOutputSettings& settings)
      : settings_(settings),
        trajectories_(dir / "trajectories.csv", "t,id,x,y,z,vx,vy,vz"),
        statistics_(dir / "statistics.csv",
                    "t,count,mean_x,mean_y,mean_z,mean_vx,mean_vy,mean_vz,rms_speed,"
                    "kinetic_energy,mean_slip,max_slip,max_reynolds_particle"),
        pvd_(dir / "particles.pvd"),
        vtp_dir_(dir / "particles") {
    std::filesystem::create_directories(vtp_dir_);
  }

  // Writes what is due at `step` (`last`: the final state, always written).
  void write(const particles::MreIntegrator& m, long step, bool last) {
    const bool extra = std::binary_search(settings_.steps.begin(), settings_.steps.end(), step);
    auto due = [&](long every) { return last || extra || (every > 0 && step % every == 0); };
    if (step == last_written_) return;
    if (due(settings_.trajectories_every)) write_trajectories(m);
    if (due(settings_.statistics_every)) write_statistics(m);
    if (due(settings_.vtp_every)) write_vtp(m, step);
    if (last) last_written_ = step;
  }

 private:
  void write_trajectories(const particles::MreIntegrator& m) {
    const particles::ParticleStore& s = m.particles();
    const double t = m.time();
    for (std::size_t p = 0; p < m.active_count(); ++p) {
      trajectories_.field(t);
      trajectories_.field(static_cast<long long>(s.id[p]));
      for (double v : {s.x[p], s.y[p], s.z[p], s.vx[p], s.vy[p], s.vz[p]}) trajectories_.field(v);
      trajectories_.end_row();
    }
    trajectories_.commit();
  }

  void write_statistics(const particles::MreIntegrator& m) {
    const particles::ParticleStore& s = m.particles();
    const std::size_t n = m.active_count();
    const double t = m.time();
    Vec3 mean_x = Vec3::Zero(), mean_v = Vec3::Zero();
    double speed2 = 0, energy = 0, slip_sum = 0, slip_max = 0, re_max = 0;
    const double nu = m.model().fluid.kinematic_viscosity;
    for (std::size_t p = 0; p < n; ++p) {
      const Vec3 x(s.x[p], s.y[p], s.z[p]);
      const Vec3 v(s.vx[p], s.vy[p], s.vz[p]);
      mean_x += x;
      mean_v += v;
      speed2 += v.squaredNorm();
      const double mass = s.density[p] * 4.0 / 3.0 * M_PI * std::pow(s.radius[p], 3);
      energy += 0.5 * mass * v.squaredNorm();
      const double slip = (m.flow().sample(x, t).velocity - v).norm();
      slip_sum += slip;
      slip_max = std::max(slip_max, slip);
      re_max = std::max(re_max, s.radius[p] * slip / nu);  // Re_p = a|w|/ν (radius based)
    }
    const double count = std::max<double>(1.0, static_cast<double>(n));
    statistics_.field(t);
    statistics_.field(static_cast<long long>(n));
    for (int d = 0; d < 3; ++d) statistics_.field(mean_x[d] / count);
    for (int d = 0; d < 3; ++d) statistics_.field(mean_v[d] / count);
    statistics_.field(std::sqrt(speed2 / count));
    statistics_.field(energy);
    statistics_.field(slip_sum / count);
    statistics_.field(slip_max);
    statistics_.field(re_max);
    statistics_.end_row();
    statistics_.commit();
  }

  void write_vtp(const particles::MreIntegrator& m, long step) {
    const particles::ParticleStore& s = m.particles();
    const std::size_t n = m.active_count();
    io::PolyData data;
    data.points.resize(3 * n);
    std::vector<double> velocity(3 * n), radius(n), density(n);
    std::vector<std::int64_t> id(n);
    for (std::size_t p = 0; p < n; ++p) {
      data.points[3 * p] = s.x[p];
      data.points[3 * p + 1] = s.y[p];
      data.points[3 * p + 2] = s.z[p];
      velocity[3 * p] = s.vx[p];
      velocity[3 * p + 1] = s.vy[p];
      velocity[3 * p + 2] = s.vz[p];
      radius[p] = s.radius[p];
      density[p] = s.density[p];
      id[p] = s.id[p];
    }
    data.point_data.push_back({"id", 1, std::move(id)});
    data.point_data.push_back({"velocity", 3, std::move(velocity)});
    data.point_data.push_back({"radius", 1, std::move(radius)});
    data.point_data.push_back({"density", 1, std::move(density)});
    if (s.tracks_rotation()) {
      std::vector<double> spin(3 * n);
      for (std::size_t p = 0; p < n; ++p) {
        spin[3 * p] = s.wx[p];
        spin[3 * p + 1] = s.wy[p];
        spin[3 * p + 2] = s.wz[p];
      }
      data.point_data.push_back({"angular_velocity", 3, std::move(spin)});
    }
    const std::filesystem::path file = vtp_dir_ / fmt::format("particles_{:08d}.vtp", step);
    io::write_vtp(file, data);
    pvd_.add(m.time(), file);
  }

  ParticleOutputSettings settings_;
  io::CsvSeries trajectories_;
  io::CsvSeries statistics_;
  io::PvdSeries pvd_;
  std::filesystem::path vtp_dir_;
  long last_written_ = -1;
};

}  // namespace

int run_particle_case(io::CaseFile& c, const RunContext& context) {
  ParticleCase pc = read_particle_case(c);
#ifdef RILEY_HAS_CHECK
  const ValidityHints hints = read_validity_hints(c);
#endif
  c.reject_unknown_keys();
#ifdef RILEY_HAS_CHECK
  // The applicability report of thesis Ch. 2 (`riley check` prints the same).
  if (!context.quiet) std::fputs(validity_text(assess_particle_case(pc, hints)).c_str(), stderr);
#endif

  particles::MreIntegrator integrator(*pc.flow, pc.model, pc.time_step, pc.start_time);
  std::size_t particle_count = 0;
  for (const particles::Release& r : pc.releases) {
    integrator.add_release(r);
    particle_count += r.positions.size();
  }
  core::info("riley: {} particle{} in a {} flow, {} steps of {} s to t = {} s", particle_count,
             particle_count == 1 ? "" : "s", pc.flow->name(), pc.step_count, pc.time_step,
             pc.end_time);

  prepare_output(c, context);
  ParticleOutputs outputs(context.output_directory, pc.output);
  core::install_interrupt_handler();
  core::ProgressLine progress(pc.start_time, pc.end_time, !context.quiet);
  core::WallTimer timer;
  double particle_steps = 0;

  auto observe = [&](const particles::MreIntegrator& m) {
    particle_steps += static_cast<double>(m.active_count());
    const bool done = m.step_count() >= pc.step_count;
    const bool interrupted = core::interrupt_requested();
    outputs.write(m, m.step_count(), done || interrupted);
    progress.update(m.time(), m.step_count());
    return !done && !interrupted;
  };
  // The initial state (the releases due at the start) is written before the first step.
  integrator.prepare();
  outputs.write(integrator, 0, false);
  integrator.run(std::numeric_limits<double>::infinity(), observe);
  progress.finish();

  const double wall = timer.seconds();
  const long steps = integrator.step_count();
  core::info(
      "riley: {} {} steps ({} particle{}) in {:.3g} s wall, {:.3g} particle-steps/s; "
      "history state {} B/particle",
      core::interrupt_requested() ? "interrupted after" : "done:", steps, particle_count,
      particle_count == 1 ? "" : "s", wall, wall > 0 ? particle_steps / wall : 0.0,
      integrator.history_bytes_per_particle());
  core::info("riley: results in {}/", context.output_directory.string());
  if (core::interrupt_requested()) return 128 + core::interrupt_signal();
  return 0;
}

}  // namespace riley::app

#include "sim/outputs/particle_outputs.hpp"

#include <algorithm>
#include <cmath>

#include "core/sphere.hpp"

namespace riley::sim {

namespace {
const char* trajectory_header(TrajectoryColumns columns) {
  return columns == TrajectoryColumns::motion ? "t,id,x,y,z,vx,vy,vz"
                                              : "t,id,x,y,z,vx,vy,vz,wx,wy,wz";
}
}  // namespace

ParticleOutputs::ParticleOutputs(const std::filesystem::path& directory,
                                 const ParticleOutputSettings& settings, TrajectoryColumns columns,
                                 const ParticleStage& particles)
    : particles_(particles),
      columns_(columns),
      trajectories_due_{settings.trajectories_every, settings.steps},
      statistics_due_{settings.statistics_every, settings.steps},
      vtp_due_{settings.vtp_every, settings.steps},
      trajectories_(directory / "trajectories.csv", trajectory_header(columns)),
      statistics_(directory / "statistics.csv",
                  "t,count,mean_x,mean_y,mean_z,mean_vx,mean_vy,mean_vz,rms_speed,"
                  "kinetic_energy,mean_slip,max_slip,max_reynolds_particle"),
      vtp_(directory) {}

void ParticleOutputs::start(const StepState&) {
  write(0, false);
}

void ParticleOutputs::step(const StepState& state) {
  write(particles_.integrator().step_count(), state.last);
}

void ParticleOutputs::write(long step, bool last) {
  if (trajectories_due_.due(step, last)) write_trajectories();
  if (statistics_due_.due(step, last)) write_statistics();
  if (vtp_due_.due(step, last)) {
    const particles::MreIntegrator& m = particles_.integrator();
    vtp_.write(m.particles(), m.active_count(), ParticleSelection::released, m.time(), step);
  }
}

void ParticleOutputs::write_trajectories() {
  const particles::MreIntegrator& m = particles_.integrator();
  const particles::ParticleStore& s = m.particles();
  const double t = m.time();
  const bool spin = columns_ == TrajectoryColumns::motion_and_spin;
  for (std::size_t p = 0; p < m.active_count(); ++p) {
    trajectories_.field(t);
    trajectories_.field(static_cast<long long>(s.id[p]));
    for (double v : {s.x[p], s.y[p], s.z[p], s.vx[p], s.vy[p], s.vz[p]}) trajectories_.field(v);
    if (spin) {
      for (double w : {s.wx[p], s.wy[p], s.wz[p]}) trajectories_.field(w);
    }
    trajectories_.end_row();
  }
  trajectories_.commit();
}

void ParticleOutputs::write_statistics() {
  const particles::MreIntegrator& m = particles_.integrator();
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
    energy += 0.5 * core::sphere_mass(s.radius[p], s.density[p]) * v.squaredNorm();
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

}  // namespace riley::sim

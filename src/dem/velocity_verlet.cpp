#include "dem/velocity_verlet.hpp"

#include <exception>
#include <numbers>
#include <stdexcept>

namespace riley::dem {

VelocityVerlet::VelocityVerlet(particles::ExternalForces& forces, double time_step, Vec3 gravity,
                               double start_time)
    : forces_(forces), dt_(time_step), gravity_(gravity), start_time_(start_time) {
  if (!(time_step > 0)) throw std::invalid_argument("VelocityVerlet: time step must be positive");
}

void VelocityVerlet::add_particles(const std::vector<Vec3>& positions, double radius,
                                   double density, const Vec3& velocity,
                                   const Vec3& angular_velocity) {
  if (prepared_) throw std::logic_error("VelocityVerlet: add particles before the run");
  for (const Vec3& p : positions)
    pending_.push_back({p, velocity, angular_velocity, radius, density});
}

void VelocityVerlet::set_velocities(const std::vector<Vec3>& velocities) {
  if (velocities.size() != pending_.size()) {
    throw std::invalid_argument("VelocityVerlet::set_velocities: one velocity per particle");
  }
  for (std::size_t i = 0; i < velocities.size(); ++i) pending_[i].velocity = velocities[i];
  if (prepared_) {
    for (std::size_t i = 0; i < velocities.size(); ++i) {
      store_.vx[i] = velocities[i].x();
      store_.vy[i] = velocities[i].y();
      store_.vz[i] = velocities[i].z();
    }
  }
}

void VelocityVerlet::prepare() {
  if (prepared_) return;
  const std::size_t n = pending_.size();
  store_.resize(n, true, true);
  for (std::size_t i = 0; i < n; ++i) {
    const Pending& p = pending_[i];
    store_.x[i] = p.position.x();
    store_.y[i] = p.position.y();
    store_.z[i] = p.position.z();
    store_.vx[i] = p.velocity.x();
    store_.vy[i] = p.velocity.y();
    store_.vz[i] = p.velocity.z();
    store_.wx[i] = p.spin.x();
    store_.wy[i] = p.spin.y();
    store_.wz[i] = p.spin.z();
    store_.radius[i] = p.radius;
    store_.density[i] = p.density;
    store_.id[i] = static_cast<std::int64_t>(i);
  }
#pragma omp parallel if (n >= 2000)
  forces_.compute(store_, n, time());
  prepared_ = true;
}

double VelocityVerlet::kinetic_energy() const {
  double energy = 0;
  const particles::ParticleStore& s = store_;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double a = s.radius[i];
    const double m = s.density[i] * 4.0 / 3.0 * std::numbers::pi * a * a * a;
    const double spin2 = s.wx[i] * s.wx[i] + s.wy[i] * s.wy[i] + s.wz[i] * s.wz[i];
    energy += 0.5 * m * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]) +
              0.5 * 0.4 * m * a * a * spin2;
  }
  return energy;
}

void VelocityVerlet::run(long steps, const StepObserver& after_step) {
  prepare();
  const std::size_t n = store_.size();
  particles::ParticleStore& s = store_;
  const double half = 0.5 * dt_;
  const double gx = gravity_.x(), gy = gravity_.y(), gz = gravity_.z();
  bool stop = false;
  std::exception_ptr failure;
  const long last = step_ + steps;
  half_.resize(6 * n);
  // Half kick with the forces of time t: v += ½Δt (g + F/m), ω += ½Δt T/I.
  auto kick = [&](std::size_t i) {
    const double a = s.radius[i];
    const double m = s.density[i] * 4.0 / 3.0 * std::numbers::pi * a * a * a;
    const double hm = half / m;
    s.vx[i] += half * gx + hm * s.ext_fx[i];
    s.vy[i] += half * gy + hm * s.ext_fy[i];
    s.vz[i] += half * gz + hm * s.ext_fz[i];
    const double hi = half / (0.4 * m * a * a);
    s.wx[i] += hi * s.ext_tx[i];
    s.wy[i] += hi * s.ext_ty[i];
    s.wz[i] += hi * s.ext_tz[i];
  };
  // Small systems run on one thread: the barriers of a step would cost more than the work.
  const bool parallel = n >= 2000;
#pragma omp parallel if (parallel)
  {
    while (true) {
#pragma omp single
      stop = stop || step_ >= last;
      if (stop) break;
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        kick(i);
        s.x[i] += dt_ * s.vx[i];
        s.y[i] += dt_ * s.vy[i];
        s.z[i] += dt_ * s.vz[i];
        // The contact forces at t_{n+1} see the predicted velocities v_n + Δt a_n (second-order
        // damping and tangential increments); the half-step velocities are kept for the kick.
        half_[6 * i + 0] = s.vx[i];
        half_[6 * i + 1] = s.vy[i];
        half_[6 * i + 2] = s.vz[i];
        half_[6 * i + 3] = s.wx[i];
        half_[6 * i + 4] = s.wy[i];
        half_[6 * i + 5] = s.wz[i];
        kick(i);
      }
      const double t_new = start_time_ + static_cast<double>(step_ + 1) * dt_;
      try {
        forces_.compute(s, n, t_new);
      } catch (...) {
#pragma omp critical
        failure = std::current_exception();
      }
#pragma omp barrier
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        s.vx[i] = half_[6 * i + 0];
        s.vy[i] = half_[6 * i + 1];
        s.vz[i] = half_[6 * i + 2];
        s.wx[i] = half_[6 * i + 3];
        s.wy[i] = half_[6 * i + 4];
        s.wz[i] = half_[6 * i + 5];
        kick(i);
      }
#pragma omp single
      {
        ++step_;
        if (failure) {
          stop = true;
        } else {
          try {
            if (after_step && !after_step(*this)) stop = true;
          } catch (...) {
            failure = std::current_exception();
            stop = true;
          }
        }
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace riley::dem

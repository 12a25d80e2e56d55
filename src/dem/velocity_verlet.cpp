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

namespace {

// The arrays of the update loops as unaliased pointers, so that the loops vectorize (the
// compiler cannot prove that the store's vectors do not overlap).
struct UpdateArrays {
  double* __restrict x;
  double* __restrict y;
  double* __restrict z;
  double* __restrict vx;
  double* __restrict vy;
  double* __restrict vz;
  double* __restrict wx;
  double* __restrict wy;
  double* __restrict wz;
  const double* __restrict fx;
  const double* __restrict fy;
  const double* __restrict fz;
  const double* __restrict tx;
  const double* __restrict ty;
  const double* __restrict tz;
  const double* __restrict radius;
  const double* __restrict density;
  double* __restrict half[6];  // v_{n+½}, ω_{n+½}
};

}  // namespace

void VelocityVerlet::run(long steps, const StepObserver& after_step) {
  prepare();
  const std::size_t n = store_.size();
  particles::ParticleStore& s = store_;
  const double half = 0.5 * dt_;
  const double gx = half * gravity_.x(), gy = half * gravity_.y(), gz = half * gravity_.z();
  const double dt = dt_;
  bool stop = false;
  std::exception_ptr failure;
  const long last = step_ + steps;
  half_.resize(6 * n);
  const UpdateArrays u{s.x.data(),
                       s.y.data(),
                       s.z.data(),
                       s.vx.data(),
                       s.vy.data(),
                       s.vz.data(),
                       s.wx.data(),
                       s.wy.data(),
                       s.wz.data(),
                       s.ext_fx.data(),
                       s.ext_fy.data(),
                       s.ext_fz.data(),
                       s.ext_tx.data(),
                       s.ext_ty.data(),
                       s.ext_tz.data(),
                       s.radius.data(),
                       s.density.data(),
                       {half_.data(), half_.data() + n, half_.data() + 2 * n, half_.data() + 3 * n,
                        half_.data() + 4 * n, half_.data() + 5 * n}};
  // ½Δt/m and ½Δt/I of particle i, I = (2/5) m a².
  constexpr double kVolume = 4.0 / 3.0 * std::numbers::pi;
  // Small systems run on one thread: the barriers of a step would cost more than the work.
  const bool parallel = n >= 2000;
#pragma omp parallel if (parallel)
  {
    while (true) {
#pragma omp single
      stop = stop || step_ >= last;
      if (stop) break;
        // Half kick with the forces of time t, v += ½Δt (g + F/m), ω += ½Δt T/I; drift; then the
        // contact forces at t_{n+1} see the predicted velocities v_n + Δt a_n (second-order
        // damping and tangential increments); the half-step velocities are kept for the kick.
#pragma omp for simd schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        const double a = u.radius[i];
        const double m = u.density[i] * kVolume * a * a * a;
        const double hm = half / m, hi = half / (0.4 * m * a * a);
        const double kx = gx + hm * u.fx[i], ky = gy + hm * u.fy[i], kz = gz + hm * u.fz[i];
        const double vx = u.vx[i] + kx, vy = u.vy[i] + ky, vz = u.vz[i] + kz;
        const double wx = u.wx[i] + hi * u.tx[i], wy = u.wy[i] + hi * u.ty[i],
                     wz = u.wz[i] + hi * u.tz[i];
        u.x[i] += dt * vx;
        u.y[i] += dt * vy;
        u.z[i] += dt * vz;
        u.half[0][i] = vx;
        u.half[1][i] = vy;
        u.half[2][i] = vz;
        u.half[3][i] = wx;
        u.half[4][i] = wy;
        u.half[5][i] = wz;
        u.vx[i] = vx + kx;
        u.vy[i] = vy + ky;
        u.vz[i] = vz + kz;
        u.wx[i] = wx + hi * u.tx[i];
        u.wy[i] = wy + hi * u.ty[i];
        u.wz[i] = wz + hi * u.tz[i];
      }
      const double t_new = start_time_ + static_cast<double>(step_ + 1) * dt_;
      try {
        forces_.compute(s, n, t_new);
      } catch (...) {
#pragma omp critical
        failure = std::current_exception();
      }
#pragma omp barrier
      // The second half kick with the forces of t_{n+1}.
#pragma omp for simd schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        const double a = u.radius[i];
        const double m = u.density[i] * kVolume * a * a * a;
        const double hm = half / m, hi = half / (0.4 * m * a * a);
        u.vx[i] = u.half[0][i] + (gx + hm * u.fx[i]);
        u.vy[i] = u.half[1][i] + (gy + hm * u.fy[i]);
        u.vz[i] = u.half[2][i] + (gz + hm * u.fz[i]);
        u.wx[i] = u.half[3][i] + hi * u.tx[i];
        u.wy[i] = u.half[4][i] + hi * u.ty[i];
        u.wz[i] = u.half[5][i] + hi * u.tz[i];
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

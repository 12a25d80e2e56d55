#pragma once
// Velocity-Verlet integration of dry granular flow (the alternative to the Adams–Bashforth
// scheme of thesis Eq. A.2; Allen & Tildesley 1987 §3.2; the scheme of LIGGGHTS' nve/sphere):
//   v_{n+½} = v_n + ½ Δt F_n/m,        ω_{n+½} = ω_n + ½ Δt T_n/I,
//   x_{n+1} = x_n + Δt v_{n+½},
//   F_{n+1}, T_{n+1} from x_{n+1} and the predicted velocities v_n + Δt a_n, ω_n + Δt α_n
//   (the velocity-dependent contact forces, damping and tangential increments, then err by
//   O(Δt²) instead of the O(Δt) of v_{n+½}, which biases the restitution by ~1 % at 30 steps
//   per contact),
//   v_{n+1} = v_{n+½} + ½ Δt F_{n+1}/m, ω_{n+1} = ω_{n+½} + ½ Δt T_{n+1}/I,
// with F = m g + contact forces (any ExternalForces, normally dem::ContactModel), I = (2/5) m a².
// Second order, symplectic for conservative forces: with e = 1 and no friction the energy error
// stays bounded (tests/dem/test_energy.cpp).
#include <functional>
#include <vector>

#include "core/vec.hpp"
#include "particles/mre_integrator.hpp"
#include "particles/particle_store.hpp"

namespace riley::dem {

class VelocityVerlet {
 public:
  VelocityVerlet(particles::ExternalForces& forces, double time_step, Vec3 gravity,
                 double start_time = 0);

  // Adds particles (before the first step); ids are assigned consecutively from 0.
  void add_particles(const std::vector<Vec3>& positions, double radius, double density,
                     const Vec3& velocity = Vec3::Zero(),
                     const Vec3& angular_velocity = Vec3::Zero());
  // Per particle velocities (same order as added), for gases.
  void set_velocities(const std::vector<Vec3>& velocities);

  // Allocates the store and computes the forces at the start (called by run() if needed).
  void prepare();
  // Advances `steps` steps; after each one `after_step` (if set) is called by one thread with
  // the others waiting; returning false stops.
  using StepObserver = std::function<bool(const VelocityVerlet&)>;
  void run(long steps, const StepObserver& after_step = {});

  double time() const { return start_time_ + static_cast<double>(step_) * dt_; }
  long step_count() const { return step_; }
  double time_step() const { return dt_; }
  const particles::ParticleStore& particles() const { return store_; }
  particles::ParticleStore& particles() { return store_; }
  std::size_t count() const { return store_.size(); }
  double kinetic_energy() const;  // translational + rotational (J)

 private:
  particles::ExternalForces& forces_;
  double dt_;
  Vec3 gravity_;
  double start_time_;
  long step_ = 0;
  bool prepared_ = false;
  particles::ParticleStore store_;
  struct Pending {
    Vec3 position, velocity, spin;
    double radius, density;
  };
  std::vector<Pending> pending_;
  std::vector<double> half_;  // v_{n+½}, ω_{n+½} during a step (6 arrays of n: vx … ωz)
};

}  // namespace riley::dem

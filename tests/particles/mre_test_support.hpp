#pragma once
// Helpers for the particle-engine tests: run one release through the integrator and record the
// state of particle 0 at chosen times.
#include <functional>
#include <vector>

#include "flows/flow_field.hpp"
#include "flows/solid_body_rotation.hpp"
#include "history/kernel_table.hpp"
#include "particles/mre_integrator.hpp"

namespace riley::testing_support {

struct Sample {
  double t;
  Vec3 position;
  Vec3 velocity;
};

// Runs to `end_time`, recording particle 0 every `every` steps (and at the end).
inline std::vector<Sample> run_single(const flows::FlowField& flow,
                                      const particles::MreModel& model,
                                      const particles::Release& release, double dt, double end_time,
                                      long every = 0) {
  particles::MreIntegrator integrator(flow, model, dt);
  integrator.add_release(release);
  std::vector<Sample> samples;
  const long steps = std::lround(end_time / dt);
  auto record = [&](const particles::MreIntegrator& m) {
    const particles::ParticleStore& s = m.particles();
    samples.push_back({m.time(), Vec3(s.x[0], s.y[0], s.z[0]), Vec3(s.vx[0], s.vy[0], s.vz[0])});
  };
  integrator.prepare();
  record(integrator);
  integrator.run(end_time + 1.0, [&](const particles::MreIntegrator& m) {
    const bool last = m.step_count() >= steps;
    if (last || (every > 0 && m.step_count() % every == 0)) record(m);
    return !last;
  });
  return samples;
}

// The spiral of Candelier, Angilella & Souhar (2004), thesis §3.6.2: a heavy particle
// (a = 0.0134164 m, ρ_p = 1500 kg/m³) in water-like fluid (ρ_f = 1000 kg/m³, ν = 2e-4 m²/s)
// rotating at 1 rad/s about z, released at (1, 0, 0) with the fluid's velocity, no gravity,
// Stokes drag; history of order 2 with a 0.1 s window and the given tail kernel.
inline particles::MreModel candelier_model(history::Method method,
                                           const history::KernelTable& kernel) {
  particles::MreModel m;
  m.fluid.density = 1000.0;
  m.fluid.kinematic_viscosity = 2e-4;
  m.forces.gravity = Vec3::Zero();
  m.forces.drag = particles::DragLaw::of<particles::StokesDrag>();
  m.history.method = method;
  m.history.order = 2;
  m.history.window = 0.1;
  m.history.kernel = kernel;
  return m;
}

inline flows::SolidBodyRotationParameters candelier_rotation() {
  flows::SolidBodyRotationParameters rotation;
  rotation.angular_velocity = Vec3(0, 0, 1);
  return rotation;
}

inline particles::Release candelier_release() {
  particles::Release release;
  release.positions = {Vec3(1, 0, 0)};
  release.radius = 0.0134164;
  release.density = 1500.0;
  return release;
}

// Observed order of convergence from errors at step sizes h and h/2.
inline double observed_order(double error_coarse, double error_fine) {
  return std::log2(std::abs(error_coarse) / std::abs(error_fine));
}

}  // namespace riley::testing_support

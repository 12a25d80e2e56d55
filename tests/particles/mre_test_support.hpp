#pragma once
// Helpers for the particle-engine tests: run one release through the integrator and record the
// state of particle 0 at chosen times.
#include <functional>
#include <vector>

#include "flows/flow_field.hpp"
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

// Observed order of convergence from errors at step sizes h and h/2.
inline double observed_order(double error_coarse, double error_fine) {
  return std::log2(std::abs(error_coarse) / std::abs(error_fine));
}

}  // namespace riley::testing_support

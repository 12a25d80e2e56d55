#include "sim/stages/particle_stages.hpp"

namespace riley::sim {

void ParticleStage::after_substep(const particles::MreIntegrator& m, double integrated) {
  particle_steps_ += integrated;
  for (const SubstepObserver& observer : observers_) observer(m);
}

void AnalyticParticles::step(const StepState& state) {
  integrator_.run(state.time, [&](const particles::MreIntegrator& m) {
    after_substep(m, static_cast<double>(m.active_count()));
    return true;  // a step is always finished (an interrupt stops the loop after it)
  });
}

void TrackedParticles::step(const StepState& state) {
  tracker_.run(state.time, [&](const coupling::ParticleTracker& t) {
    after_substep(t.integrator(), static_cast<double>(t.counts().inside));
    return true;
  });
}

}  // namespace riley::sim

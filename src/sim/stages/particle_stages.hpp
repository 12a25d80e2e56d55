#pragma once
// The particles slot of the time loop: the particle substeps of one loop step (thesis Algorithm 5:
// the particles follow the fluid to tⁿ in N substeps; in a run without a fluid the loop step is
// the particle step). The Maxey–Riley forces, the history force and the DEM contacts (the
// integrator's external forces) are all inside a substep (particles::MreIntegrator).
//
// Outputs that are counted in particle steps (fates.csv every N particle steps, the DEM records)
// subscribe to the substeps with on_substep(); they are called after every particle step, in the
// order of subscription, by one thread.
#include <functional>
#include <vector>

#include "coupling/particle_tracker.hpp"
#include "particles/mre_integrator.hpp"
#include "sim/stage.hpp"

namespace riley::sim {

class ParticleStage : public Stage {
 public:
  using SubstepObserver = std::function<void(const particles::MreIntegrator&)>;

  std::string_view phase() const override { return "particles"; }
  void on_substep(SubstepObserver observer) { observers_.push_back(std::move(observer)); }

  virtual const particles::MreIntegrator& integrator() const = 0;
  // Particle-steps done (the sum over the steps of the particles integrated), for the summary.
  double particle_steps() const { return particle_steps_; }

 protected:
  void after_substep(const particles::MreIntegrator& m, double integrated);

 private:
  std::vector<SubstepObserver> observers_;
  double particle_steps_ = 0;
};

// Particles in an analytic flow ([simulation] type = "particles" and "dem"): one particle step
// per loop step.
class AnalyticParticles final : public ParticleStage {
 public:
  // The integrator must be prepared (MreIntegrator::prepare) and outlive the stage.
  explicit AnalyticParticles(particles::MreIntegrator& integrator) : integrator_(integrator) {}
  void step(const StepState& state) override;
  const particles::MreIntegrator& integrator() const override { return integrator_; }

 private:
  particles::MreIntegrator& integrator_;
};

// Particles in a flow on a mesh, with their fates at the boundaries ([simulation] type =
// "frozen_flow" and "coupled"): the particle steps up to the loop's time (the fluid time of a
// coupled run; one particle step in a frozen flow).
class TrackedParticles final : public ParticleStage {
 public:
  // The tracker must be prepared (ParticleTracker::prepare) and outlive the stage.
  explicit TrackedParticles(coupling::ParticleTracker& tracker) : tracker_(tracker) {}
  void step(const StepState& state) override;
  const particles::MreIntegrator& integrator() const override { return tracker_.integrator(); }
  const coupling::ParticleTracker& tracker() const { return tracker_; }

 private:
  coupling::ParticleTracker& tracker_;
};

}  // namespace riley::sim

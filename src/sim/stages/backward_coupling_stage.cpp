#include "sim/stages/backward_coupling_stage.hpp"

#include <algorithm>

namespace riley::sim {

BackwardCouplingStage::BackwardCouplingStage(coupling::BackwardCoupling& coupling,
                                             ParticleStage& particles, long back_coupling_every,
                                             long substeps, coupling::MeshFlow& flow,
                                             fem::FluidSolver& solver,
                                             fem::DragExchange drag_exchange)
    : coupling_(coupling),
      particles_(particles),
      every_(back_coupling_every),
      substeps_(substeps),
      flow_(flow),
      solver_(solver),
      drag_exchange_(drag_exchange) {
  // Between the ends of fluid steps: every N_back substeps, for the particles' α_f only
  // (thesis Algorithm 7, mod(n_substep, N_back) = 0; NOTES.md). The last substep of a fluid
  // step is projected by step(), after the particles slot.
  if (every_ < substeps_) {
    particles.on_substep([this](const particles::MreIntegrator& m) {
      ++substep_;
      if (substep_ % every_ == 0 && substep_ % substeps_ != 0) project(m);
    });
  }
}

void BackwardCouplingStage::project(const particles::MreIntegrator& integrator) {
  const coupling::BackwardCouplingReport& r =
      coupling_.update(integrator.particles(), integrator.active_count(), integrator.time());
  most_floored_ = std::max(most_floored_, r.floored_nodes);
  smallest_fraction_ = std::min(smallest_fraction_, r.smallest_fraction);
  flow_.set_fluid_fraction(coupling_.fluid_fraction(), coupling_.momentum_source(),
                           solver_.settings().rheology.density);
}

void BackwardCouplingStage::give_to_fluid() {
  solver_.set_fluid_fraction(coupling_.fluid_fraction(), coupling_.element_rate());
  solver_.set_momentum_source(coupling_.momentum_source());
  // The fluid's velocity now is the one the particles' last drag was computed with (u*).
  solver_.set_drag_coefficient(coupling_.drag_coefficient(), drag_exchange_);
}

void BackwardCouplingStage::start(const StepState&) {
  project(particles_.integrator());
  give_to_fluid();
}

// The same at the end of every fluid step's substeps.
void BackwardCouplingStage::step(const StepState& state) { start(state); }

}  // namespace riley::sim

#pragma once
// The backward_coupling slot of a two-way coupled run (thesis Algorithm 7,
// PERFORMBACKWARDCOUPLING): the particles' volume and drag projected onto the mesh
// (coupling::BackwardCoupling) every N_back particle substeps, and after the last substep of a
// fluid step given to
//   the fluid     α_f at the nodes, ∂α_f/∂t per element, the momentum source s (N/m³) and
//                 the drag coefficient K for its next step (fem::FluidSolver, volume-averaged
//                 form, Eqs. 4.131–4.132; K in τ₁ and, semi-implicit, in −K (u − u*));
//   the particles α_f at the nodes (coupling::MeshFlow), read by the dense drag laws.
// Projections between the ends of fluid steps (N_back < particles.substeps) update only the
// particles' α_f; they run inside the particle substeps and count in the particles phase.
#include "coupling/backward_coupling.hpp"
#include "coupling/mesh_flow.hpp"
#include "fem/fluid_solver.hpp"
#include "sim/stage.hpp"
#include "sim/stages/particle_stages.hpp"

namespace riley::sim {

class BackwardCouplingStage final : public Stage {
 public:
  // Everything passed must outlive the stage; the particles must record their drag
  // (ParticleTracker::set_record_drag). `back_coupling_every` is N_back, which divides
  // `substeps`, the particle substeps of a fluid step.
  BackwardCouplingStage(coupling::BackwardCoupling& coupling, ParticleStage& particles,
                        long back_coupling_every, long substeps, coupling::MeshFlow& flow,
                        fem::FluidSolver& solver, fem::DragExchange drag_exchange);
  std::string_view phase() const override { return "backward_coupling"; }
  // The initial particles: α_f and the source for the first fluid step (∂α_f/∂t = 0).
  void start(const StepState& state) override;
  void step(const StepState& state) override;

  const coupling::BackwardCoupling& coupling() const { return coupling_; }
  // The largest number of floored nodes of any projection, and the smallest 1 − α_p seen.
  std::size_t most_floored_nodes() const { return most_floored_; }
  double smallest_fraction() const { return smallest_fraction_; }

 private:
  void project(const particles::MreIntegrator& integrator);
  // The last projection to the fluid's next step.
  void give_to_fluid();

  coupling::BackwardCoupling& coupling_;
  const ParticleStage& particles_;
  long every_, substeps_;
  coupling::MeshFlow& flow_;
  fem::FluidSolver& solver_;
  fem::DragExchange drag_exchange_;
  long substep_ = 0;
  std::size_t most_floored_ = 0;
  double smallest_fraction_ = 1;
};

}  // namespace riley::sim

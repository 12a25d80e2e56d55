#pragma once
// The recovery slot of a coupled run (thesis §4.4–4.5, "updated fluid" of §4.5.2): after the
// fluid step to tⁿ, the nodal derivatives of uⁿ are recovered (flow.recovery), ∂u/∂t at the
// nodes is estimated by the second-order backward difference (coupling::VelocityRate), and the
// flow the particles see between tⁿ⁻¹ and tⁿ is set (coupling::MeshFlow, linear in time between
// the two recovered states).
// The start state: Du/Dt = u·∇u until the first fluid step gives ∂u/∂t at the start; then the
// particles released at the start are released again with it (MreIntegrator::
// restart_with_new_flow).
#include <memory>
#include <vector>

#include "coupling/mesh_flow.hpp"
#include "coupling/nodal_flow_state.hpp"
#include "coupling/particle_tracker.hpp"
#include "coupling/velocity_rate.hpp"
#include "fem/fluid_solver.hpp"
#include "recovery/recovery.hpp"
#include "sim/stage.hpp"

namespace riley::sim {

// The nodal velocities of the solver, 3 per node.
std::vector<double> nodal_velocity(const fem::FluidSolver& solver);

class FlowRecoveryStage final : public Stage {
 public:
  // Sets `flow` to the recovered start state (steady until the first step). Everything passed
  // must outlive the stage; `fluid_step` is the (constant) fluid step.
  FlowRecoveryStage(const fem::FluidSolver& solver, std::unique_ptr<recovery::Recovery> recovery,
                    bool with_laplacian, double fluid_step, coupling::MeshFlow& flow);
  std::string_view phase() const override { return "recovery"; }
  // The particles re-released with the start's acceleration after the first step.
  void set_tracker(coupling::ParticleTracker& tracker) { tracker_ = &tracker; }
  void step(const StepState& state) override;

 private:
  const fem::FluidSolver& solver_;
  std::unique_ptr<recovery::Recovery> recovery_;
  bool with_laplacian_;
  double fluid_step_;
  coupling::MeshFlow& flow_;
  coupling::ParticleTracker* tracker_ = nullptr;
  coupling::VelocityRate rate_;
  coupling::NodalFlowState start_state_;
};

}  // namespace riley::sim

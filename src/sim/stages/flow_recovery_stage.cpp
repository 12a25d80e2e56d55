#include "sim/stages/flow_recovery_stage.hpp"

namespace riley::sim {

std::vector<double> nodal_velocity(const fem::FluidSolver& solver) {
  const mesh::Mesh& mesh = solver.mesh();
  std::vector<double> u(3 * static_cast<std::size_t>(mesh.node_count()));
  for (mesh::Index n = 0; n < mesh.node_count(); ++n) {
    const Vec3 v = solver.velocity(n);
    for (int i = 0; i < 3; ++i) u[3 * static_cast<std::size_t>(n) + i] = v[i];
  }
  return u;
}

FlowRecoveryStage::FlowRecoveryStage(const fem::FluidSolver& solver,
                                     std::unique_ptr<recovery::Recovery> recovery,
                                     bool with_laplacian, double fluid_step,
                                     coupling::MeshFlow& flow)
    : solver_(solver),
      recovery_(std::move(recovery)),
      with_laplacian_(with_laplacian),
      fluid_step_(fluid_step),
      flow_(flow),
      rate_(nodal_velocity(solver)) {
  start_state_ = coupling::recover_flow_state(*recovery_, nodal_velocity(solver), solver.time(),
                                              with_laplacian_);
  flow_.set_steady(start_state_);
}

void FlowRecoveryStage::step(const StepState& state) {
  const std::vector<double> u = nodal_velocity(solver_);
  const std::span<const double> dudt = rate_.push(u, fluid_step_);
  coupling::NodalFlowState later =
      coupling::recover_flow_state(*recovery_, u, solver_.time(), with_laplacian_, dudt);
  if (state.step == 1) {
    const std::span<const double> start_rate = rate_.initial_rate();
    for (std::size_t i = 0; i < start_rate.size(); ++i)
      start_state_.material_derivative[i] += start_rate[i];
    flow_.set_interval(start_state_, later);
    start_state_ = {};  // the flow holds its own copy
    // The particles released at the start see the start's acceleration only now.
    if (tracker_ != nullptr) tracker_->restart_with_new_flow();
  } else {
    flow_.advance(later);
  }
}

}  // namespace riley::sim

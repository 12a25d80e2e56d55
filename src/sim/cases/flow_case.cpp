// [fluid.flow]: the analytic flow of a particle case; its keys are declared by each flow
// (flows/flow_kind.hpp, the registry) and documented in docs/case-reference.md.
#include "core/error.hpp"
#include "flows/flow_kind.hpp"
#include "sim/cases/particle_case.hpp"

namespace riley::sim {

const core::ChoiceKey& flow_type_key() {
  static const core::ChoiceKey key{"fluid.flow.type", core::names_of(flows::AnalyticFlows::names),
                                   std::string(flows::FlowKind{}.name()),
                                   "the analytic flow; each gives the velocity and its exact "
                                   "derivatives (∇u, ∂u/∂t, Du/Dt, Δu); its keys follow"};
  return key;
}

std::unique_ptr<flows::FlowField> read_flow(io::CaseFile& c,
                                            const particles::FluidProperties& fluid) {
  const auto kind = c.get_model<flows::AnalyticFlows>(flow_type_key(), "flow");
  const flows::FlowParameters parameters =
      flows::read_flow_parameters(kind, c, flows::FlowContext{fluid.kinematic_viscosity});
  try {
    return flows::make_flow(parameters);
  } catch (const core::InputError& e) {
    c.fail(flow_type_key().key, e.what());
  }
}

}  // namespace riley::sim

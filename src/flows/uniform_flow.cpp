#include "flows/uniform_flow.hpp"

#include <limits>

#include "flows/flow_point.hpp"
#include "flows/parameter_checks.hpp"

namespace riley::flows {

UniformFlow::UniformFlow(const UniformFlowParameters& parameters) : parameters_(parameters) {
  detail::require_finite(parameters.velocity, "uniform", "velocity");
  detail::require_positive(parameters.length_scale, "uniform", "length scale");
}

FlowSample UniformFlow::sample(const Vec3&, double) const {
  FlowSample s;
  s.velocity = parameters_.velocity;
  return s;
}

void UniformFlow::sample_block(std::size_t count, const double* x, const double* y, const double* z,
                               double, const FlowNeeds& needs, FlowBlock& out) const {
  const Vec3 u = parameters_.velocity;
  evaluate_block(count, x, y, z, needs, out, [=](double, double, double) {
    PointValues p = zero_point_values();
    for (int c = 0; c < 3; ++c) p.u[c] = u(c);
    return p;
  });
}

FlowScales UniformFlow::scales() const {
  const double velocity = parameters_.velocity.norm();
  const double length = parameters_.length_scale;
  const double time = velocity > 0 ? length / velocity : std::numeric_limits<double>::infinity();
  return {velocity, length, time};
}

namespace {
const UniformFlowParameters kDefaults{};
const core::VectorKey velocity_key{"fluid.flow.velocity", kDefaults.velocity,
                                   core::NumberRule::any(), "m/s",
                                   "(uniform) U₀ (zero: quiescent fluid)"};
const core::NumberKey length_key{"fluid.flow.length_scale", kDefaults.length_scale,
                                 core::NumberRule::positive(), "m",
                                 "(uniform) L, for the applicability report"};
}  // namespace

std::vector<core::KeySpec> UniformFlowParameters::keys() {
  return {velocity_key.spec(), length_key.spec()};
}

UniformFlowParameters UniformFlowParameters::read(core::CaseReader& c, const FlowContext&) {
  UniformFlowParameters p;
  p.velocity = c.get(velocity_key);
  p.length_scale = c.get(length_key);
  return p;
}

}  // namespace riley::flows

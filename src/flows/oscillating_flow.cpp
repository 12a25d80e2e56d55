#include "flows/oscillating_flow.hpp"

#include <cmath>

#include "flows/flow_point.hpp"
#include "flows/parameter_checks.hpp"

namespace riley::flows {

OscillatingFlow::OscillatingFlow(const OscillatingFlowParameters& parameters)
    : parameters_(parameters) {
  detail::require_finite(parameters.direction, "oscillating", "direction");
  detail::require_positive(parameters.direction.norm(), "oscillating", "|direction|");
  detail::require_finite(parameters.mean_velocity, "oscillating", "U0 (mean velocity)");
  detail::require_finite(parameters.amplitude, "oscillating", "U1 (amplitude)");
  detail::require_positive(parameters.angular_frequency, "oscillating", "ω (angular frequency)");
  detail::require_finite(parameters.phase, "oscillating", "φ (phase)");
  parameters_.direction.normalize();
}

FlowSample OscillatingFlow::sample(const Vec3&, double t) const {
  const auto& p = parameters_;
  const double phase = p.angular_frequency * t + p.phase;
  FlowSample s;
  s.velocity = p.direction * (p.mean_velocity + p.amplitude * std::sin(phase));
  s.time_derivative = p.direction * (p.amplitude * p.angular_frequency * std::cos(phase));
  s.material_derivative = s.time_derivative;
  return s;
}

void OscillatingFlow::sample_block(std::size_t count, const double* x, const double* y,
                                   const double* z, double t, const FlowNeeds& needs,
                                   FlowBlock& out) const {
  const FlowSample s = sample(Vec3::Zero(), t);  // the same at every point
  const Vec3 u = s.velocity, dudt = s.time_derivative;
  evaluate_block(count, x, y, z, needs, out, [=](double, double, double) {
    PointValues p = zero_point_values();
    for (int c = 0; c < 3; ++c) {
      p.u[c] = u(c);
      p.dudt[c] = dudt(c);
      p.du_dt[c] = dudt(c);
    }
    return p;
  });
}

double OscillatingFlow::kinematic_pressure(const Vec3& x, double t) const {
  const auto& p = parameters_;
  const double phase = p.angular_frequency * t + p.phase;
  return -x.dot(p.direction) * p.amplitude * p.angular_frequency * std::cos(phase);
}

FlowScales OscillatingFlow::scales() const {
  const auto& p = parameters_;
  const double velocity = std::abs(p.mean_velocity) + std::abs(p.amplitude);
  const double time = 1.0 / p.angular_frequency;
  return {velocity, velocity * time, time};
}

namespace {
const OscillatingFlowParameters kDefaults{};
const core::VectorKey direction_key{"fluid.flow.direction", kDefaults.direction,
                                    core::NumberRule::any(), "",
                                    "(oscillating) e (normalized, not zero)"};
const core::NumberKey mean_key{"fluid.flow.mean_velocity", kDefaults.mean_velocity,
                               core::NumberRule::any(), "m/s",
                               "(oscillating) U₀; u = e (U₀ + U₁ sin(ω t + φ))"};
const core::NumberKey amplitude_key{"fluid.flow.amplitude", kDefaults.amplitude,
                                    core::NumberRule::any(), "m/s", "(oscillating) U₁"};
const core::NumberKey frequency_key{"fluid.flow.angular_frequency", kDefaults.angular_frequency,
                                    core::NumberRule::positive(), "rad/s", "(oscillating) ω"};
const core::NumberKey phase_key{"fluid.flow.phase", kDefaults.phase, core::NumberRule::any(), "rad",
                                "(oscillating) φ"};
}  // namespace

std::vector<core::KeySpec> OscillatingFlowParameters::keys() {
  return {direction_key.spec(), mean_key.spec(), amplitude_key.spec(), frequency_key.spec(),
          phase_key.spec()};
}

OscillatingFlowParameters OscillatingFlowParameters::read(core::CaseReader& c, const FlowContext&) {
  OscillatingFlowParameters p;
  p.direction = c.get(direction_key);
  if (p.direction.norm() == 0) c.fail(direction_key.key, "must not be the zero vector");
  p.mean_velocity = c.get(mean_key);
  p.amplitude = c.get(amplitude_key);
  p.angular_frequency = c.get(frequency_key);
  p.phase = c.get(phase_key);
  return p;
}

}  // namespace riley::flows

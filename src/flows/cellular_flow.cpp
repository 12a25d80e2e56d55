#include "flows/cellular_flow.hpp"

#include <cmath>
#include <numbers>

#include "flows/four_vortex_cell.hpp"
#include "flows/parameter_checks.hpp"

namespace riley::flows {

CellularFlow::CellularFlow(const CellularFlowParameters& parameters) : parameters_(parameters) {
  detail::require_positive(parameters.velocity, "cellular", "U (velocity)");
  detail::require_positive(parameters.length, "cellular", "L (length)");
  detail::require_finite(parameters.modulation_amplitude, "cellular", "k (modulation amplitude)");
  detail::require_finite(parameters.modulation_frequency, "cellular", "ω (modulation frequency)");
}

CellularFlow::Amplitude CellularFlow::amplitude(double t) const {
  const auto& p = parameters_;
  const double angular_rate = p.modulation_frequency * p.velocity / p.length;  // ω U / L (1/s)
  const double phase = angular_rate * t;
  return {p.velocity * (1.0 + p.modulation_amplitude * std::sin(phase)),
          p.velocity * p.modulation_amplitude * angular_rate * std::cos(phase)};
}

FlowSample CellularFlow::sample(const Vec3& x, double t) const {
  const Amplitude a = amplitude(t);
  return to_sample(detail::four_vortex_cell(a.value, a.rate, 1.0 / parameters_.length, x(0), x(1)));
}

void CellularFlow::sample_block(std::size_t count, const double* x, const double* y,
                                const double* z, double t, const FlowNeeds& needs,
                                FlowBlock& out) const {
  const Amplitude a = amplitude(t);
  const double wavenumber = 1.0 / parameters_.length;
  evaluate_block(count, x, y, z, needs, out, [=](double px, double py, double) {
    return detail::four_vortex_cell(a.value, a.rate, wavenumber, px, py);
  });
}

Periodicity CellularFlow::periodicity() const {
  const double side = 2.0 * std::numbers::pi * parameters_.length;
  return {Vec3::Zero(), Vec3(side, side, 0.0)};
}

FlowScales CellularFlow::scales() const {
  return {parameters_.velocity, parameters_.length, parameters_.length / parameters_.velocity};
}

namespace {
const CellularFlowParameters kDefaults{};
const core::NumberKey velocity_key{"fluid.flow.velocity_scale", kDefaults.velocity,
                                   core::NumberRule::positive(), "m/s",
                                   "(cellular) U of thesis Eq. (3.73)"};
const core::NumberKey length_key{"fluid.flow.length_scale", kDefaults.length,
                                 core::NumberRule::positive(), "m",
                                 "(cellular) L; vortices of side πL, periodic box [0, 2πL)²"};
const core::NumberKey amplitude_key{
    "fluid.flow.amplitude", kDefaults.modulation_amplitude, core::NumberRule::any(), "",
    "(cellular) k: u = U(1 + k sin(ω U t/L))(sin(x/L)cos(y/L), −cos(x/L)sin(y/L), 0)"};
const core::NumberKey frequency_key{"fluid.flow.frequency", kDefaults.modulation_frequency,
                                    core::NumberRule::non_negative(), "",
                                    "(cellular) ω, in units of U/L"};
}  // namespace

std::vector<core::KeySpec> CellularFlowParameters::keys() {
  return {velocity_key.spec(), length_key.spec(), amplitude_key.spec(), frequency_key.spec()};
}

CellularFlowParameters CellularFlowParameters::read(core::CaseReader& c, const FlowContext&) {
  CellularFlowParameters p;
  p.velocity = c.get(velocity_key);
  p.length = c.get(length_key);
  p.modulation_amplitude = c.get(amplitude_key);
  p.modulation_frequency = c.get(frequency_key);
  return p;
}

}  // namespace riley::flows

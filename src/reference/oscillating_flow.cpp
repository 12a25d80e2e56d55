#include "reference/oscillating_flow.hpp"

#include <cmath>

#include "core/error.hpp"

namespace riley::reference {
namespace {

using Complex = std::complex<double>;
constexpr const char* where = "reference::OscillatingFlowParameters";

MaxeyRileyCoefficients checked_coefficients(const OscillatingFlowParameters& p,
                                            BassetHistory history) {
  if (!(p.angular_frequency > 0.0) || !std::isfinite(p.angular_frequency)) {
    throw core::InputError(where, "the angular frequency must be a positive finite number (rad/s)");
  }
  if (!std::isfinite(p.phase) || !p.amplitude.allFinite() || !p.initial_velocity.allFinite() ||
      !p.initial_position.allFinite()) {
    throw core::InputError(where, "phase, amplitude, initial position and velocity must be finite");
  }
  return maxey_riley_coefficients(
      {p.radius, p.particle_density, p.fluid_density, p.kinematic_viscosity}, history, where);
}

ComplexPolynomial characteristic_polynomial(const MaxeyRileyCoefficients& c) {
  return ComplexPolynomial{Complex(c.drag), Complex(c.history_sqrt_s), Complex(c.effective_mass)};
}

// Q(q) (q⁴ + ω²).
ComplexPolynomial forced_denominator(const MaxeyRileyCoefficients& c, double omega) {
  return characteristic_polynomial(c) *
         ComplexPolynomial{Complex(omega * omega), 0.0, 0.0, 0.0, Complex(1.0)};
}

// [(3/2) m_f q² + b q + k](ω cos φ + q² sin φ) − (3/2) m_f sin φ (q⁴ + ω²): the q⁴ terms cancel.
ComplexPolynomial forced_numerator(const MaxeyRileyCoefficients& c, double omega, double phase) {
  const double added = 1.5 * c.fluid_mass;
  const double cos_phi = std::cos(phase), sin_phi = std::sin(phase);
  const double b = c.history_sqrt_s, k = c.drag;
  return ComplexPolynomial{k * omega * cos_phi - added * omega * omega * sin_phi,
                           b * omega * cos_phi, added * omega * cos_phi + k * sin_phi, b * sin_phi};
}

}  // namespace

Vec3 oscillating_fluid_velocity(const OscillatingFlowParameters& parameters, double t) {
  return parameters.amplitude * std::sin(parameters.angular_frequency * t + parameters.phase);
}

OscillatingFlowSolution::OscillatingFlowSolution(const OscillatingFlowParameters& parameters,
                                                 BassetHistory history)
    : parameters_(parameters),
      coefficients_(checked_coefficients(parameters, history)),
      release_velocity_(characteristic_polynomial(coefficients_),
                        {ComplexPolynomial{Complex(coefficients_.effective_mass)}}),
      flow_velocity_(
          forced_denominator(coefficients_, parameters.angular_frequency),
          {forced_numerator(coefficients_, parameters.angular_frequency, parameters.phase)}),
      release_displacement_(release_velocity_.antiderivative()),
      flow_displacement_(flow_velocity_.antiderivative()),
      release_acceleration_(release_velocity_.derivative()),
      flow_acceleration_(flow_velocity_.derivative()) {
  const double omega = parameters.angular_frequency;
  const Complex s(0.0, omega);
  const Complex root_s = std::sqrt(omega / 2.0) * Complex(1.0, 1.0);  // √(iω), principal branch
  const auto& c = coefficients_;
  response_factor_ = (1.5 * c.fluid_mass * s + c.history_sqrt_s * root_s + c.drag) /
                     (c.effective_mass * s + c.history_sqrt_s * root_s + c.drag);
}

Vec3 OscillatingFlowSolution::position(double t) const {
  return parameters_.initial_position +
         release_displacement_.inverse(t).real() * parameters_.initial_velocity +
         flow_displacement_.inverse(t).real() * parameters_.amplitude;
}

Vec3 OscillatingFlowSolution::velocity(double t) const {
  return release_velocity_.inverse(t).real() * parameters_.initial_velocity +
         flow_velocity_.inverse(t).real() * parameters_.amplitude;
}

Vec3 OscillatingFlowSolution::acceleration(double t) const {
  return release_acceleration_.inverse(t).real() * parameters_.initial_velocity +
         flow_acceleration_.inverse(t).real() * parameters_.amplitude;
}

Vec3 OscillatingFlowSolution::periodic_velocity(double t) const {
  const double phase = parameters_.angular_frequency * t + parameters_.phase;
  return (response_factor_ * std::polar(1.0, phase)).imag() * parameters_.amplitude;
}

Vec3 OscillatingFlowSolution::periodic_acceleration(double t) const {
  const double omega = parameters_.angular_frequency;
  const double phase = omega * t + parameters_.phase;
  return (Complex(0.0, omega) * response_factor_ * std::polar(1.0, phase)).imag() *
         parameters_.amplitude;
}

Vec3 oscillating_flow_position(const OscillatingFlowParameters& parameters, double t,
                               BassetHistory history) {
  return OscillatingFlowSolution(parameters, history).position(t);
}

Vec3 oscillating_flow_velocity(const OscillatingFlowParameters& parameters, double t,
                               BassetHistory history) {
  return OscillatingFlowSolution(parameters, history).velocity(t);
}

}  // namespace riley::reference

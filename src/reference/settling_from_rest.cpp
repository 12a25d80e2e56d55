#include "reference/settling_from_rest.hpp"

#include <cmath>

namespace riley::reference {
namespace {

constexpr const char* where = "reference::SettlingParameters";

SphereInFluid sphere_of(const SettlingParameters& p) {
  return {p.radius, p.particle_density, p.fluid_density, p.kinematic_viscosity};
}

// Q(q) = M q² + b q + k.
ComplexPolynomial characteristic_polynomial(const MaxeyRileyCoefficients& c) {
  return ComplexPolynomial{{c.drag, 0.0}, {c.history_sqrt_s, 0.0}, {c.effective_mass, 0.0}};
}

}  // namespace

SettlingSolution::SettlingSolution(const SettlingParameters& parameters, BassetHistory history)
    : parameters_(parameters),
      coefficients_(maxey_riley_coefficients(sphere_of(parameters), history, where)),
      terminal_velocity_((coefficients_.particle_mass - coefficients_.fluid_mass) /
                         coefficients_.drag * parameters.gravity),
      impulse_velocity_(characteristic_polynomial(coefficients_),
                        {ComplexPolynomial{{coefficients_.effective_mass, 0.0}}}),
      gravity_velocity_(characteristic_polynomial(coefficients_),
                        {ComplexPolynomial{}, ComplexPolynomial{{coefficients_.drag, 0.0}}}),
      impulse_displacement_(impulse_velocity_.antiderivative()),
      gravity_displacement_(gravity_velocity_.antiderivative()),
      impulse_acceleration_(impulse_velocity_.derivative()),
      gravity_acceleration_(gravity_velocity_.derivative()) {}

Vec3 SettlingSolution::position(double t) const {
  return parameters_.initial_position +
         impulse_displacement_.inverse(t).real() * parameters_.initial_velocity +
         gravity_displacement_.inverse(t).real() * terminal_velocity_;
}

Vec3 SettlingSolution::velocity(double t) const {
  return impulse_velocity_.inverse(t).real() * parameters_.initial_velocity +
         gravity_velocity_.inverse(t).real() * terminal_velocity_;
}

Vec3 SettlingSolution::acceleration(double t) const {
  return impulse_acceleration_.inverse(t).real() * parameters_.initial_velocity +
         gravity_acceleration_.inverse(t).real() * terminal_velocity_;
}

Vec3 settling_position(const SettlingParameters& parameters, double t, BassetHistory history) {
  return SettlingSolution(parameters, history).position(t);
}

Vec3 settling_velocity(const SettlingParameters& parameters, double t, BassetHistory history) {
  return SettlingSolution(parameters, history).velocity(t);
}

Vec3 settling_velocity_without_history_closed_form(const SettlingParameters& parameters, double t) {
  const auto c = maxey_riley_coefficients(sphere_of(parameters), BassetHistory::neglected, where);
  const Vec3 terminal = (c.particle_mass - c.fluid_mass) / c.drag * parameters.gravity;
  return terminal + (parameters.initial_velocity - terminal) * std::exp(-t / c.response_time());
}

}  // namespace riley::reference

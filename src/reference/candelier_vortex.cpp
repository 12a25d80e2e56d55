#include "reference/candelier_vortex.hpp"

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace riley::reference {
namespace {

using Complex = std::complex<double>;
constexpr const char* where = "reference::CandelierParameters";
const Complex I(0.0, 1.0);

SphereInFluid sphere_of(const CandelierParameters& p) {
  return {p.radius, p.particle_density, p.fluid_density, p.kinematic_viscosity};
}

MaxeyRileyCoefficients checked_coefficients(const CandelierParameters& p, BassetHistory history) {
  if (!std::isfinite(p.rotation_rate) || !std::isfinite(p.axial_gravity) ||
      !p.initial_position.allFinite() || (p.initial_velocity && !p.initial_velocity->allFinite())) {
    throw core::InputError(where,
                           "rotation rate, gravity, initial position and velocity must be finite");
  }
  return maxey_riley_coefficients(sphere_of(p), history, where);
}

Complex planar(const Vec3& v) {
  return {v.x(), v.y()};
}

// The axial motion is rectilinear settling (or an impulsive start) along e_z.
SettlingParameters axial_settling(const CandelierParameters& p) {
  SettlingParameters axial;
  axial.radius = p.radius;
  axial.particle_density = p.particle_density;
  axial.fluid_density = p.fluid_density;
  axial.kinematic_viscosity = p.kinematic_viscosity;
  axial.gravity = Vec3(0.0, 0.0, p.axial_gravity);
  axial.initial_position = Vec3(0.0, 0.0, p.initial_position.z());
  axial.initial_velocity = Vec3(0.0, 0.0, p.initial_velocity ? p.initial_velocity->z() : 0.0);
  return axial;
}

// V0 = dZ/dt at t = 0: the given initial velocity, or the fluid's u = iΩZ0.
Complex initial_planar_velocity(const CandelierParameters& p) {
  return p.initial_velocity ? planar(*p.initial_velocity)
                            : I * p.rotation_rate * planar(p.initial_position);
}

// P(q) = M q⁴ + b q³ + k q² − iΩ b q + (3/2) m_f Ω² − iΩ k.
ComplexPolynomial characteristic_polynomial(const MaxeyRileyCoefficients& c, double omega) {
  const double M = c.effective_mass, k = c.drag, b = c.history_sqrt_s;
  return ComplexPolynomial{1.5 * c.fluid_mass * omega * omega - I * omega * k, -I * omega * b,
                           Complex(k), Complex(b), Complex(M)};
}

// N(q) = M Z0 q² + b Z0 q + M V0 + k Z0.
ComplexPolynomial position_numerator(const MaxeyRileyCoefficients& c, Complex Z0, Complex V0) {
  const double M = c.effective_mass, k = c.drag, b = c.history_sqrt_s;
  return ComplexPolynomial{M * V0 + k * Z0, b * Z0, M * Z0};
}

}  // namespace

CandelierSolution::CandelierSolution(const CandelierParameters& parameters, BassetHistory history)
    : parameters_(parameters),
      coefficients_(checked_coefficients(parameters, history)),
      initial_position_(planar(parameters.initial_position)),
      position_(characteristic_polynomial(coefficients_, parameters.rotation_rate),
                {position_numerator(coefficients_, initial_position_,
                                    initial_planar_velocity(parameters))}),
      velocity_(position_.derivative()),
      acceleration_(velocity_.derivative()),
      axial_(axial_settling(parameters), history) {
  // The long-time spiral: the root q* with Re q* > 0 whose exponent q*² has the largest real part.
  // (With Re q < 0, exp(q² t) erfc(−q √t) decays algebraically whatever Re q² is.)
  const ComplexPolynomial slope = position_.denominator().derivative();
  bool found = false;
  for (const Complex& q : position_.roots()) {
    if (q.real() > 0.0 && (!found || (q * q).real() > growth_exponent_.real())) {
      growth_exponent_ = q * q;
      asymptotic_amplitude_ = 2.0 * position_.numerators()[0](q) / slope(q) * q;
      found = true;
    }
  }
}

Complex CandelierSolution::planar_position(double t) const {
  return position_.inverse(t);
}
Complex CandelierSolution::planar_velocity(double t) const {
  return velocity_.inverse(t);
}
Complex CandelierSolution::planar_acceleration(double t) const {
  return acceleration_.inverse(t);
}

Vec3 CandelierSolution::position(double t) const {
  const Complex Z = planar_position(t);
  return {Z.real(), Z.imag(), axial_.position(t).z()};
}

Vec3 CandelierSolution::velocity(double t) const {
  const Complex V = planar_velocity(t);
  return {V.real(), V.imag(), axial_.velocity(t).z()};
}

Vec3 CandelierSolution::acceleration(double t) const {
  const Complex A = planar_acceleration(t);
  return {A.real(), A.imag(), axial_.acceleration(t).z()};
}

Vec3 candelier_position(const CandelierParameters& parameters, double t, BassetHistory history) {
  return CandelierSolution(parameters, history).position(t);
}

Vec3 candelier_velocity(const CandelierParameters& parameters, double t, BassetHistory history) {
  return CandelierSolution(parameters, history).velocity(t);
}

Complex candelier_position_without_history_closed_form(const CandelierParameters& parameters,
                                                       double t) {
  const auto c = checked_coefficients(parameters, BassetHistory::neglected);
  const double omega = parameters.rotation_rate;
  const double M = c.effective_mass, k = c.drag;
  const Complex Z0 = planar(parameters.initial_position);
  const Complex V0 = initial_planar_velocity(parameters);
  // Roots of M s² + k s + c0, c0 = (3/2) m_f Ω² − iΩk.
  const Complex c0 = 1.5 * c.fluid_mass * omega * omega - I * omega * k;
  const Complex discriminant = std::sqrt(k * k - 4.0 * M * c0);
  // Numerically stable pair: s1 = (−k − sign·√D)/(2M), s2 = c0/(M s1).
  const Complex sum =
      -k - (std::real(std::conj(Complex(k)) * discriminant) >= 0.0 ? discriminant : -discriminant);
  const Complex s1 = sum / (2.0 * M);
  const Complex s2 = c0 / (M * s1);
  const auto amplitude = [&](Complex si, Complex sj) {
    return (M * (si * Z0 + V0) + k * Z0) / (M * (si - sj));
  };
  return amplitude(s1, s2) * std::exp(s1 * t) + amplitude(s2, s1) * std::exp(s2 * t);
}

}  // namespace riley::reference

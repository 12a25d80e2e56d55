#pragma once
// Residual of the Maxey–Riley equation (thesis Eq. 2.1) for a closed-form motion, evaluated
// directly in the time domain: an independent check of every Laplace-domain derivation.
//
//   R(t) = M a(t) − (3/2) m_f Du/Dt − k g(t) − C_B [ g(0)/√t + ∫_0^t g'(τ)/√(t−τ) dτ ] − F_ext,
//
// where g = u − v is the slip; d/dt ∫_0^t g(τ)/√(t−τ) dτ = g(0)/√t + ∫_0^t g'(τ)/√(t−τ) dτ.
// The integral is computed as 2 ∫_0^{√t} g'(t − σ²) dσ by tanh–sinh quadrature (g' may be
// ∝ τ^(−1/2) at τ → 0 when the particle is released with a slip).
#include <algorithm>
#include <cmath>
#include <complex>

#include "reference/sphere_in_fluid.hpp"
#include "tanh_sinh.hpp"

namespace riley::reference::testing {

struct ResidualTerms {
  std::complex<double> residual;
  double largest_term = 0.0;  // the largest magnitude among the terms: the scale of R
  double relative() const { return std::abs(residual) / largest_term; }
};

// slip(τ) = g(τ), slip_rate(τ) = g'(τ) (τ > 0), fluid_acceleration = Du/Dt at t, external = F_ext.
template <class Slip, class SlipRate>
ResidualTerms mre_residual(const MaxeyRileyCoefficients& c, double t,
                           std::complex<double> particle_acceleration,
                           std::complex<double> fluid_acceleration, Slip&& slip,
                           SlipRate&& slip_rate, std::complex<double> external_force) {
  const double root_t = std::sqrt(t);
  // t − σ² = (√t − σ)(√t + σ), with √t − σ = `right` from the quadrature (no cancellation).
  const auto integrand = [&](double sigma, double right) {
    return slip_rate(right * (root_t + sigma));
  };
  const std::complex<double> memory = slip(0.0) / root_t + 2.0 * tanh_sinh(integrand, root_t);
  const std::complex<double> inertia = c.effective_mass * particle_acceleration;
  const std::complex<double> pressure_and_added_mass = 1.5 * c.fluid_mass * fluid_acceleration;
  const std::complex<double> drag = c.drag * slip(t);
  const std::complex<double> history = c.history * memory;
  ResidualTerms terms;
  terms.residual = inertia - pressure_and_added_mass - drag - history - external_force;
  terms.largest_term = std::max({std::abs(inertia), std::abs(pressure_and_added_mass),
                                 std::abs(drag), std::abs(history), std::abs(external_force)});
  return terms;
}

}  // namespace riley::reference::testing

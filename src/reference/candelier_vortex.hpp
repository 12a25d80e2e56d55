#pragma once
// Candelier, Angilella & Souhar (2004), "On the effect of the Boussinesq–Basset force on the
// radial migration of a Stokes particle in a vortex", Phys. Fluids 16, 1765–1776: a sphere in a
// fluid in solid-body rotation u = Ω e_z × x, the second benchmark of the thesis (§3.6.2, after
// Daitche 2013).
//
// In the plane, with Z = x + i y: u = iΩZ and Du/Dt = −Ω²Z, and the Maxey–Riley equation
// (sphere_in_fluid.hpp) is linear,
//   M dV/dt = −(3/2) m_f Ω² Z + k (iΩZ − V) + C_B d/dt ∫_0^t (iΩZ − V)/√(t−τ) dτ,  V = dZ/dt.
// Its Laplace transform, q = √s, is Ẑ(s) = N(q)/P(q) with
//   P(q) = M q⁴ + b q³ + k q² − iΩ b q + (3/2) m_f Ω² − iΩ k,
//   N(q) = M Z0 q² + b Z0 q + M V0 + k Z0,           b = C_B √π,
// whose inverse is Z(t) = Σ_i N(q_i)/P'(q_i) q_i exp(q_i² t) erfc(−q_i √t) over the four roots q_i
// of P (sqrt_rational_transform.hpp); this is the form of the solution of Candelier et al., here in
// dimensional variables. Without history (b = 0) P is a quadratic in s = q² and Z(t) is a sum of
// two exponentials (candelier_position_without_history_closed_form).
// At long times Z(t) → 2 c* q* exp(λ t), λ = q*², q* the root with Re q* > 0 (the only one for
// these parameters): the spiral grows like exp(Re λ t), λ being the root of Candelier et al.'s
// characteristic equation P(√λ) = 0 on the principal branch.
//
// Along the axis the fluid is at rest: with gravity along e_z the particle settles as in
// settling_from_rest.hpp (Candelier's particle "sediments under gravity", thesis §3.6.2).
#include <complex>
#include <optional>

#include "core/vec.hpp"
#include "reference/settling_from_rest.hpp"
#include "reference/sphere_in_fluid.hpp"
#include "reference/sqrt_rational_transform.hpp"

namespace riley::reference {

// Defaults: the Riley example (examples/candelier), the parameters of Daitche (2013) and thesis
// §3.6.2: density ratio R = 2ρ_f/(ρ_f + 2ρ_p) = 1/2, a²Ω/ν = 0.9 (a = √1.8e-4 m to 6 digits).
struct CandelierParameters {
  double radius = 0.0134164;          // a (m)
  double particle_density = 1500.0;   // ρ_p (kg/m³)
  double fluid_density = 1000.0;      // ρ_f (kg/m³)
  double kinematic_viscosity = 2e-4;  // ν (m²/s)
  double rotation_rate = 1.0;         // Ω (rad/s); u = Ω e_z × x
  Vec3 initial_position{1.0, 0.0, 0.0};
  // v(0); unset: the fluid velocity at x0 (released with the fluid, as in Daitche 2013).
  std::optional<Vec3> initial_velocity;
  double axial_gravity = 0.0;  // g_z (m/s²), gravity along the rotation axis
};

class CandelierSolution {
 public:
  CandelierSolution(const CandelierParameters& parameters, BassetHistory history);

  Vec3 position(double t) const;
  Vec3 velocity(double t) const;
  Vec3 acceleration(double t) const;  // t > 0 (∝ 1/√t at 0 if released with a slip)

  // Z = x + i y and its time derivatives.
  std::complex<double> planar_position(double t) const;
  std::complex<double> planar_velocity(double t) const;
  std::complex<double> planar_acceleration(double t) const;
  // Distance from the rotation axis, r = |Z|.
  double distance_from_axis(double t) const { return std::abs(planar_position(t)); }

  // λ = q*², the exponent of the long-time spiral Z(t) ≈ A exp(λ t); Re λ is the radial growth
  // rate.
  std::complex<double> growth_exponent() const { return growth_exponent_; }
  // A = 2 N(q*)/P'(q*) q*, the amplitude of that spiral.
  std::complex<double> asymptotic_amplitude() const { return asymptotic_amplitude_; }

  // The transforms (for numerical inversion in the tests): Ẑ(s), and its characteristic
  // polynomial P(q).
  const SqrtRationalTransform& planar_position_transform() const { return position_; }
  const MaxeyRileyCoefficients& coefficients() const { return coefficients_; }
  const CandelierParameters& parameters() const { return parameters_; }

 private:
  CandelierParameters parameters_;
  MaxeyRileyCoefficients coefficients_;
  std::complex<double> initial_position_;
  SqrtRationalTransform position_;
  SqrtRationalTransform velocity_;
  SqrtRationalTransform acceleration_;
  std::complex<double> growth_exponent_;
  std::complex<double> asymptotic_amplitude_;
  SettlingSolution axial_;  // motion along e_z: settling in the fluid at rest along the axis
};

// Convenience wrappers (each builds the solution: prefer CandelierSolution for many times).
Vec3 candelier_position(const CandelierParameters& parameters, double t, BassetHistory history);
Vec3 candelier_velocity(const CandelierParameters& parameters, double t, BassetHistory history);

// Without history, by the roots s_1, s_2 of the characteristic polynomial M s² + k s + (3/2) m_f Ω²
// − iΩk: Z(t) = Σ_i [M (s_i Z0 + V0) + k Z0] / [M (s_i − s_j)] exp(s_i t). Planar position Z.
std::complex<double> candelier_position_without_history_closed_form(
    const CandelierParameters& parameters, double t);

}  // namespace riley::reference

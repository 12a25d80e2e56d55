#pragma once
// A sphere in a spatially uniform oscillating flow u(t) = U sin(ωt + φ) (the third model problem of
// Xu & Nadim, "Three models for rectilinear particle motion with the Basset history force",
// Electron. J. Differential Equations 2015 (2015) No. 104: a fluid-filled cartridge moved back and
// forth), released at t = 0 with velocity v0 while the flow starts (u = 0 before).
//
// Here Du/Dt = du/dt (uniform flow) and the Maxey–Riley equation (sphere_in_fluid.hpp) is
//   M dv/dt = (3/2) m_f du/dt + k (u − v) + C_B d/dt ∫_0^t (u − v)/√(t−τ) dτ.
// With û = U (ω cos φ + s sin φ)/(s² + ω²) and L{du/dt} = s û − U sin φ, q = √s,
//   v̂ = [M v0 − (3/2) m_f U sin φ]/Q(q) + U [(3/2) m_f q² + b q + k] (ω cos φ + q² sin φ)/(Q(q)(q⁴
//   + ω²)),
// Q(q) = M q² + b q + k. The roots of q⁴ + ω² with Re q > 0, q = √ω e^{±iπ/4}, are the poles
// s = ±iω of the forcing; they give the periodic steady state
//   v_∞(t) = U Im[ H(iω) e^{i(ωt + φ)} ],   H(s) = ((3/2) m_f s + b √s + k)/(M s + b √s + k),
// with √(iω) = √(ω/2)(1 + i) (the classical frequency response of the Basset–Boussinesq–Oseen
// equation). The other roots give the transient, which decays algebraically with history
// (t^(−3/2), or t^(−5/2) from rest with φ = 0) and exponentially without.
#include <complex>

#include "core/vec.hpp"
#include "reference/sphere_in_fluid.hpp"
#include "reference/sqrt_rational_transform.hpp"

namespace riley::reference {

struct OscillatingFlowParameters {
  double radius = 0.0;               // a (m)
  double particle_density = 0.0;     // ρ_p (kg/m³)
  double fluid_density = 0.0;        // ρ_f (kg/m³)
  double kinematic_viscosity = 0.0;  // ν (m²/s)
  Vec3 amplitude{1.0, 0.0, 0.0};     // U (m/s)
  double angular_frequency = 1.0;    // ω (rad/s)
  double phase = 0.0;                // φ (rad): u(t) = U sin(ωt + φ)
  Vec3 initial_position{0.0, 0.0, 0.0};
  Vec3 initial_velocity{0.0, 0.0, 0.0};  // v0: 0 from rest; U sin φ: released with the fluid
};

// u(t) = U sin(ωt + φ).
Vec3 oscillating_fluid_velocity(const OscillatingFlowParameters& parameters, double t);

class OscillatingFlowSolution {
 public:
  OscillatingFlowSolution(const OscillatingFlowParameters& parameters, BassetHistory history);

  Vec3 position(double t) const;
  Vec3 velocity(double t) const;
  Vec3 acceleration(double t) const;  // t > 0 (∝ 1/√t at 0 if released with a slip and history)

  // The periodic steady state v_∞(t) = U Im[H(iω) e^{i(ωt+φ)}] and its derivative.
  Vec3 periodic_velocity(double t) const;
  Vec3 periodic_acceleration(double t) const;
  // H(iω): |H| is the particle-to-fluid velocity amplitude ratio, arg H the phase lead.
  std::complex<double> response_factor() const { return response_factor_; }

  // Scalar responses: v(t) = v0 · release_response(t) + U · flow_response(t).
  double release_response(double t) const { return release_velocity_.inverse(t).real(); }
  double flow_response(double t) const { return flow_velocity_.inverse(t).real(); }
  const SqrtRationalTransform& release_response_transform() const { return release_velocity_; }
  const SqrtRationalTransform& flow_response_transform() const { return flow_velocity_; }
  const MaxeyRileyCoefficients& coefficients() const { return coefficients_; }

 private:
  OscillatingFlowParameters parameters_;
  MaxeyRileyCoefficients coefficients_;
  std::complex<double> response_factor_;
  SqrtRationalTransform release_velocity_;  // M/Q: per unit v0
  SqrtRationalTransform flow_velocity_;     // per unit U (includes the −(3/2) m_f sin φ/Q part)
  SqrtRationalTransform release_displacement_;
  SqrtRationalTransform flow_displacement_;
  SqrtRationalTransform release_acceleration_;
  SqrtRationalTransform flow_acceleration_;
};

Vec3 oscillating_flow_position(const OscillatingFlowParameters& parameters, double t,
                               BassetHistory history);
Vec3 oscillating_flow_velocity(const OscillatingFlowParameters& parameters, double t,
                               BassetHistory history);

}  // namespace riley::reference

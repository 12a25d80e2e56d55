#pragma once
// Shear lift, Saffman (1965, 1968 corrigendum), for Re_d ≪ 1, Re_ω ≪ 1, Re_d ≪ √Re_ω:
//
//   F_Saff = 6.46 μ a² |w| √(|ω|/ν)  in magnitude, i.e.  F_Saff = 6.46 a² √(ρ_f μ) (w × ω) / √|ω|
//          = 1.615 μ d² √(1/(ν|ω|)) (w × ω).
//
// Direction, derived: simple shear u = (G y, 0, 0), ω = (0, 0, −G). A particle lagging the flow
// (v_x < u_x) has w = (W, 0, 0), W > 0, and w × ω = (0, W G, 0): for G > 0 the force points to
// +y, where the fluid is faster. In the particle's frame the relative flow is faster on that side
// (Bernoulli), and this is Saffman's result: a sphere that lags the fluid migrates towards the
// faster fluid, one that leads it towards the slower fluid (e.g. towards the axis of an upward
// pipe flow for lagging heavy particles). The thesis Eq. (2.14) writes the same force as
// (∇×u) × (v − u) with w := v − u there.
#include <cmath>

#include "particles/forces/lift/lift_law.hpp"

namespace riley::particles {

inline constexpr double saffman_coefficient = 6.46;  // on a² (1.615 on d²)

// Saffman's lift 6.46 a² √(ρ_f μ / |ω|) w × ω (zero where ω = 0); slip w (m/s), vorticity ω
// (1/s), radius a (m), ρ_f (kg/m³), ν (m²/s).
inline Vec3 saffman_lift(const Vec3& slip, const Vec3& vorticity, double radius,
                         double fluid_density, double kinematic_viscosity) {
  const double vorticity_magnitude = vorticity.norm();
  if (vorticity_magnitude == 0) return Vec3::Zero();
  // √(ρ_f μ) = ρ_f √ν
  const double coefficient = saffman_coefficient * radius * radius * fluid_density *
                             std::sqrt(kinematic_viscosity / vorticity_magnitude);
  return coefficient * slip.cross(vorticity);
}

struct SaffmanLift {
  static constexpr LiftLawInfo info{
      "saffman", "Saffman (1965, 1968) shear lift, Re_d ≪ 1, Re_d ≪ √Re_ω (uses ∇×u)",
      LiftTheory::low_reynolds};
  static Vec3 force(const LiftInput& in) {
    return saffman_lift(in.slip, in.vorticity, in.radius, in.fluid_density, in.kinematic_viscosity);
  }
};

}  // namespace riley::particles

#pragma once
// Mei (1992) extends Saffman's lift to finite Re_d: F_L = C(Re_d, β) F_Saff with
// β = |ω| d / (2 |w|) (= Re_ω / (2 Re_d), Re_ω = |ω| d²/ν), fitted for 0.005 < β < 0.4,
// Re_d ≤ 100:
//   C = (1 − 0.3314 √β) exp(−Re_d/10) + 0.3314 √β   for Re_d ≤ 40,
//   C = 0.0524 √(β Re_d)                              for Re_d > 40.
// The two branches do not meet at Re_d = 40: the first exceeds the second by
// (1 − 0.3314 √β) e^{−4} (e.g. +0.0164, i.e. +16 %, at β = 0.1).
#include <cmath>

#include "particles/forces/lift/lift_law.hpp"
#include "particles/forces/lift/saffman.hpp"
#include "particles/forces/reynolds_numbers.hpp"

namespace riley::particles {

// Mei's C(Re_d, β) = F_L / F_Saff; Re_d = 2 a |w| / ν (diameter based), β = |ω| d / (2|w|).
inline double mei_lift_correction(double re_d, double beta) {
  const double root_beta = std::sqrt(beta);
  if (re_d <= 40.0) {
    return (1.0 - 0.3314 * root_beta) * std::exp(-0.1 * re_d) + 0.3314 * root_beta;
  }
  return 0.0524 * std::sqrt(beta * re_d);
}

// Mei's lift C(Re_d, β) F_Saff (zero where w = 0 or ω = 0).
inline Vec3 mei_lift(const Vec3& slip, const Vec3& vorticity, double radius, double fluid_density,
                     double kinematic_viscosity) {
  const double slip_speed = slip.norm();
  const double vorticity_magnitude = vorticity.norm();
  if (slip_speed == 0 || vorticity_magnitude == 0) return Vec3::Zero();
  const double re_d = diameter_reynolds_number(radius, slip_speed, kinematic_viscosity);
  const double beta = vorticity_magnitude * radius / slip_speed;  // |ω| d / (2|w|)
  return mei_lift_correction(re_d, beta) *
         saffman_lift(slip, vorticity, radius, fluid_density, kinematic_viscosity);
}

struct MeiLift {
  static constexpr LiftLawInfo info{
      "mei", "Mei (1992): Saffman's lift corrected for finite Re_d ≤ 100, 0.005 < β < 0.4",
      LiftTheory::correlation};
  static Vec3 force(const LiftInput& in) {
    return mei_lift(in.slip, in.vorticity, in.radius, in.fluid_density, in.kinematic_viscosity);
  }
};

}  // namespace riley::particles

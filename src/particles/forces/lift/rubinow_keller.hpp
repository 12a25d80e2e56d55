#pragma once
// Spin lift, Rubinow & Keller (1961), Re_d ≪ 1, with the relative rotation of Loth (2008):
//   F_spin = π a³ ρ_f Ω_rel × (v − u) = π a³ ρ_f w × Ω_rel,   Ω_rel = Ω_p − ω/2.
// Direction: a ball moving along +x (w = −x̂) with backspin Ω_p = +ẑ (top surface moving
// backwards) is lifted to +y (Magnus). A particle turning with the fluid (Ω_p = ω/2) feels none.
// (Thesis Eq. 2.18 writes π a³ ρ_f Ω_p × w with w = v − u, for a fluid without vorticity.)
#include <numbers>

#include "particles/forces/lift/lift_law.hpp"

namespace riley::particles {

// Rubinow & Keller's spin lift π a³ ρ_f w × (Ω_p − ω/2); Ω_p = particle angular velocity (rad/s).
inline Vec3 rubinow_keller_lift(const Vec3& slip, const Vec3& particle_angular_velocity,
                                const Vec3& vorticity, double radius, double fluid_density) {
  const Vec3 relative_rotation = particle_angular_velocity - 0.5 * vorticity;
  return std::numbers::pi * radius * radius * radius * fluid_density *
         slip.cross(relative_rotation);
}

struct RubinowKellerLift {
  static constexpr LiftLawInfo info{
      "rubinow_keller",
      "Rubinow & Keller (1961) spin lift with Ω_p − ω/2 (Loth 2008), Re_d ≪ 1 (needs a torque "
      "law: the particles' rotation)",
      LiftTheory::low_reynolds};
  static Vec3 force(const LiftInput& in) {
    return rubinow_keller_lift(in.slip, in.angular_velocity, in.vorticity, in.radius,
                               in.fluid_density);
  }
};

}  // namespace riley::particles

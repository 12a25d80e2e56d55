#pragma once
// What every lift law declares (particles/forces/lift_laws.hpp holds the two registries: shear
// lift and spin lift). Conventions (NOTES.md): slip w = u − v, fluid vorticity ω = ∇×u, particle
// angular velocity Ω_p; SI units.
//
// A law is a struct in its own file under particles/forces/lift/:
//   struct MyLift {
//     static constexpr LiftLawInfo info{"my_lift", "Author (year): ...", LiftTheory::...};
//     static Vec3 force(const LiftInput& in);   // N
//   };
// plus its line in ShearLiftLaws or SpinLiftLaws.
#include <string_view>

#include <Eigen/Geometry>

#include "core/vec.hpp"

namespace riley::particles {

// What a lift law needs at one particle.
struct LiftInput {
  Vec3 slip;                   // w = u − v (m/s)
  Vec3 vorticity;              // ω = ∇×u (1/s)
  Vec3 angular_velocity;       // Ω_p (rad/s); zero when the rotation is not tracked
  double radius;               // a (m)
  double fluid_density;        // ρ_f (kg/m³)
  double kinematic_viscosity;  // ν (m²/s)
};

// What the applicability report (thesis Ch. 2, `riley check`) knows of a law's validity.
enum class LiftTheory {
  none,          // no force
  low_reynolds,  // an asymptotic theory for Re_d ≪ 1 (Saffman; Rubinow & Keller)
  correlation,   // a fit to finite-Re data (Mei), with its own range
};

struct LiftLawInfo {
  std::string_view name;  // in case files: forces.lift / forces.spin_lift = "name"
  std::string_view doc;   // one line
  LiftTheory theory;
};

}  // namespace riley::particles

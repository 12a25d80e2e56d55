#pragma once
// What every hydrodynamic torque law declares (particles/forces/hydrodynamic_torque.hpp is the
// registry). A law is linear in the particle's angular velocity, T = explicit_part − c Ω_p, so
// that the stiff −c Ω_p term (relaxation time I_p / c) can be taken at the new time level.
//
// A law is a struct in its own file under particles/forces/torque/:
//   struct MyTorque {
//     static constexpr TorqueLawInfo info{"my_torque", "Author (year): ..."};
//     static LinearTorque torque(const Vec3& vorticity, double radius, double dynamic_viscosity);
//   };
// plus its line in TorqueLaws. Any law but "none" tracks the particles' rotation.
#include <string_view>

#include "core/vec.hpp"

namespace riley::particles {

struct LinearTorque {
  double coefficient = 0.0;           // c in T = explicit_part − c Ω_p (N m s)
  Vec3 explicit_part = Vec3::Zero();  // (N m)
  Vec3 at(const Vec3& particle_angular_velocity) const {
    return explicit_part - coefficient * particle_angular_velocity;
  }
};

struct TorqueLawInfo {
  std::string_view name;  // in case files: forces.torque = "name"
  std::string_view doc;   // one line
};

}  // namespace riley::particles

#pragma once
// Hydrodynamic torque on a sphere at low rotational Reynolds number (Rubinow & Keller 1961;
// thesis Eq. 4.13 with C_T = 1, using the fluid vorticity ω = ∇×u as NOTES.md says):
//
//   T = 8π μ a³ (ω/2 − Ω_p):  coefficient 8π μ a³ (N m s), explicit part 8π μ a³ ω/2 (N m).
#include <numbers>

#include "particles/forces/torque/torque_law.hpp"

namespace riley::particles {

// ω = ∇×u (1/s), a (m), μ = ρ_f ν (Pa s).
inline LinearTorque rubinow_keller_torque(const Vec3& vorticity, double radius,
                                          double dynamic_viscosity) {
  const double coefficient = 8.0 * std::numbers::pi * dynamic_viscosity * radius * radius * radius;
  return {coefficient, 0.5 * coefficient * vorticity};
}

struct RubinowKellerTorque {
  static constexpr TorqueLawInfo info{
      "rubinow_keller",
      "Rubinow & Keller (1961): I_p dΩ/dt = 8πμa³(½∇×u − Ω), low rotational Re (tracks rotation)"};
  static LinearTorque torque(const Vec3& vorticity, double radius, double dynamic_viscosity) {
    return rubinow_keller_torque(vorticity, radius, dynamic_viscosity);
  }
};

}  // namespace riley::particles

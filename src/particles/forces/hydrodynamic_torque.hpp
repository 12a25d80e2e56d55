#pragma once
// Hydrodynamic torque on a sphere at low rotational Reynolds number (Rubinow & Keller 1961;
// thesis Eq. 4.13 with C_T = 1, using the fluid vorticity ω = ∇×u as NOTES.md says):
//
//   T = 8π μ a³ (ω/2 − Ω_p).
//
// Written for a semi-implicit integrator as T = explicit_part − coefficient Ω_p with
// coefficient = 8π μ a³ (N m s) and explicit_part = 8π μ a³ ω/2 (N m): the stiff −Ω_p term
// (relaxation time I_p / (8π μ a³) = ρ_p a² / (15 μ)) can be taken at the new time level.
#include <array>
#include <string_view>

#include "core/vec.hpp"

namespace riley::particles {

enum class TorqueLaw { none, rubinow_keller };
inline constexpr std::array<std::string_view, 2> torque_law_names = {"none", "rubinow_keller"};
std::string_view torque_law_name(TorqueLaw law);
TorqueLaw torque_law_from_name(std::string_view name);

struct LinearTorque {
  double coefficient = 0.0;           // c in T = explicit_part − c Ω_p (N m s)
  Vec3 explicit_part = Vec3::Zero();  // (N m)
  Vec3 at(const Vec3& particle_angular_velocity) const {
    return explicit_part - coefficient * particle_angular_velocity;
  }
};

// Rubinow & Keller: coefficient 8π μ a³, explicit part 8π μ a³ ω/2 (ω = ∇×u, 1/s; a in m;
// μ = ρ_f ν in Pa s).
LinearTorque rubinow_keller_torque(const Vec3& vorticity, double radius, double dynamic_viscosity);

// The torque law chosen (zero for none).
LinearTorque hydrodynamic_torque(TorqueLaw law, const Vec3& vorticity, double radius,
                                 double dynamic_viscosity);

}  // namespace riley::particles

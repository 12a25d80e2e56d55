#pragma once
// The forces of the Maxey–Riley equation that come from the undisturbed flow's acceleration,
// gravity and the Faxén corrections (thesis Eq. 2.1, 3.49–3.51; Auton et al. 1988 form of the
// added mass, NOTES.md). m_p and m_f are the particle's mass and that of the fluid it displaces.
//
//   F_U = m_f Du/Dt                                   (undisturbed flow)
//   F_A = C_A m_f (D/Dt (u + a²Δu/10) − dv/dt),  C_A = 1/2     (added mass)
//   F_W = (m_p − m_f) g                               (weight minus buoyancy, g the gravity vector)
//   drag and history slip: u − v + a²Δu/6            (Faxén)
//
// For time integration (thesis Eq. 3.49–3.51) the −C_A m_f dv/dt part of F_A moves to the left,
// (m_p + C_A m_f) dv/dt = F_U* + F_D + F_H + F_W, and the rest joins F_U in
//   F_U* = F_U + C_A m_f (Du/Dt + (a²/10) D(Δu)/Dt).
// (Thesis Eq. 2.1 prints F_W = (m_f − m_p) g; with g the gravitational acceleration vector,
// pointing down, the weight minus buoyancy is (m_p − m_f) g, thesis Eq. 4.2.)
//
// Each function takes vectors (Vec3) or one component of them (double): the integrator's
// structure-of-arrays loops call them per component, the same arithmetic.
#include <type_traits>

#include "core/sphere.hpp"
#include "core/vec.hpp"

namespace riley::particles {

inline constexpr double added_mass_coefficient = 0.5;          // C_A of a sphere
inline constexpr double faxen_drag_factor = 1.0 / 6.0;         // a²Δu/6 in drag and history
inline constexpr double faxen_added_mass_factor = 1.0 / 10.0;  // a²Δu/10 in the added mass

// m = (4/3)π a³ ρ (kg): the particle's mass with its density, the displaced fluid's with ρ_f.
inline double sphere_mass(double radius, double density) {
  return core::sphere_mass(radius, density);
}

// F_U = m_f Du/Dt.
template <class V>
V undisturbed_flow_force(double fluid_mass, const V& material_derivative) {
  return fluid_mass * material_derivative;
}

// The explicit part of the added mass force, C_A m_f (Du/Dt + (a²/10) D(Δu)/Dt). The implicit
// part is −C_A m_f dv/dt.
template <class V>
V added_mass_explicit_force(double fluid_mass, double radius, const V& material_derivative,
                            const std::type_identity_t<V>& laplacian_material_derivative) {
  return added_mass_coefficient * fluid_mass *
         (material_derivative +
          faxen_added_mass_factor * radius * radius * laplacian_material_derivative);
}
// ... without the Faxén term: C_A m_f Du/Dt.
template <class V>
V added_mass_explicit_force(double fluid_mass, const V& material_derivative) {
  return added_mass_coefficient * fluid_mass * material_derivative;
}

// F_U* = F_U + C_A m_f (Du/Dt + (a²/10) D(Δu)/Dt)  (thesis Eq. 3.51).
template <class V>
V fluid_acceleration_force(double fluid_mass, double radius, const V& material_derivative,
                           const std::type_identity_t<V>& laplacian_material_derivative) {
  return undisturbed_flow_force(fluid_mass, material_derivative) +
         added_mass_explicit_force(fluid_mass, radius, material_derivative,
                                   laplacian_material_derivative);
}

// The mass multiplying dv/dt once the implicit added mass is on the left: m_p + C_A m_f.
inline double effective_mass(double particle_mass, double fluid_mass) {
  return particle_mass + added_mass_coefficient * fluid_mass;
}

// F_W = (m_p − m_f) g; pass m_f = 0 for the weight alone (no buoyancy).
template <class V>
V weight_minus_buoyancy(double particle_mass, double fluid_mass, const V& gravity) {
  return (particle_mass - fluid_mass) * gravity;
}

// The slip of the drag and history terms with the Faxén correction: u − v + (a²/6) Δu.
template <class V>
V faxen_slip(const V& fluid_velocity, const std::type_identity_t<V>& particle_velocity,
             double radius, const std::type_identity_t<V>& laplacian) {
  return fluid_velocity - particle_velocity + faxen_drag_factor * radius * radius * laplacian;
}

}  // namespace riley::particles

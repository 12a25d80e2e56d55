#pragma once
// The physical model of a Maxey–Riley run: fluid properties, which forces act and how.
// thesis Eq. (2.1) with the extensions of §4.2 (empirical drag, lift, torque).
#include <cmath>
#include <numbers>

#include "core/vec.hpp"
#include "history/history_integral.hpp"
#include "particles/forces/force_laws.hpp"

namespace riley::particles {

struct FluidProperties {
  double density = 1000;                                                      // ρ_f (kg/m³)
  double kinematic_viscosity = 1e-6;                                          // ν (m²/s)
  double dynamic_viscosity() const { return density * kinematic_viscosity; }  // μ = ρ_f ν
};

struct ForceModel {
  Vec3 gravity{0, 0, -9.81};     // g (m/s²)
  bool buoyancy = true;          // F_W = (m_p − m_f) g; without buoyancy m_p g
  DragLaw drag;                  // the first of DragLaws: Stokes
  bool undisturbed_flow = true;  // F_U = m_f Du/Dt (pressure gradient and viscous stress)
  bool added_mass = true;        // F_A = ½ m_f (Du/Dt − dv/dt), Auton et al. (1988) form
  ShearLiftLaw shear_lift;       // none
  SpinLiftLaw spin_lift;         // none
  TorqueLaw torque;              // none; any other law tracks the particles' rotation
  bool faxen = false;     // Faxén corrections a²Δu/6 (drag, history) and a²Δu/10 (added mass)
  double sphericity = 1;  // for the drag laws that take it (ganser, chien)
};

// Whether the forces need the particles' rotation (a torque law; the spin lift needs one).
inline bool tracks_rotation(const ForceModel& forces) {
  return !forces.torque.is<NoTorque>();
}

struct MreModel {
  FluidProperties fluid;
  ForceModel forces;
  history::Settings history;
};

// Particle response time τ_p = (m_p + m_f/2)/(6π a μ) (NOTES.md; thesis Eq. 2.4).
inline double response_time(double radius, double particle_density, const FluidProperties& f) {
  return (particle_density + 0.5 * f.density) * 2.0 * radius * radius /
         (9.0 * f.dynamic_viscosity());
}

// History coefficient C_B = 6 a² √(π ρ_f μ) (NOTES.md; thesis Eq. 2.1).
inline double history_coefficient(double radius, const FluidProperties& f) {
  return 6.0 * radius * radius * std::sqrt(std::numbers::pi * f.density * f.dynamic_viscosity());
}

}  // namespace riley::particles

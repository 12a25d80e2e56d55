#pragma once
// The contact force and torque between two touching spheres, or a sphere and a wall, from the
// overlap, the relative velocity at the contact point and the tangential history. The contact
// laws (the elastic normal force and the spring stiffnesses) are registered by name in
// dem/contact_laws/contact_law_registry.hpp:
//
// "hertz_mindlin" (thesis §A.1.1; Thornton, Cummins & Cleary 2013):
//   normal     F_n = max(0, (4/3) E* √R* δ^{3/2} + γ_n √(m* k_n) δ̇),  k_n = 2 E* a,  a = √(R* δ)
//              (Hertz 1882; damping of Tsuji, Tanaka & Ishida 1992 with γ_n set from the
//              restitution exactly, restitution_damping.hpp)
//   tangential spring of Mindlin (1949), k_t = 8 G* a, on the accumulated tangential
//              displacement ξ (the history, Mindlin & Deresiewicz 1953 with no micro-slip
//              softening: the "no-slip" form of Di Renzo & Di Maio 2004), in parallel with a
//              dashpot γ_t √(m* k_t) (Tsuji et al. 1992), in series with a Coulomb slider:
//              F_t = −k_t ξ − γ_t √(m* k_t) u_t,  |F_t| ≤ μ F_n; when the slider slips, ξ is reset
//              to the spring elongation that carries the limiting force alone (Cundall & Strack
//              1979).
// "linear" (Cundall & Strack 1979): F_n = max(0, k_n δ + γ_n √(m* k_n) δ̇), k_t = κ k_n constant,
//   same dashpot, slider and history.
// Rolling resistance, optional (μ_r > 0): the constant directional torque of Zhou et al. (1999)
//   (model A of Ai, Chen, Rotter & Ooi 2011), M_r = −μ_r R* F_n ω_rel/|ω_rel|.
//
// Before each increment the history is rotated into the current tangent plane keeping its length
// (the rigid rotation of the contact; Luding 2008, Granular Matter 10:235, §2.3); the increment
// is the trapezoidal rule on the tangential velocity at the contact point.
#include <array>
#include <cmath>
#include <string_view>

#include "core/vec.hpp"
#include "dem/contact_laws/contact_law_registry.hpp"
#include "dem/materials.hpp"
#include "dem/restitution_damping.hpp"

namespace riley::dem {

// Everything a contact between two materials needs, computed once per material pair.
struct PairCoefficients {
  ContactLaw law;                      // the first of ContactLaws: Hertz–Mindlin
  double effective_modulus = 0;        // E* (Pa)            [hertz_mindlin]
  double effective_shear_modulus = 0;  // G* (Pa)            [hertz_mindlin]
  double normal_stiffness = 0;         // k_n (N/m)          [linear]
  double tangential_stiffness = 0;     // k_t (N/m)          [linear]
  double normal_damping = 0;           // γ_n (−), from the restitution
  double tangential_damping = 0;       // γ_t (−)
  // √(k_t/k_n), constant for both laws (Hertz–Mindlin: √(4 G*/E*)): the tangential dashpot
  // γ_t √(m* k_t) = γ_t √(k_t/k_n) √(m* k_n) without a second square root per contact.
  double stiffness_ratio_root = 0;
  double friction = 0;          // μ
  double rolling_friction = 0;  // μ_r
  double restitution = 1;       // e (for reports)
};

PairCoefficients pair_coefficients(const ContactSettings& settings, const Material& a,
                                   const Material& b, const PairProperties& pair);

// Kinematics of one contact: unit normal n from body 1 to body 2, overlap δ > 0, relative
// velocity of body 1 with respect to body 2 at the contact point, relative spin ω1 − ω2.
struct ContactKinematics {
  Vec3 normal;
  double overlap;
  Vec3 relative_velocity;
  Vec3 relative_spin;
  double effective_radius;  // R*
  double effective_mass;    // m*
};

struct ContactResult {
  Vec3 force;             // on body 1 (body 2 gets −force) (N)
  Vec3 tangential_force;  // its tangential part (N), for torques r × F_t
  Vec3 rolling_torque;    // on body 1 (body 2 gets −rolling_torque) (N m)
  double normal_force;    // F_n ≥ 0 (N)
  bool sliding;           // the Coulomb slider slipped
  // Elastic energy stored in the contact after the step (J): Hertz (8/15) E* √R* δ^{5/2} =
  // (2/5) F_el δ, linear ½ k_n δ² = ½ F_el δ, plus the tangential spring ½ k_t |ξ|².
  double elastic_energy;
};

// State of one contact carried from step to step.
struct ContactHistory {
  Vec3 displacement = Vec3::Zero();         // ξ (m)
  Vec3 tangential_velocity = Vec3::Zero();  // u_t at the previous step (m/s)
};

// The contact force at the end of a step of length `dt` (s). ξ advances by the trapezoidal rule,
// ξ += ½ (u_t,previous + u_t) dt (second order; the first step of a new contact, `fresh`, uses
// u_t dt).
// (Always inlined: called per contact per step, and a returned ContactResult read back through
// memory stalls store forwarding.)
[[gnu::always_inline]] inline ContactResult evaluate_contact(const PairCoefficients& c,
                                                             const ContactKinematics& k,
                                                             ContactHistory& state, bool fresh,
                                                             double dt) {
  Vec3& history = state.displacement;
  const Vec3& n = k.normal;
  const double approach = k.relative_velocity.dot(n);  // δ̇ > 0 while approaching
  const ContactStiffness stiffness = c.law.visit(
      [&](auto law) { return decltype(law)::stiffness(c, k.effective_radius, k.overlap); });
  const double elastic = stiffness.elastic_force;
  const double normal_stiffness = stiffness.normal;
  const double tangential_stiffness = stiffness.tangential;
  const double root_mass_stiffness = std::sqrt(k.effective_mass * normal_stiffness);
  const double normal_eta = c.normal_damping * root_mass_stiffness;
  const double normal_force = std::max(0.0, elastic + normal_eta * approach);

  // Tangential: rotate the history into the tangent plane, keeping its length, then add u_t dt.
  const Vec3 tangential_velocity = k.relative_velocity - approach * n;
  const double old_length2 = history.squaredNorm();
  history -= history.dot(n) * n;
  const double new_length2 = history.squaredNorm();
  if (new_length2 > 0) history *= std::sqrt(old_length2 / new_length2);
  if (fresh) {
    history += tangential_velocity * dt;
  } else {
    const Vec3 previous = state.tangential_velocity - state.tangential_velocity.dot(n) * n;
    history += 0.5 * dt * (previous + tangential_velocity);
  }
  state.tangential_velocity = tangential_velocity;
  const double tangential_eta = c.tangential_damping * c.stiffness_ratio_root * root_mass_stiffness;
  Vec3 tangential_force = -tangential_stiffness * history - tangential_eta * tangential_velocity;
  const double limit = c.friction * normal_force;
  const double magnitude2 = tangential_force.squaredNorm();
  bool sliding = false;
  if (magnitude2 > limit * limit) {
    sliding = true;
    tangential_force *= limit / std::sqrt(magnitude2);
    // While the slider slips the spring alone carries its force, |ξ| = μ F_n / k_t (Cundall &
    // Strack 1979; Di Renzo & Di Maio 2004). Giving the dashpot a share, ξ = −(F_t + η u_t)/k_t,
    // makes ξ point forward when η|u_t| > μ F_n, and a stiffening Hertz–Mindlin spring then
    // drives the friction force forward for a while (measured: 14 % of the tangential impulse
    // lost at 60°, e = 0.5, tests/dem/test_oblique_impact.cpp).
    history =
        tangential_stiffness > 0 ? Vec3(-tangential_force / tangential_stiffness) : Vec3::Zero();
  }

  Vec3 rolling = Vec3::Zero();
  if (c.rolling_friction > 0) {
    const double spin = k.relative_spin.norm();
    if (spin > 0) {
      rolling = -(c.rolling_friction * k.effective_radius * normal_force / spin) * k.relative_spin;
    }
  }
  const double energy = stiffness.elastic_energy_factor * elastic * k.overlap +
                        0.5 * tangential_stiffness * history.squaredNorm();
  return {-normal_force * n + tangential_force,
          tangential_force,
          rolling,
          normal_force,
          sliding,
          energy};
}

}  // namespace riley::dem

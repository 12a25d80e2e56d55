#pragma once
// Every derived quantity of the applicability report, computed once from the input.
#include <optional>

#include "validity/force_scaling.hpp"
#include "validity/input.hpp"
#include "validity/settling_coefficient.hpp"
#include "validity/slip_velocity.hpp"

namespace riley::validity {

struct CaseNumbers {
  double rho = 0;                          // ρ_p/ρ_f (Eq. 2.3)
  double response_time = 0;                // τ_p (s), Eq. (2.4)
  double viscous_time = 0;                 // τ_ν = a²/ν (s), Eq. (2.68)
  double stokes = 0;                       // St = τ_p/T
  double flow_reynolds = 0;                // Re = U L/ν
  double froude = 0;                       // Fr = U/√(g L) (+∞ without gravity)
  double radius_ratio = 0;                 // a/L
  double local_reynolds = 0;               // (a/L)(a U/ν), Eq. (2.7)
  SlipEstimate slip;                       // W and its parts
  double particle_reynolds = 0;            // Re_p = a W/ν
  double unsteady_reynolds = 0;            // Re_p² (2ρ + 1)/9, Eq. (2.13)
  double shear_rate = 0;                   // |∇×u| ∼ U/L (1/s)
  double shear_reynolds = 0;               // Re_s, Eq. (2.15)
  double rotation_reynolds = 0;            // Re_Ω with Ω_p ∼ U/L, Eq. (2.19)–(2.20)
  double rotational_stokes = 0;            // St_Ω, Eq. (2.23)
  std::optional<double> knudsen;           // gases with a known mean free path
  std::optional<double> inverse_slip;      // β⁻¹ for σ_m = 0.8
  double temperature = 0;                  // θ used (K)
  bool temperature_assumed = false;        // θ not given: room temperature
  double diffusivity = 0;                  // D (m²/s), Eq. (2.69)
  double schmidt = 0;                      // Sc = ν/D
  std::optional<double> settling_peclet;   // Pe_g (with settling)
  std::optional<double> brownian_drift;    // δ(T)/δ_f(T) (with an inertial drift)
  std::optional<double> solid_fraction;    // α_p (with N and V)
  double kolmogorov_length = 0;            // η used (m)
  SettlingCoefficient settling;            // S(St, a/η)
  std::optional<double> collision_stokes;  // St_coll (with α_p)
  double integral_stokes = 0;              // St_Λ = τ_p/T_Λ
  double integral_length = 0;              // Λ_⊥ used (m)
  ForceSizes sizes;                        // Table 2.4
  double shear_lift = 0;                   // F_L,Saff/F_D
  double spin_lift = 0;                    // F_L,Rub/F_D
  double taylor_microscale = 0;            // λ used (m)
  FaxenEstimate faxen;                     // Table 2.5
};

// Call validate(input) first.
CaseNumbers compute_case_numbers(const Input& input);

}  // namespace riley::validity

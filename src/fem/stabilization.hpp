#pragma once
// Stabilization parameters of the VMS (ASGS/OSS) formulation, thesis Eqs. (4.38)–(4.41).
//
//   τ₁   = ([(c₁ ν/h²)² + (c₂ |a|/h)²]^(1/2) + σ)^(-1)   (4.40), σ = 0 in the thesis
//   τ₂   = h² / (c₁ τ₁)                            (4.41)
//   τ₁,t = (1/Δt + 1/τ₁)^(-1)                      (4.39), dynamic subscales only
//
// with c₁ = 4, c₂ = 2 (Codina 2002, the thesis' [82]); h is the element size (mesh::Mesh
// element_sizes), ν the (effective) kinematic viscosity and a the convection velocity. σ ≥ 0 is
// the rate of a reaction term σ u of the momentum equation (1/s): the particles' drag in a dense
// bed, σ = K/(α_f ρ_f) with K the drag per unit volume and slip (two-way coupling). It adds to
// the inverse of τ₁ as the reaction term of Codina's (2001, Comput. Methods Appl. Mech. Engrg.
// 190, 1579) stabilized convection–diffusion–reaction and Darcy–Brinkman flows: without it,
// τ₁ ≈ h/(2|a|) in a slow flow through a bed, and the subscale τ₁ (f − ∇p) carries a large part
// of the mass flux the resolved velocity (and the particles' drag) should carry.
#include <cmath>

namespace riley::fem {

struct StabilizationConstants {
  double c1 = 4.0;
  double c2 = 2.0;
};

// τ₁ of thesis Eq. (4.40) (s).
inline double tau1(double viscosity, double speed, double h, const StabilizationConstants& c = {},
                   double reaction = 0.0) {
  const double viscous = c.c1 * viscosity / (h * h);
  const double convective = c.c2 * speed / h;
  return 1.0 / (std::sqrt(viscous * viscous + convective * convective) + reaction);
}

// τ₂ of thesis Eq. (4.41) (m²/s), from τ₁.
inline double tau2(double tau1_value, double h, const StabilizationConstants& c = {}) {
  return h * h / (c.c1 * tau1_value);
}

// τ₁,t of thesis Eq. (4.39) for dynamic (time-tracked) subscales.
inline double tau1_dynamic(double tau1_value, double time_step) {
  return 1.0 / (1.0 / time_step + 1.0 / tau1_value);
}

}  // namespace riley::fem

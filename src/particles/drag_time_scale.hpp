#pragma once
// How fast the drag relaxes a particle's slip, for the time-step limit of the explicit drag in
// the semi-implicit Adams–Bashforth scheme (thesis Eq. 3.55–3.56: stable for Δt below it).
//
// Linearizing F_D = 6π μ a f(Re_d) s (Re_d = 2 a |s| / ν) about a slip speed w, a perturbation
// of the slip decays at the rate
//   λ(w) = d(f(Re) Re)/dRe / τ_p = (f + Re f′(Re)) / τ_p,   τ_p = (m_p + m_f/2)/(6π a μ) (Eq. 2.4;
//   m_p alone without the added-mass force),
// so the drag's time scale is τ_D(w) = 1/λ(w) = τ_p / (f + Re f′). For Stokes drag τ_D = τ_p at
// any slip; with Schiller–Naumann at Re_d = 200, τ_D ≈ τ_p / 11: a step that is stable at small
// slip diverges at a large one (a particle released at rest in a fast flow).
#include "particles/mre_integrator.hpp"
#include "particles/mre_model.hpp"

namespace riley::particles {

// τ_D at slip speed `slip_speed` (m/s) for a particle of radius a (m) and density ρ_p (kg/m³),
// at the fluid fraction α_f the dense drag laws read (1: a lone particle). A dense law raises
// f by its voidage function (Di Felice's α_f^(1−χ), χ ≈ 3.7, is 2.3 at α_f = 0.73): τ_D falls
// by as much.
double drag_time_scale(const ForceModel& forces, const FluidProperties& fluid, double radius,
                       double density, double slip_speed, double fluid_fraction = 1.0);

// The largest slip speed a particle is expected to reach (m/s): its slip at release and its
// terminal settling speed under gravity (buoyancy included when the model has it).
double expected_slip_speed(const ForceModel& forces, const FluidProperties& fluid, double radius,
                           double density, double release_slip);

// The time-step limit of one release: the smallest τ_D over its radii (the smallest and the
// largest), at the slip expected for it — at release |v₀| + U (U the flow's velocity scale
// bounds |v₀ − u|; 0 when released with the fluid's velocity) or its settling speed.
struct ReleaseDragLimit {
  double time_scale = 0;  // τ_D (s)
  double slip = 0;        // the slip speed it was taken at (m/s)
  double radius = 0;      // the radius it was taken at (m)
};
ReleaseDragLimit release_drag_limit(const MreModel& model, const Release& release,
                                    double flow_speed, double fluid_fraction = 1.0);

}  // namespace riley::particles

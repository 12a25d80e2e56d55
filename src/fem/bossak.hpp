#pragma once
// Bossak time integration of M u̇ + C(U) U = F, thesis Eqs. (4.57)–(4.58) (Wood, Bossak &
// Zienkiewicz 1980):
//
//   u^{n+1} = u^n + Δt [(1 − γ) u̇^n + γ u̇^{n+1}]                               (4.57)
//   (1 − α_B) M u̇^{n+1} + α_B M u̇^n + C(U^{n+1}) U^{n+1} = F^{n+1}             (4.58)
//
// It is a generalized-α method for a first-order system (α_f = 1, α_m = 1 − α_B), second order
// when γ = 1/2 − α_B (Jansen, Whiting & Hulbert 2000); the thesis takes α_B = −0.3, γ = 0.8.
//
// The printed residual (4.59) is damaged; derived here: eliminating u̇^{n+1} with (4.57),
//   (1 − α_B) u̇^{n+1} + α_B u̇^n = m u^{n+1} − g^n,
//   m   = (1 − α_B) / (γ Δt)                              (mass factor)
//   g^n = m u^n + c u̇^n,  c = (1 − α_B)(1 − γ)/γ − α_B    (history of the step)
// so that the residual of step n+1 reads
//   R(U^{n+1}) = F^{n+1} + M g^n − (m M + C(U^{n+1})) U^{n+1},
// and after the step u̇^{n+1} = (u^{n+1} − u^n)/(γ Δt) − (1 − γ)/γ u̇^n.
namespace riley::fem {

struct BossakParameters {
  double alpha = -0.3;  // α_B
  double gamma = 0.8;   // γ_N = 1/2 − α_B for second order
  static BossakParameters second_order(double alpha_b) { return {alpha_b, 0.5 - alpha_b}; }
  static BossakParameters backward_euler() { return {0.0, 1.0}; }
};

struct BossakCoefficients {
  double mass_factor = 0.0;          // m = (1 − α_B)/(γ Δt)
  double acceleration_factor = 0.0;  // c = (1 − α_B)(1 − γ)/γ − α_B
  double time_step = 0.0;
  double gamma = 1.0;

  BossakCoefficients() = default;
  BossakCoefficients(const BossakParameters& p, double dt)
      : mass_factor((1.0 - p.alpha) / (p.gamma * dt)),
        acceleration_factor((1.0 - p.alpha) * (1.0 - p.gamma) / p.gamma - p.alpha),
        time_step(dt),
        gamma(p.gamma) {}

  // g^n = m u^n + c u̇^n (per component).
  double history(double u_old, double udot_old) const {
    return mass_factor * u_old + acceleration_factor * udot_old;
  }
  // u̇^{n+1} from (4.57).
  double new_acceleration(double u_new, double u_old, double udot_old) const {
    return (u_new - u_old) / (gamma * time_step) - (1.0 - gamma) / gamma * udot_old;
  }
};

}  // namespace riley::fem

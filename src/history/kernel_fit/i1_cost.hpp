#pragma once
// The I_1 cost (thesis Eq. 3.41) and its gradient, for the optimizer of `riley kernel-fit`.
//
//   I_1 = |e_K(1)| + ∫_1^∞ |e_K'| dτ̃ = |e_K(1)| + Σ_{s=0}^{q} |e_K(r_{s+1}) − e_K(r_s)|,
// with r_0 = 1, r_1 < … < r_q the zeros of e_K' in (1, ∞) and e_K(r_{q+1} = ∞) = 0: between two
// zeros e_K is monotone, so the total variation is the sum of the jumps between extrema.
//
// Gradient. Each r_s (s ≥ 1) is a stationary point of e_K, so by the envelope theorem
// d e_K(r_s(p); p)/dp = ∂e_K/∂p at r_s: the moving extrema contribute no term. Away from the
// kink e_K(1) = 0 (and from the births of extremum pairs, where I_1 stays C¹), I_1 is therefore
// differentiable with
//   ∇I_1 = Σ_s w_s ∇_p e_K(r_s),  w_0 = sign e_K(1) − σ_0,  w_s = σ_{s−1} − σ_s,
// σ_s = sign(e_K(r_{s+1}) − e_K(r_s)), and ∂e_K/∂a_i = −K̃_i, ∂e_K/∂ln t̃_i = −a_i K̃_i (τ̃/t̃_i − 1)/2.
// The kink |e_K(1)| (the optimum sits on it: e_K(1) ≈ 0) is smoothed as √(e_K(1)² + ε²) for the
// quasi-Newton stages; ε = 0 gives I_1 itself.
//
// The zeros are found by a sign scan of e_K' on `samples_per_decade` log-spaced points per decade
// up to τ̃ = 100 max(1, t̃_max) (beyond it every exponential term is below e^{−50} of the Basset
// term, e_K' < 0), refined by safeguarded Newton steps. This is the optimizer's fast version; the
// reported bound is history::i1_bound (1000 points per decade), which it matches to rounding
// unless two zeros fall within one scan interval (tested).
#include <Eigen/Dense>

#include <vector>

namespace riley::history {

// Whether the value and gradient include the window term |e_K(1)| (smoothed by ε) or only the
// total variation ∫_1^∞ |e_K'| (for a search restricted to e_K(1) = 0).
enum class WindowTerm { included, omitted };

struct I1CostSettings {
  int samples_per_decade = 64;
  double window_smoothing = 0.0;  // ε of √(e_K(1)² + ε²)
  WindowTerm window_term = WindowTerm::included;
};

struct I1CostGradient {
  double value = 0.0;         // I_1 with the smoothed window term
  Eigen::VectorXd weights;    // ∂/∂a_i
  Eigen::VectorXd log_times;  // ∂/∂ln t̃_i
  int extrema = 0;            // q
};

// a_i, t̃_i (t̃_i > 0); the gradient vectors are sized m.
I1CostGradient i1_cost_gradient(const Eigen::VectorXd& a, const Eigen::VectorXd& t_normalized,
                                const I1CostSettings& settings = {});

// I_1 only (ε as in the settings; ε = 0: the exact cost).
double i1_cost(const Eigen::VectorXd& a, const Eigen::VectorXd& t_normalized,
               const I1CostSettings& settings = {});

}  // namespace riley::history

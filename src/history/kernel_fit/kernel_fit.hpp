#pragma once
// Optimal exponential tails for any number m of exponentials (thesis §3.3.2, Eq. 3.38–3.48,
// Appendix E): the a_i, t̃_i of K̃_T(τ̃) = Σ a_i t̃_i^{−1/2} e^{(1 − τ̃/t̃_i)/2} that minimize a cost
// I(a, t̃) subject to 0 ≤ a_i ≤ a_max (a_max = 1 in Eq. 3.42), t̃_i > 0 — problem (3.42).
//
// Costs and methods:
//   i2th (Eq. 3.46, App. E): t̃ given; the box-constrained QP (3.47) with the exact A, b
//        (tail_quadratic_form), solved by an active-set method (box_qp).
//   i2, i2t (Eq. 3.44, 3.45): variable projection — for fixed t̃ the cost is a strictly convex QP
//        in a, so the optimizer works on s = ln t̃ alone with φ(s) = min_a I(a, e^s); by
//        Danskin's theorem ∇φ = ∂I/∂s at the QP solution (analytic, tail_quadratic_form). Projected
//        L-BFGS (bounded_quasi_newton) from several starts.
//   i1 (Eq. 3.41): the cost has a kink at e_K(1) = 0, and its optimum lies on it (for every
//        m ≥ 2 we fitted). e_K(1) = 1 − Σ a_i K̃_i(1) is linear in a, so the kink is the set
//        a = â/(K̃(1)·â), â ≥ 0, on which I_1 is the total variation of e_K alone — a C¹ function
//        whose gradient follows from the envelope theorem (i1_cost). Projected L-BFGS there; if
//        the point found is not an I_1 minimum (multiplier of the kink |μ| ≥ 1, or a_i > a_max),
//        projected L-BFGS on (a, ln t̃) with the kink smoothed as √(e_K(1)² + ε²), ε → 0 in four
//        stages. The best start is polished by Nelder–Mead on the exact I_1 (derivative-free, so
//        indifferent to the kink). Starts include the I_2t optimum of the same m.
//
// Starts for m exponentials (all deterministic for a given seed): the seeding heuristic (3.48)
// from the optimum for m − 1; the m − 1 optimum with one more exponential inserted in each gap
// (and below / above all), weight 0 — so the cost can only decrease with m; and `restarts` random
// starts (the incumbent's ln t̃ perturbed by Gaussian noise, alternating with fresh geometric
// sequences). Hence a fit for m runs the fits for 1 … m − 1 first (fit_kernel_sequence).
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "history/kernel_table.hpp"

namespace riley::history {

enum class KernelFitCost { i1, i2, i2t, i2th };

// "i1", "i2", "i2t", "i2th".
std::string_view kernel_fit_cost_name(KernelFitCost cost);
// Throws std::invalid_argument for an unknown name.
KernelFitCost parse_kernel_fit_cost(std::string_view name);

struct KernelFitSettings {
  KernelFitCost cost = KernelFitCost::i2t;
  int exponentials = 10;            // m (i2th: must equal fixed_times.size() or be 0)
  std::vector<double> fixed_times;  // i2th: the given T̃_i (Eq. 3.46)
  int restarts = 24;                // random starts per m, besides the seeded ones
  std::uint64_t seed = 1;
  double max_weight = 1.0;  // a_max: 0 ≤ a_i ≤ a_max (Eq. 3.42)
};

struct KernelFit {
  KernelTable table;  // a_i, t̃_i sorted by t̃ (name: "fit")
  KernelFitCost cost = KernelFitCost::i2t;
  double cost_value = 0.0;  // the minimized cost (I_1, I_2, I_2t or I_2tH)
  double bound_i1 = 0.0;    // I_1 (Eq. 3.41) by history::i1_bound
  double cost_i2t = 0.0;    // I_2t of the result (history::i2t_cost), for comparison
  int local_searches = 0;   // local optimizations run for this m
  double seconds = 0.0;     // wall time for this m
};

// Called after each m of a sequence.
using KernelFitProgress = std::function<void(const KernelFit&)>;

// The fits for m = 1 … settings.exponentials (i2th: the single fit for fixed_times).
std::vector<KernelFit> fit_kernel_sequence(const KernelFitSettings& settings,
                                           const KernelFitProgress& progress = {});

// The fit for m = settings.exponentials (the last of the sequence).
KernelFit fit_kernel(const KernelFitSettings& settings, const KernelFitProgress& progress = {});

// I_2tH: the a_i minimizing I_2t for the given t̃_i, 0 ≤ a_i ≤ max_weight (thesis Eq. 3.46–3.47).
KernelFit fit_weights_for_fixed_times(const std::vector<double>& t_normalized,
                                      double max_weight = 1.0);

}  // namespace riley::history

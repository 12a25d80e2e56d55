#pragma once
// Error of the exponential tail kernel (thesis §3.3.2 and §3.6.1; Appendix D).
//
// In the time normalized by the window, τ̃ = τ/t_w, the tail kernel is (Eq. 3.38)
//   K̃_T(τ̃) = Σ a_i t̃_i^{−1/2} e^{(1 − τ̃/t̃_i)/2},
// and its error against the Basset kernel is e_K(τ̃) = τ̃^{−1/2} − K̃_T(τ̃) (Eq. 3.40). The history
// force error is bounded by C_B ‖f‖_∞ I_1 / √t_w (Eq. 3.23, D.7), with the cost
//   I_1 = |e_K(1)| + ∫_1^∞ |e_K'(τ̃)| dτ̃                                    (Eq. 3.41).
// The smooth costs I_2 (Eq. 3.44) and I_2t (Eq. 3.45) are what `riley kernel-fit` minimizes.
#include <vector>

#include "history/kernel_table.hpp"

namespace riley::history {

// e_K(τ̃) and de_K/dτ̃ (Eq. 3.40), τ̃ > 0.
double kernel_error(const KernelTable& kernel, double tau);
double kernel_error_derivative(const KernelTable& kernel, double tau);

struct I1Bound {
  double value = 0.0;           // I_1 (Eq. 3.41)
  double at_window = 0.0;       // |e_K(1)|
  double variation = 0.0;       // ∫_1^∞ |e_K'| dτ̃, the total variation of e_K on [1, ∞)
  std::vector<double> extrema;  // the zeros of e_K' in (1, ∞), where |·| changes sign
};

// I_1 without quadrature error: the zeros r_1 < … < r_q of e_K' are located (log-spaced scan,
// 1000 samples per decade, then bisection to machine precision), and on each piece the integral of
// |e_K'| is |e_K(r_{s+1}) − e_K(r_s)|. Beyond T = 200 max(1, t̃_max) every exponential is below
// e^{−99} of the Basset term, e_K' < 0 and the far tail contributes exactly e_K(T) (e_K(∞) = 0).
I1Bound i1_bound(const KernelTable& kernel);

// I_2 = e_K(1)² + ∫_1^∞ (e_K')² dτ̃ (Eq. 3.44) and I_2t = e_K(1)² + ∫_1^∞ τ̃ (e_K')² dτ̃ (Eq. 3.45),
// in closed form (sums of erfc and exponentials; Appendix E).
double i2_cost(const KernelTable& kernel);
double i2t_cost(const KernelTable& kernel);

// For fixed t̃_i, I_2t is quadratic in a (thesis Appendix E, Eq. E.1–E.10; the I_2tH problem of
// van Hinsberg et al. 2011): I_2t(a) = ½ aᵀ A a − bᵀ a + c with
//   A_ij = 2 [K̃_i(1) K̃_j(1) + ∫_1^∞ τ K̃_i' K̃_j' dτ],  b_j = 2 [K_B(1) K̃_j(1) + ∫_1^∞ τ K_B' K̃_j'
//   dτ], c = K_B(1)² + ∫_1^∞ τ (K_B')² dτ = 5/4,
// K̃_i(τ) = t̃_i^{−1/2} e^{(1 − τ/t̃_i)/2} (a_i = 1). A is m×m, row-major, symmetric positive
// semi-definite; minimizing over 0 ≤ a ≤ 1 is the box-constrained QP of Eq. (3.47).
struct QuadraticCost {
  int size = 0;
  std::vector<double> matrix;  // A, size × size, row-major
  std::vector<double> linear;  // b
  double constant = 0.0;       // c
};
QuadraticCost i2t_quadratic_form(const std::vector<double>& t_normalized);

// E_2π(t_w, m) of §3.6.1 (Eq. 3.68): the mean, over `phases` equally spaced phases φ_p = 2πp/P
// (p = 0 … P−1), of the kernel-approximation error of the sine convolution with the whole past,
//   E(t) = |∫_{−∞}^{t − t_w} (K_B − K_T)(t − τ) sin τ dτ|,   t = 2π − φ_p,
// with K_T dimensional (t_i = t̃_i t_w). E(t) = |sin t A_c − cos t A_s| with
// A_c + i A_s = ∫_{t_w}^∞ (s^{−1/2} − K_T(s)) e^{is} ds, evaluated exactly: the Basset part is
// √(π/2)(1 + i) − 2∫_0^{√t_w} e^{iu²} du (Gauss–Legendre, 24 nodes per unit of phase) and each
// exponential gives −√(e/t_i) e^{(β_i + i) t_w}/(β_i + i). Bounded by I_1/√t_w (Eq. 3.68).
double periodic_error(const KernelTable& kernel, double window, int phases = 40);

}  // namespace riley::history

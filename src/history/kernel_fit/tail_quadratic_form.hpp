#pragma once
// The smooth kernel-fit costs I_2 (thesis Eq. 3.44) and I_2t (Eq. 3.45) as quadratic forms in the
// weights a_i, with the derivatives of their coefficients with respect to s_i = ln t̃_i.
//
// Notation (normalized time τ̃, thesis Eq. 3.38–3.40): λ_i = 1/(2 t̃_i),
//   K̃_i(1) = k_i = t̃_i^{−1/2} e^{(1 − 1/t̃_i)/2},
//   −dK̃_i/dτ̃ = q_i e^{−λ_i τ̃},  q_i = ½ t̃_i^{−3/2} e^{1/2},
//   e_K'(τ̃) = −½ τ̃^{−3/2} + Σ a_i q_i e^{−λ_i τ̃}.
// Expanding the squares (thesis Appendix E, Eq. E.3–E.10, for the weight w(τ̃) = τ̃ of I_2t and
// w = 1 of I_2):
//   I(a) = ½ aᵀ A a − Bᵀ a + c,
//   A_ij = 2 (k_i k_j + q_i q_j G(λ_i + λ_j)),   B_i = 2 (k_i + C_i),
// with, all integrals from 1 to ∞ (exact, elementary or erfc):
//   I_2t: G(Λ) = ∫ τ e^{−Λτ} = e^{−Λ}(1/Λ + 1/Λ²),   C_i = ∫ τ ½τ^{−3/2} q_i e^{−λ_i τ}
//         = √(πe/2) λ_i erfc(√λ_i),                    c = 1 + ¼;
//   I_2:  G(Λ) = e^{−Λ}/Λ,  C_i = q_i (e^{−λ_i} − √(πλ_i) erfc(√λ_i)),   c = 1 + ⅛.
// A is the Gram matrix of the functions (K̃_i(1), √w K̃_i'), hence symmetric positive
// (semi-)definite: for fixed t̃ the problem is the box-constrained QP of thesis Eq. (3.47).
//
// The coefficients are accumulated in long double: I_2t falls to ~1e-9 at m = 20 while the three
// terms of the form are O(1), so double rounding would limit the cost to ~1e-7 relative accuracy.
#include <Eigen/Dense>

#include <vector>

namespace riley::history {

// Which smooth cost: I_2 (Eq. 3.44, weight 1) or I_2t (Eq. 3.45, weight τ̃).
enum class SmoothKernelCost { i2, i2t };

using LongDoubleMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using LongDoubleVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

struct TailQuadraticForm {
  LongDoubleMatrix matrix;      // A (m × m)
  LongDoubleVector linear;      // B
  long double constant = 0.0L;  // c
  // ∂A_ij/∂s_i with j held fixed (the derivative through the first index only; for i = j it is
  // half the total derivative of A_ii), and ∂B_i/∂s_i, s_i = ln t̃_i.
  LongDoubleMatrix matrix_row_derivative;
  LongDoubleVector linear_derivative;
};

// The form for the times t̃ (all > 0). Derivatives are computed only when asked.
TailQuadraticForm tail_quadratic_form(SmoothKernelCost cost,
                                      const std::vector<double>& t_normalized,
                                      bool with_derivatives = true);

// ½ aᵀ A a − Bᵀ a + c.
long double quadratic_form_value(const TailQuadraticForm& form, const Eigen::VectorXd& a);

// Value of I(a, s) and its gradient: ∂I/∂a = A a − B, and
// ∂I/∂s_i = a_i (Σ_j (∂A_ij/∂s_i) a_j − ∂B_i/∂s_i) (A symmetric: both indices contribute equally).
struct SmoothCostGradient {
  double value = 0.0;
  Eigen::VectorXd weights;    // ∂I/∂a_i
  Eigen::VectorXd log_times;  // ∂I/∂ln t̃_i
};
SmoothCostGradient smooth_cost_gradient(const TailQuadraticForm& form, const Eigen::VectorXd& a);

}  // namespace riley::history

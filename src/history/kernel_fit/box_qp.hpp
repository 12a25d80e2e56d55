#pragma once
// Convex quadratic program with box constraints (thesis Eq. 3.47, the I_2tH problem):
//   minimize ½ xᵀ A x − bᵀ x   subject to  lower ≤ x ≤ upper,
// A symmetric positive definite (semi-definite is tolerated). Primal active-set method for bound
// constraints (Nocedal & Wright, Numerical Optimization, 2nd ed., Algorithm 16.3): the working set
// holds variables fixed at a bound; each iteration minimizes over the free variables (Cholesky
// LDLᵀ of the free block), steps until a bound blocks, and, at the subspace minimizer, releases the
// fixed variable whose multiplier has the wrong sign. For a strictly convex problem it terminates
// in finitely many iterations at the unique minimizer.
#include <Eigen/Dense>

namespace riley::history {

struct BoxQpResult {
  Eigen::VectorXd x;
  double value = 0.0;  // ½ xᵀAx − bᵀx
  int iterations = 0;
  bool converged = false;  // the KKT conditions hold (see box_qp_kkt_violation)
};

// `start` (optional, clamped into the box) warm-starts the working set.
BoxQpResult solve_box_qp(const Eigen::MatrixXd& matrix, const Eigen::VectorXd& linear,
                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                         const Eigen::VectorXd& start = Eigen::VectorXd());

// Largest violation of the KKT conditions at x, relative to max(1, |b|_∞): with g = A x − b,
// a free variable needs g_i = 0, one at its lower bound g_i ≥ 0, at its upper bound g_i ≤ 0.
double box_qp_kkt_violation(const Eigen::MatrixXd& matrix, const Eigen::VectorXd& linear,
                            const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                            const Eigen::VectorXd& x);

}  // namespace riley::history

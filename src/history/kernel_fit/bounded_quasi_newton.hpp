#pragma once
// Minimization of a smooth function subject to bounds lower ≤ x ≤ upper: a projected limited-
// memory BFGS method (Bertsekas 1982, "Projected Newton methods for optimization problems with
// simple constraints", SIAM J. Control Optim. 20, 221–246, with the L-BFGS two-loop recursion of
// Nocedal 1980 restricted to the free variables; the idea of L-BFGS-B, Byrd, Lu, Nocedal & Zhu
// 1995, without its Cauchy-point machinery).
//
// Each iteration: the ε-binding set (variables within ε of a bound whose gradient pushes them
// out) is held fixed, the quasi-Newton direction is computed on the others, and a backtracking
// Armijo search along the projected path P(x + α d) accepts the step.
#include <Eigen/Dense>

#include <functional>

namespace riley::history {

// Returns f(x) and writes ∇f(x) into `gradient` (already sized).
using SmoothObjective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)>;

struct QuasiNewtonSettings {
  int memory = 12;  // stored (s, y) pairs
  int max_iterations = 2000;
  // Stop when |projected gradient|_∞ ≤ gradient_tolerance · |f| (the costs here are small positive
  // numbers, so both tolerances are relative to f), or when f decreased by less than
  // value_tolerance · |f| over the last 5 iterations, or when no descent step is found.
  double gradient_tolerance = 1e-10;
  double value_tolerance = 1e-12;
  double first_step = 0.1;  // |first step|_∞, before any curvature is known
};

struct QuasiNewtonResult {
  Eigen::VectorXd x;
  double value = 0.0;
  int iterations = 0;
  int evaluations = 0;
};

QuasiNewtonResult minimize_bounded_quasi_newton(const SmoothObjective& objective,
                                                const Eigen::VectorXd& start,
                                                const Eigen::VectorXd& lower,
                                                const Eigen::VectorXd& upper,
                                                const QuasiNewtonSettings& settings = {});

}  // namespace riley::history

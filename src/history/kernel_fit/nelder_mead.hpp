#pragma once
// Derivative-free minimization by the Nelder–Mead simplex method (Nelder & Mead 1965, Computer
// Journal 7, 308–313) with the dimension-adapted coefficients of Gao & Han (2012, Comput. Optim.
// Appl. 51, 259–277): reflection 1, expansion 1 + 2/n, contraction 3/4 − 1/(2n), shrink 1 − 1/n.
// It needs only values, so it tolerates the kinks of the I_1 cost (thesis Eq. 3.41). Bounds are
// handled by evaluating f at the projection of each vertex onto the box plus a penalty
// proportional to the distance from the box (the returned point is inside the box).
#include <Eigen/Dense>

#include <functional>

namespace riley::history {

using ValueObjective = std::function<double(const Eigen::VectorXd& x)>;

struct NelderMeadSettings {
  int max_evaluations = 20000;
  double value_tolerance = 1e-13;  // stop when the simplex values spread by less than this · |f|
  double size_tolerance = 1e-12;  // …and its vertices by less than this (absolute, per component)
};

struct NelderMeadResult {
  Eigen::VectorXd x;
  double value = 0.0;
  int evaluations = 0;
};

// `initial_step` (per component) sets the initial simplex x₀, x₀ + step_i e_i.
NelderMeadResult minimize_nelder_mead(const ValueObjective& objective, const Eigen::VectorXd& start,
                                      const Eigen::VectorXd& initial_step,
                                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                      const NelderMeadSettings& settings = {});

}  // namespace riley::history

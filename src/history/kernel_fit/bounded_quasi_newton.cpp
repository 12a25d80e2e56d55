// GCC 12 with -march=native (AVX-512) reports -Wmaybe-uninitialized inside its own intrinsics
// headers when it inlines Eigen's vectorized min/max and reductions (a known false positive of the
// _mm512_undefined_pd pattern); it is silenced for this file only, as in src/recovery.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "history/kernel_fit/bounded_quasi_newton.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <vector>

namespace riley::history {
namespace {

struct CurvaturePair {
  Eigen::VectorXd step;    // s = x_{k+1} − x_k
  Eigen::VectorXd change;  // y = ∇f_{k+1} − ∇f_k
  double inverse_product;  // 1 / (sᵀy)
};

Eigen::VectorXd project(const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper) {
  return x.cwiseMax(lower).cwiseMin(upper);
}

// H ∇f by the L-BFGS two-loop recursion (Nocedal & Wright, Algorithm 7.4), H₀ = γ I with
// γ = sᵀy / yᵀy of the newest pair.
Eigen::VectorXd inverse_hessian_times(const std::deque<CurvaturePair>& pairs,
                                      const Eigen::VectorXd& gradient) {
  Eigen::VectorXd q = gradient;
  std::vector<double> alpha(pairs.size());
  for (std::size_t k = pairs.size(); k-- > 0;) {
    alpha[k] = pairs[k].inverse_product * pairs[k].step.dot(q);
    q -= alpha[k] * pairs[k].change;
  }
  const CurvaturePair& newest = pairs.back();
  q *= 1.0 / (newest.inverse_product * newest.change.squaredNorm());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const double beta = pairs[k].inverse_product * pairs[k].change.dot(q);
    q += (alpha[k] - beta) * pairs[k].step;
  }
  return q;
}

}  // namespace

QuasiNewtonResult minimize_bounded_quasi_newton(const SmoothObjective& objective,
                                                const Eigen::VectorXd& start,
                                                const Eigen::VectorXd& lower,
                                                const Eigen::VectorXd& upper,
                                                const QuasiNewtonSettings& settings) {
  const Eigen::Index n = start.size();
  if (lower.size() != n || upper.size() != n) {
    throw std::invalid_argument("minimize_bounded_quasi_newton: inconsistent sizes");
  }
  QuasiNewtonResult result;
  Eigen::VectorXd x = project(start, lower, upper);
  Eigen::VectorXd gradient(n);
  double value = objective(x, gradient);
  result.evaluations = 1;
  if (!std::isfinite(value)) {
    result.x = x;
    result.value = value;
    return result;
  }
  std::deque<CurvaturePair> pairs;
  std::vector<double> values{value};
  Eigen::VectorXd trial_gradient(n);

  for (int iteration = 0; iteration < settings.max_iterations; ++iteration) {
    result.iterations = iteration;
    const Eigen::VectorXd projected_gradient = x - project(x - gradient, lower, upper);
    const double stationarity = projected_gradient.lpNorm<Eigen::Infinity>();
    if (stationarity <= settings.gradient_tolerance * std::abs(value)) break;

    // ε-binding set (Bertsekas 1982): near a bound and pushed out of the box by −∇f.
    const double epsilon = std::min(1e-8, stationarity);
    Eigen::VectorXd mask = Eigen::VectorXd::Ones(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      if ((x(i) - lower(i) <= epsilon && gradient(i) > 0.0) ||
          (upper(i) - x(i) <= epsilon && gradient(i) < 0.0)) {
        mask(i) = 0.0;
      }
    }
    const Eigen::VectorXd free_gradient = gradient.cwiseProduct(mask);
    const double free_norm = free_gradient.lpNorm<Eigen::Infinity>();
    if (free_norm == 0.0) break;

    bool accepted = false;
    const int attempts = pairs.empty() ? 1 : 2;
    for (int attempt = 0; attempt < attempts && !accepted; ++attempt) {
      Eigen::VectorXd direction;
      if (!pairs.empty()) {
        direction = -inverse_hessian_times(pairs, gradient).cwiseProduct(mask);
        if (!(direction.dot(gradient) < 0.0) || !direction.allFinite()) pairs.clear();
      }
      if (pairs.empty()) direction = -free_gradient * (settings.first_step / free_norm);

      double step_length = 1.0;
      for (int backtrack = 0; backtrack < 60; ++backtrack) {
        const Eigen::VectorXd trial = project(x + step_length * direction, lower, upper);
        const double predicted = gradient.dot(trial - x);
        if (predicted < 0.0) {
          const double trial_value = objective(trial, trial_gradient);
          ++result.evaluations;
          if (std::isfinite(trial_value) && trial_value <= value + 1e-4 * predicted) {
            CurvaturePair pair{trial - x, trial_gradient - gradient, 0.0};
            const double product = pair.step.dot(pair.change);
            if (product > 1e-12 * pair.step.norm() * pair.change.norm()) {
              pair.inverse_product = 1.0 / product;
              pairs.push_back(std::move(pair));
              if (static_cast<int>(pairs.size()) > settings.memory) pairs.pop_front();
            }
            x = trial;
            value = trial_value;
            gradient = trial_gradient;
            accepted = true;
            break;
          }
        }
        step_length *= 0.5;
      }
      if (!accepted) pairs.clear();  // retry once along the scaled steepest descent
    }
    if (!accepted) break;
    values.push_back(value);
    const std::size_t k = values.size();
    if (k > 5 && values[k - 6] - value <= settings.value_tolerance * std::abs(value)) break;
  }
  result.x = x;
  result.value = value;
  return result;
}

}  // namespace riley::history

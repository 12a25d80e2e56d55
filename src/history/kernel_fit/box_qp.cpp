// GCC 12 with -march=native (AVX-512) reports -Wmaybe-uninitialized inside its own intrinsics
// headers when it inlines Eigen's vectorized min/max and reductions (a known false positive of the
// _mm512_undefined_pd pattern); it is silenced for this file only, as in src/recovery.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "history/kernel_fit/box_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace riley::history {
namespace {

enum class Bound { free, lower, upper };

double gradient_scale(const Eigen::VectorXd& linear) {
  return std::max(1.0, linear.lpNorm<Eigen::Infinity>());
}

}  // namespace

double box_qp_kkt_violation(const Eigen::MatrixXd& matrix, const Eigen::VectorXd& linear,
                            const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                            const Eigen::VectorXd& x) {
  const Eigen::VectorXd gradient = matrix * x - linear;
  double violation = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (x(i) < lower(i) || x(i) > upper(i)) return std::numeric_limits<double>::infinity();
    const bool at_lower = x(i) == lower(i);
    const bool at_upper = x(i) == upper(i);
    double v = std::abs(gradient(i));
    if (at_lower && at_upper)
      v = 0.0;  // a fixed variable
    else if (at_lower)
      v = std::max(0.0, -gradient(i));
    else if (at_upper)
      v = std::max(0.0, gradient(i));
    violation = std::max(violation, v);
  }
  return violation / gradient_scale(linear);
}

BoxQpResult solve_box_qp(const Eigen::MatrixXd& matrix, const Eigen::VectorXd& linear,
                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                         const Eigen::VectorXd& start) {
  const Eigen::Index n = linear.size();
  if (matrix.rows() != n || matrix.cols() != n || lower.size() != n || upper.size() != n ||
      (start.size() != 0 && start.size() != n)) {
    throw std::invalid_argument("solve_box_qp: inconsistent sizes");
  }
  if ((lower.array() > upper.array()).any()) {
    throw std::invalid_argument("solve_box_qp: a lower bound exceeds its upper bound");
  }
  // Start: the given point, or the unconstrained minimizer, clamped into the box; the working set
  // is the set of bounds active there (any subset of the active bounds is a valid start).
  Eigen::VectorXd x = start.size() == n ? start : Eigen::VectorXd(matrix.ldlt().solve(linear));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(x(i))) x(i) = lower(i);
  }
  x = x.cwiseMax(lower).cwiseMin(upper);
  std::vector<Bound> working(static_cast<std::size_t>(n), Bound::free);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (x(i) == lower(i))
      working[static_cast<std::size_t>(i)] = Bound::lower;
    else if (x(i) == upper(i))
      working[static_cast<std::size_t>(i)] = Bound::upper;
  }

  // Multipliers below this are rounding, not a reason to release a bound (avoids cycling).
  const double tolerance = 1e-13 * gradient_scale(linear);
  BoxQpResult result;
  const int max_iterations = 100 + 20 * static_cast<int>(n);
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    result.iterations = iteration + 1;
    std::vector<Eigen::Index> free;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (working[static_cast<std::size_t>(i)] == Bound::free) free.push_back(i);
    }
    const Eigen::VectorXd gradient = matrix * x - linear;
    bool at_subspace_minimum = free.empty();
    if (!free.empty()) {
      const Eigen::Index f = static_cast<Eigen::Index>(free.size());
      Eigen::MatrixXd block(f, f);
      Eigen::VectorXd rhs(f);
      for (Eigen::Index r = 0; r < f; ++r) {
        rhs(r) = -gradient(free[static_cast<std::size_t>(r)]);
        for (Eigen::Index c = 0; c < f; ++c) {
          block(r, c) =
              matrix(free[static_cast<std::size_t>(r)], free[static_cast<std::size_t>(c)]);
        }
      }
      Eigen::VectorXd step = block.ldlt().solve(rhs);
      if (!step.allFinite()) step = rhs;  // singular block: steepest descent on the free set
      // Longest feasible fraction of the step, and the bound that blocks it.
      double fraction = 1.0;
      Eigen::Index blocking = -1;
      Bound blocking_bound = Bound::free;
      for (Eigen::Index r = 0; r < f; ++r) {
        const Eigen::Index i = free[static_cast<std::size_t>(r)];
        if (step(r) < 0.0 && (lower(i) - x(i)) / step(r) < fraction) {
          fraction = std::max(0.0, (lower(i) - x(i)) / step(r));
          blocking = i;
          blocking_bound = Bound::lower;
        } else if (step(r) > 0.0 && (upper(i) - x(i)) / step(r) < fraction) {
          fraction = std::max(0.0, (upper(i) - x(i)) / step(r));
          blocking = i;
          blocking_bound = Bound::upper;
        }
      }
      for (Eigen::Index r = 0; r < f; ++r) {
        const Eigen::Index i = free[static_cast<std::size_t>(r)];
        x(i) = std::clamp(x(i) + fraction * step(r), lower(i), upper(i));
      }
      if (blocking >= 0) {
        x(blocking) = blocking_bound == Bound::lower ? lower(blocking) : upper(blocking);
        working[static_cast<std::size_t>(blocking)] = blocking_bound;
      } else {
        at_subspace_minimum = true;
      }
    }
    if (!at_subspace_minimum) continue;
    // Multipliers of the working bounds: g_i ≥ 0 at a lower bound, g_i ≤ 0 at an upper bound.
    const Eigen::VectorXd g = matrix * x - linear;
    Eigen::Index release = -1;
    double worst = tolerance;
    for (Eigen::Index i = 0; i < n; ++i) {
      const Bound bound = working[static_cast<std::size_t>(i)];
      if (lower(i) == upper(i)) continue;
      const double violation = bound == Bound::lower ? -g(i) : bound == Bound::upper ? g(i) : 0.0;
      if (violation > worst) {
        worst = violation;
        release = i;
      }
    }
    if (release < 0) {
      result.converged = true;
      break;
    }
    working[static_cast<std::size_t>(release)] = Bound::free;
  }
  result.x = x;
  result.value = 0.5 * x.dot(matrix * x) - linear.dot(x);
  return result;
}

}  // namespace riley::history

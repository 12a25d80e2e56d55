// GCC 12 with -march=native (AVX-512) reports -Wmaybe-uninitialized inside its own intrinsics
// headers when it inlines Eigen's vectorized min/max and reductions (a known false positive of the
// _mm512_undefined_pd pattern); it is silenced for this file only, as in src/recovery.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "history/kernel_fit/nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace riley::history {

NelderMeadResult minimize_nelder_mead(const ValueObjective& objective, const Eigen::VectorXd& start,
                                      const Eigen::VectorXd& initial_step,
                                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                      const NelderMeadSettings& settings) {
  const Eigen::Index n = start.size();
  if (initial_step.size() != n || lower.size() != n || upper.size() != n || n == 0) {
    throw std::invalid_argument("minimize_nelder_mead: inconsistent sizes");
  }
  const double dimension = static_cast<double>(n);
  const double reflection = 1.0;
  const double expansion = 1.0 + 2.0 / dimension;
  const double contraction = 0.75 - 0.5 / dimension;
  const double shrink = 1.0 - 1.0 / dimension;

  NelderMeadResult result;
  // f at the projection onto the box, plus a penalty growing with the distance from it.
  auto penalized = [&](const Eigen::VectorXd& x) {
    const Eigen::VectorXd inside = x.cwiseMax(lower).cwiseMin(upper);
    const double value = objective(inside);
    ++result.evaluations;
    if (!std::isfinite(value)) return std::numeric_limits<double>::infinity();
    const double distance = (x - inside).lpNorm<1>();
    return value + 10.0 * distance * (std::abs(value) + 1e-300);
  };

  std::vector<Eigen::VectorXd> vertex(static_cast<std::size_t>(n) + 1, start);
  std::vector<double> value(vertex.size());
  for (Eigen::Index i = 0; i < n; ++i)
    vertex[static_cast<std::size_t>(i) + 1](i) += initial_step(i);
  for (std::size_t k = 0; k < vertex.size(); ++k) value[k] = penalized(vertex[k]);

  std::vector<std::size_t> order(vertex.size());
  while (result.evaluations < settings.max_evaluations) {
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t p, std::size_t q) { return value[p] < value[q]; });
    const std::size_t best = order.front();
    const std::size_t worst = order.back();
    const std::size_t second_worst = order[order.size() - 2];

    double size = 0.0;
    for (const Eigen::VectorXd& v : vertex)
      size = std::max(size, (v - vertex[best]).lpNorm<Eigen::Infinity>());
    if (value[worst] - value[best] <= settings.value_tolerance * std::abs(value[best]) &&
        size <= settings.size_tolerance) {
      break;
    }

    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(n);
    for (std::size_t k = 0; k < vertex.size(); ++k) {
      if (k != worst) centroid += vertex[k];
    }
    centroid /= dimension;

    const Eigen::VectorXd reflected = centroid + reflection * (centroid - vertex[worst]);
    const double reflected_value = penalized(reflected);
    if (reflected_value < value[best]) {
      const Eigen::VectorXd expanded = centroid + expansion * (reflected - centroid);
      const double expanded_value = penalized(expanded);
      if (expanded_value < reflected_value) {
        vertex[worst] = expanded;
        value[worst] = expanded_value;
      } else {
        vertex[worst] = reflected;
        value[worst] = reflected_value;
      }
      continue;
    }
    if (reflected_value < value[second_worst]) {
      vertex[worst] = reflected;
      value[worst] = reflected_value;
      continue;
    }
    // Contraction: outside if the reflection improved on the worst vertex, inside otherwise.
    const bool outside = reflected_value < value[worst];
    const Eigen::VectorXd contracted =
        outside ? Eigen::VectorXd(centroid + contraction * (reflected - centroid))
                : Eigen::VectorXd(centroid + contraction * (vertex[worst] - centroid));
    const double contracted_value = penalized(contracted);
    if (contracted_value < (outside ? reflected_value : value[worst])) {
      vertex[worst] = contracted;
      value[worst] = contracted_value;
      continue;
    }
    for (std::size_t k = 0; k < vertex.size(); ++k) {
      if (k == best) continue;
      vertex[k] = vertex[best] + shrink * (vertex[k] - vertex[best]);
      value[k] = penalized(vertex[k]);
    }
  }
  const std::size_t best =
      static_cast<std::size_t>(std::min_element(value.begin(), value.end()) - value.begin());
  result.x = vertex[best].cwiseMax(lower).cwiseMin(upper);
  result.value = objective(result.x);
  ++result.evaluations;
  return result;
}

}  // namespace riley::history

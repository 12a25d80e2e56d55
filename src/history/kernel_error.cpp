#include "history/kernel_error.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "history/gauss_legendre.hpp"

namespace riley::history {
namespace {

void check(const KernelTable& kernel) {
  if (kernel.a.size() != kernel.t_normalized.size()) {
    throw std::invalid_argument("kernel table: a and t̃ must have the same length");
  }
  for (const double t : kernel.t_normalized) {
    if (!(t > 0.0)) {
      throw std::invalid_argument("kernel table: every t̃_i must be > 0");
    }
  }
}

double largest_time(const KernelTable& kernel) {
  double largest = 1.0;
  for (const double t : kernel.t_normalized) {
    largest = std::max(largest, t);
  }
  return largest;
}

}  // namespace

double kernel_error(const KernelTable& kernel, double tau) {
  double tail = 0.0;
  for (std::size_t i = 0; i < kernel.size(); ++i) {
    const double t = kernel.t_normalized[i];
    tail += kernel.a[i] / std::sqrt(t) * std::exp(0.5 * (1.0 - tau / t));
  }
  return 1.0 / std::sqrt(tau) - tail;
}

double kernel_error_derivative(const KernelTable& kernel, double tau) {
  double tail = 0.0;
  for (std::size_t i = 0; i < kernel.size(); ++i) {
    const double t = kernel.t_normalized[i];
    tail += 0.5 * kernel.a[i] / (t * std::sqrt(t)) * std::exp(0.5 * (1.0 - tau / t));
  }
  return -0.5 / (tau * std::sqrt(tau)) + tail;
}

I1Bound i1_bound(const KernelTable& kernel) {
  check(kernel);
  I1Bound bound;
  const double far = 200.0 * largest_time(kernel);
  constexpr int kSamplesPerDecade = 1000;
  const int samples = static_cast<int>(std::ceil(std::log10(far) * kSamplesPerDecade));
  const double ratio = std::pow(far, 1.0 / samples);

  double left = 1.0;
  double left_slope = kernel_error_derivative(kernel, left);
  for (int k = 1; k <= samples; ++k) {
    const double right = (k == samples) ? far : left * ratio;
    const double right_slope = kernel_error_derivative(kernel, right);
    if ((left_slope < 0.0) != (right_slope < 0.0) && left_slope != 0.0) {
      double low = left;
      double high = right;
      for (int iteration = 0; iteration < 200 && high - low > 4e-16 * high; ++iteration) {
        const double middle = 0.5 * (low + high);
        if ((kernel_error_derivative(kernel, middle) < 0.0) == (left_slope < 0.0)) {
          low = middle;
        } else {
          high = middle;
        }
      }
      bound.extrema.push_back(0.5 * (low + high));
    }
    left = right;
    left_slope = right_slope;
  }

  bound.at_window = std::abs(kernel_error(kernel, 1.0));
  double previous = kernel_error(kernel, 1.0);
  for (const double extremum : bound.extrema) {
    const double value = kernel_error(kernel, extremum);
    bound.variation += std::abs(value - previous);
    previous = value;
  }
  bound.variation += std::abs(kernel_error(kernel, far) - previous);
  bound.variation += std::abs(kernel_error(kernel, far));  // [far, ∞): monotone down to 0
  bound.value = bound.at_window + bound.variation;
  return bound;
}

// e_K'(τ) = −½ τ^{−3/2} + Σ b_i e^{−λ_i τ}, b_i = ½ a_i t̃_i^{−3/2} e^{1/2}, λ_i = 1/(2 t̃_i).
double i2_cost(const KernelTable& kernel) {
  check(kernel);
  const double e_at_window = kernel_error(kernel, 1.0);
  double integral = 1.0 / 8.0;  // ∫_1^∞ ¼ τ^{−3}
  const std::size_t m = kernel.size();
  for (std::size_t i = 0; i < m; ++i) {
    const double t_i = kernel.t_normalized[i];
    const double b_i = 0.5 * kernel.a[i] / (t_i * std::sqrt(t_i)) * std::exp(0.5);
    const double lambda_i = 0.5 / t_i;
    // Cross term −b_i ∫_1^∞ τ^{−3/2} e^{−λτ} = −b_i (2e^{−λ} − 2√(πλ) erfc(√λ)).
    integral -= b_i * (2.0 * std::exp(-lambda_i) - 2.0 * std::sqrt(std::numbers::pi * lambda_i) *
                                                       std::erfc(std::sqrt(lambda_i)));
    for (std::size_t j = 0; j < m; ++j) {
      const double t_j = kernel.t_normalized[j];
      const double b_j = 0.5 * kernel.a[j] / (t_j * std::sqrt(t_j)) * std::exp(0.5);
      const double lambda = lambda_i + 0.5 / t_j;
      integral += b_i * b_j * std::exp(-lambda) / lambda;
    }
  }
  return e_at_window * e_at_window + integral;
}

double i2t_cost(const KernelTable& kernel) {
  check(kernel);
  const double e_at_window = kernel_error(kernel, 1.0);
  double integral = 0.25;  // ∫_1^∞ τ · ¼ τ^{−3}
  const std::size_t m = kernel.size();
  for (std::size_t i = 0; i < m; ++i) {
    const double t_i = kernel.t_normalized[i];
    const double b_i = 0.5 * kernel.a[i] / (t_i * std::sqrt(t_i)) * std::exp(0.5);
    const double lambda_i = 0.5 / t_i;
    // Cross term −b_i ∫_1^∞ τ^{−1/2} e^{−λτ} = −b_i √(π/λ) erfc(√λ).
    integral -= b_i * std::sqrt(std::numbers::pi / lambda_i) * std::erfc(std::sqrt(lambda_i));
    for (std::size_t j = 0; j < m; ++j) {
      const double t_j = kernel.t_normalized[j];
      const double b_j = 0.5 * kernel.a[j] / (t_j * std::sqrt(t_j)) * std::exp(0.5);
      const double lambda = lambda_i + 0.5 / t_j;
      integral += b_i * b_j * std::exp(-lambda) * (1.0 / lambda + 1.0 / (lambda * lambda));
    }
  }
  return e_at_window * e_at_window + integral;
}

QuadraticCost i2t_quadratic_form(const std::vector<double>& t_normalized) {
  for (const double t : t_normalized) {
    if (!(t > 0.0)) {
      throw std::invalid_argument("i2t_quadratic_form: every t̃_i must be > 0");
    }
  }
  const int m = static_cast<int>(t_normalized.size());
  QuadraticCost cost;
  cost.size = m;
  cost.matrix.assign(static_cast<std::size_t>(m) * m, 0.0);
  cost.linear.assign(m, 0.0);
  cost.constant = 1.25;  // K_B(1)² + ∫_1^∞ τ (−½ τ^{−3/2})² dτ = 1 + 1/4
  // K̃_i(1) = t̃_i^{−1/2} e^{(1 − 1/t̃_i)/2}; K̃_i'(τ) = −b_i e^{−λ_i τ}, b_i = ½ t̃_i^{−3/2} e^{1/2},
  // λ_i = 1/(2t̃_i).
  auto at_window = [](double t) { return std::exp(0.5 * (1.0 - 1.0 / t)) / std::sqrt(t); };
  for (int i = 0; i < m; ++i) {
    const double t_i = t_normalized[i];
    const double at_window_i = at_window(t_i);
    const double b_i = 0.5 / (t_i * std::sqrt(t_i)) * std::exp(0.5);
    const double lambda_i = 0.5 / t_i;
    // ∫_1^∞ τ K_B' K̃_i' = ∫ τ (−½ τ^{−3/2})(−b_i e^{−λτ}) = ½ b_i √(π/λ) erfc(√λ).
    const double cross =
        0.5 * b_i * std::sqrt(std::numbers::pi / lambda_i) * std::erfc(std::sqrt(lambda_i));
    cost.linear[i] = 2.0 * (at_window_i + cross);
    for (int j = 0; j < m; ++j) {
      const double t_j = t_normalized[j];
      const double b_j = 0.5 / (t_j * std::sqrt(t_j)) * std::exp(0.5);
      const double lambda = lambda_i + 0.5 / t_j;
      const double pair = b_i * b_j * std::exp(-lambda) * (1.0 / lambda + 1.0 / (lambda * lambda));
      cost.matrix[static_cast<std::size_t>(i) * m + j] =
          2.0 * (at_window_i * at_window(t_j) + pair);
    }
  }
  return cost;
}

double periodic_error(const KernelTable& kernel, double window, int phases) {
  check(kernel);
  if (!(window > 0.0)) {
    throw std::invalid_argument("periodic_error: the window t_w must be > 0");
  }
  if (phases < 1) {
    throw std::invalid_argument("periodic_error: need at least one phase");
  }
  using Complex = std::complex<double>;
  // ∫_0^{√t_w} e^{iu²} du: panels of width ≤ 1/√t_w keep the phase change per panel ≤ 2.
  const double upper = std::sqrt(window);
  const int panels = std::max(1, static_cast<int>(std::ceil(window)));
  const GaussLegendreRule rule = gauss_legendre(24);
  Complex head(0.0, 0.0);
  const double width = upper / panels;
  for (int p = 0; p < panels; ++p) {
    const double center = (p + 0.5) * width;
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      const double u = center + 0.5 * width * rule.nodes[k];
      head += 0.5 * width * rule.weights[k] * Complex(std::cos(u * u), std::sin(u * u));
    }
  }
  const double half_root_pi = std::sqrt(0.5 * std::numbers::pi);
  Complex amplitude = Complex(half_root_pi, half_root_pi) - 2.0 * head;
  for (std::size_t i = 0; i < kernel.size(); ++i) {
    const double t_i = kernel.t_normalized[i] * window;
    const Complex exponent(-0.5 / t_i, 1.0);
    amplitude +=
        kernel.a[i] * std::sqrt(std::numbers::e / t_i) * std::exp(exponent * window) / exponent;
  }
  double sum = 0.0;
  for (int p = 0; p < phases; ++p) {
    const double t = 2.0 * std::numbers::pi * (1.0 - static_cast<double>(p) / phases);
    sum += std::abs(std::sin(t) * amplitude.real() - std::cos(t) * amplitude.imag());
  }
  return sum / phases;
}

}  // namespace riley::history

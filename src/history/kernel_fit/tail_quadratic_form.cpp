#include "history/kernel_fit/tail_quadratic_form.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace riley::history {
namespace {

using LD = long double;

constexpr LD kPi = std::numbers::pi_v<LD>;
constexpr LD kE = std::numbers::e_v<LD>;

// u(λ) = e^{−λ} − √(πλ) erfc(√λ) = ∫_1^∞ ½ τ^{−3/2} e^{−λτ} dτ, the I_2 cross integral C_i / q_i.
// For large λ the two terms cancel to O(e^{−λ}/(2λ)); there the asymptotic series of erfc
// (Abramowitz & Stegun 7.1.23) gives u = e^{−λ} Σ_{n≥1} (−1)^{n+1} (2n−1)!!/(2λ)^n.
LD i2_cross_factor(LD lambda) {
  if (lambda < 200.0L) {
    return std::exp(-lambda) - std::sqrt(kPi * lambda) * std::erfc(std::sqrt(lambda));
  }
  // 12 terms: the omitted one is 23!!/(2λ)^12 ≤ 2e-20 relative at λ = 200.
  LD term = 1.0L;
  LD sum = 0.0L;
  for (int n = 1; n <= 12; ++n) {
    term *= (2.0L * n - 1.0L) / (2.0L * lambda);
    sum += (n % 2 == 1 ? term : -term);
  }
  return std::exp(-lambda) * sum;
}

// G(Λ) and dG/dΛ for the two weights.
struct PairIntegral {
  LD value;
  LD derivative;
};

PairIntegral pair_integral(SmoothKernelCost cost, LD total_rate) {
  const LD decay = std::exp(-total_rate);
  const LD inverse = 1.0L / total_rate;
  if (cost == SmoothKernelCost::i2t) {
    // ∫_1^∞ τ e^{−Λτ} dτ = e^{−Λ}(1/Λ + 1/Λ²).
    return {decay * (inverse + inverse * inverse),
            -decay * (inverse + 2.0L * inverse * inverse + 2.0L * inverse * inverse * inverse)};
  }
  // ∫_1^∞ e^{−Λτ} dτ = e^{−Λ}/Λ.
  return {decay * inverse, -decay * (inverse + inverse * inverse)};
}

// C_i and dC_i/dλ_i (see the header).
PairIntegral cross_integral(SmoothKernelCost cost, LD lambda) {
  const LD root = std::sqrt(lambda);
  const LD tail = std::erfc(root);
  if (cost == SmoothKernelCost::i2t) {
    const LD scale = std::sqrt(kPi * kE / 2.0L);
    return {scale * lambda * tail, scale * (tail - std::sqrt(lambda / kPi) * std::exp(-lambda))};
  }
  // C = √(2e) λ^{3/2} u(λ), u' = −(√π / (2√λ)) erfc(√λ).
  const LD scale = std::sqrt(2.0L * kE);
  const LD u = i2_cross_factor(lambda);
  return {scale * lambda * root * u,
          scale * (1.5L * root * u - 0.5L * std::sqrt(kPi) * lambda * tail)};
}

}  // namespace

TailQuadraticForm tail_quadratic_form(SmoothKernelCost cost,
                                      const std::vector<double>& t_normalized,
                                      bool with_derivatives) {
  const Eigen::Index m = static_cast<Eigen::Index>(t_normalized.size());
  std::vector<LD> lambda(t_normalized.size());
  std::vector<LD> at_window(t_normalized.size());  // k_i
  std::vector<LD> slope(t_normalized.size());      // q_i
  for (std::size_t i = 0; i < t_normalized.size(); ++i) {
    const LD t = t_normalized[i];
    if (!(t > 0.0L) || !std::isfinite(t_normalized[i])) {
      throw std::invalid_argument("tail_quadratic_form: every t̃_i must be finite and > 0");
    }
    lambda[i] = 0.5L / t;
    at_window[i] = std::exp(0.5L * (1.0L - 1.0L / t)) / std::sqrt(t);
    slope[i] = 0.5L * std::sqrt(kE) / (t * std::sqrt(t));
  }

  TailQuadraticForm form;
  form.matrix.resize(m, m);
  form.linear.resize(m);
  form.constant = cost == SmoothKernelCost::i2t ? 1.25L : 1.125L;  // K_B(1)² + ∫ w (K_B')²
  if (with_derivatives) {
    form.matrix_row_derivative.resize(m, m);
    form.linear_derivative.resize(m);
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    const PairIntegral cross = cross_integral(cost, lambda[ui]);
    form.linear(i) = 2.0L * (at_window[ui] + cross.value);
    // d/ds = −λ d/dλ: dk/ds = k (λ − ½), dq/ds = −(3/2) q.
    const LD at_window_derivative = at_window[ui] * (lambda[ui] - 0.5L);
    if (with_derivatives) {
      form.linear_derivative(i) = 2.0L * (at_window_derivative - lambda[ui] * cross.derivative);
    }
    for (Eigen::Index j = 0; j < m; ++j) {
      const std::size_t uj = static_cast<std::size_t>(j);
      const PairIntegral pair = pair_integral(cost, lambda[ui] + lambda[uj]);
      const LD slopes = slope[ui] * slope[uj];
      form.matrix(i, j) = 2.0L * (at_window[ui] * at_window[uj] + slopes * pair.value);
      if (with_derivatives) {
        form.matrix_row_derivative(i, j) =
            2.0L * (at_window_derivative * at_window[uj] - 1.5L * slopes * pair.value -
                    lambda[ui] * slopes * pair.derivative);
      }
    }
  }
  return form;
}

long double quadratic_form_value(const TailQuadraticForm& form, const Eigen::VectorXd& a) {
  const LongDoubleVector x = a.cast<LD>();
  return form.constant - form.linear.dot(x) + 0.5L * x.dot(form.matrix * x);
}

SmoothCostGradient smooth_cost_gradient(const TailQuadraticForm& form, const Eigen::VectorXd& a) {
  const LongDoubleVector x = a.cast<LD>();
  const LongDoubleVector product = form.matrix * x;
  SmoothCostGradient result;
  result.value = static_cast<double>(form.constant - form.linear.dot(x) + 0.5L * x.dot(product));
  result.weights = (product - form.linear).cast<double>();
  const LongDoubleVector row = form.matrix_row_derivative * x;
  result.log_times = (x.array() * (row - form.linear_derivative).array()).matrix().cast<double>();
  return result;
}

}  // namespace riley::history

#include "history/kernel_fit/i1_cost.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace riley::history {
namespace {

// a_i K̃_i(τ̃) = amplitude_i e^{−rate_i τ̃}, amplitude_i = a_i √(e/t̃_i), rate_i = 1/(2 t̃_i).
struct TailTerms {
  std::vector<double> amplitude;
  std::vector<double> rate;
  std::vector<double> weight_one;  // √(e/t̃_i): amplitude for a_i = 1
};

TailTerms tail_terms(const Eigen::VectorXd& a, const Eigen::VectorXd& t) {
  if (a.size() != t.size()) throw std::invalid_argument("i1_cost: a and t̃ differ in length");
  TailTerms terms;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    if (!(t(i) > 0.0) || !std::isfinite(t(i))) {
      throw std::invalid_argument("i1_cost: every t̃_i must be finite and > 0");
    }
    const double one = std::sqrt(std::numbers::e / t(i));
    terms.weight_one.push_back(one);
    terms.amplitude.push_back(a(i) * one);
    terms.rate.push_back(0.5 / t(i));
  }
  return terms;
}

double error_value(const TailTerms& k, double tau) {
  double tail = 0.0;
  for (std::size_t i = 0; i < k.rate.size(); ++i)
    tail += k.amplitude[i] * std::exp(-k.rate[i] * tau);
  return 1.0 / std::sqrt(tau) - tail;
}

double error_slope(const TailTerms& k, double tau) {
  double tail = 0.0;
  for (std::size_t i = 0; i < k.rate.size(); ++i) {
    tail += k.amplitude[i] * k.rate[i] * std::exp(-k.rate[i] * tau);
  }
  return -0.5 / (tau * std::sqrt(tau)) + tail;
}

double error_curvature(const TailTerms& k, double tau) {
  double tail = 0.0;
  for (std::size_t i = 0; i < k.rate.size(); ++i) {
    tail += k.amplitude[i] * k.rate[i] * k.rate[i] * std::exp(-k.rate[i] * tau);
  }
  return 0.75 / (tau * tau * std::sqrt(tau)) - tail;
}

// The zero of e_K' in [low, high] (opposite signs at the ends): Newton steps on e_K', bisection
// whenever a step leaves the bracket. e_K(r) is stationary at the zero, so an error δ in r changes
// e_K(r) by O(δ²): 1e-13 relative in r is ample.
double refine_zero(const TailTerms& k, double low, double high, bool low_negative) {
  double x = 0.5 * (low + high);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double slope = error_slope(k, x);
    if (slope == 0.0) return x;
    if ((slope < 0.0) == low_negative)
      low = x;
    else
      high = x;
    const double curvature = error_curvature(k, x);
    double next = curvature != 0.0 ? x - slope / curvature : 0.5 * (low + high);
    if (!(next > low && next < high)) next = 0.5 * (low + high);
    if (std::abs(next - x) <= 1e-13 * x || high - low <= 1e-13 * x) return next;
    x = next;
  }
  return x;
}

// The extrema r_1 … r_q of e_K in (1, ∞), ascending.
std::vector<double> error_extrema(const TailTerms& k, int samples_per_decade) {
  double largest = 1.0;
  for (const double rate : k.rate) largest = std::max(largest, 0.5 / rate);
  const double far = 100.0 * largest;
  const int samples =
      std::max(1, static_cast<int>(std::ceil(std::log10(far) * samples_per_decade)));
  const double ratio = std::pow(far, 1.0 / samples);
  std::vector<double> extrema;
  double left = 1.0;
  bool left_negative = error_slope(k, left) < 0.0;
  for (int s = 1; s <= samples; ++s) {
    const double right = s == samples ? far : left * ratio;
    const bool right_negative = error_slope(k, right) < 0.0;
    if (right_negative != left_negative) {
      extrema.push_back(refine_zero(k, left, right, left_negative));
    }
    left = right;
    left_negative = right_negative;
  }
  return extrema;
}

double sign(double x) {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

}  // namespace

I1CostGradient i1_cost_gradient(const Eigen::VectorXd& a, const Eigen::VectorXd& t_normalized,
                                const I1CostSettings& settings) {
  const TailTerms k = tail_terms(a, t_normalized);
  const std::vector<double> extrema = error_extrema(k, settings.samples_per_decade);
  const std::size_t q = extrema.size();
  // Nodes r_0 = 1, r_1 … r_q, and e_K there; e_K(∞) = 0.
  std::vector<double> node(q + 1, 1.0);
  std::vector<double> value(q + 2, 0.0);
  value[0] = error_value(k, 1.0);
  for (std::size_t s = 0; s < q; ++s) {
    node[s + 1] = extrema[s];
    value[s + 1] = error_value(k, extrema[s]);
  }
  const double epsilon = settings.window_smoothing;
  const bool with_window = settings.window_term == WindowTerm::included;
  const double window_term = with_window ? std::sqrt(value[0] * value[0] + epsilon * epsilon) : 0.0;
  I1CostGradient result;
  result.extrema = static_cast<int>(q);
  result.value = window_term;
  std::vector<double> jump_sign(q + 1);
  for (std::size_t s = 0; s <= q; ++s) {
    result.value += std::abs(value[s + 1] - value[s]);
    jump_sign[s] = sign(value[s + 1] - value[s]);
  }
  // w_0 = d window_term / d e_K(1) − σ_0, w_s = σ_{s−1} − σ_s.
  const Eigen::Index m = a.size();
  result.weights = Eigen::VectorXd::Zero(m);
  result.log_times = Eigen::VectorXd::Zero(m);
  for (std::size_t s = 0; s <= q; ++s) {
    const double window_sign = window_term > 0.0 ? value[0] / window_term : 0.0;
    const double w = (s == 0 ? window_sign : jump_sign[s - 1]) - jump_sign[s];
    if (w == 0.0) continue;
    const double tau = node[s];
    for (Eigen::Index i = 0; i < m; ++i) {
      const std::size_t ui = static_cast<std::size_t>(i);
      const double decay = std::exp(-k.rate[ui] * tau);
      result.weights(i) -= w * k.weight_one[ui] * decay;
      result.log_times(i) -= w * k.amplitude[ui] * decay * (k.rate[ui] * tau - 0.5);
    }
  }
  return result;
}

double i1_cost(const Eigen::VectorXd& a, const Eigen::VectorXd& t_normalized,
               const I1CostSettings& settings) {
  const TailTerms k = tail_terms(a, t_normalized);
  const std::vector<double> extrema = error_extrema(k, settings.samples_per_decade);
  double previous = error_value(k, 1.0);
  const double epsilon = settings.window_smoothing;
  double total = settings.window_term == WindowTerm::included
                     ? std::sqrt(previous * previous + epsilon * epsilon)
                     : 0.0;
  for (const double r : extrema) {
    const double current = error_value(k, r);
    total += std::abs(current - previous);
    previous = current;
  }
  return total + std::abs(previous);
}

}  // namespace riley::history

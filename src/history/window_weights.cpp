#include "history/window_weights.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "history/gauss_legendre.hpp"

namespace riley::history {
namespace {

// Position of point q in s = (τ_n − τ)/h: s_q = (n − 1 − q) + φ for q < n, s_n = 0.
double position(int q, int intervals, double phi) {
  return q == intervals ? 0.0 : static_cast<double>(intervals - 1 - q) + phi;
}

// s_q − s_r, exact for two grid points (an integer), and formed from small numbers otherwise
// (a stencil that contains τ_n lies within p + 1 points of it).
double separation(int q, int r, int intervals, double phi) {
  if (q != intervals && r != intervals) {
    return static_cast<double>(r - q);
  }
  return position(q, intervals, phi) - position(r, intervals, phi);
}

void check_arguments(int order, int intervals, double phi) {
  if (order < 1 || order > kMaxQuadratureOrder) {
    throw std::invalid_argument("window_weights: order must be 1, 2 or 3");
  }
  if (intervals < order) {
    throw std::invalid_argument("window_weights: need at least `order` intervals");
  }
  if (!(phi > 0.0 && phi <= 1.0)) {
    throw std::invalid_argument("window_weights: φ must be in (0, 1]");
  }
}

}  // namespace

int stencil_start(int order, int intervals, int interval, StencilRule rule) {
  // o_i = clamp(i − ⌊(p−1)/2⌋, 0, n − p): centred stencils for odd p, the extra point to the right
  // for even p. Eq. (B.7) as printed keeps o_i = 0 for i ≤ ⌊p/2⌋; for p = 2 that puts interval 1 on
  // points 0, 1, 2 and does not reproduce Eq. (3.28) for any n ≥ 3 (tested), whereas this rule
  // reproduces (3.27), (3.28) and Daitche's third-order weights exactly.
  const int start = interval - (order - 1) / 2;
  int last_start = intervals - order;
  if (rule == StencilRule::newest_in_last_interval_only && interval < intervals - 1 &&
      intervals - 1 >= order) {
    last_start = intervals - 1 - order;  // grid points τ_0 … τ_{n−1} only
  }
  return std::clamp(start, 0, last_start);
}

void window_weights(int order, int intervals, double phi, std::span<double> mu,
                    StencilRule stencil) {
  check_arguments(order, intervals, phi);
  if (mu.size() != static_cast<std::size_t>(intervals) + 1) {
    throw std::invalid_argument("window_weights: mu must have n + 1 entries");
  }
  std::fill(mu.begin(), mu.end(), 0.0);
  const GaussLegendreRule rule = gauss_legendre(order + 1);
  const int n = intervals;

  for (int i = 0; i < n; ++i) {
    const int first = stencil_start(order, n, i, stencil);
    // The interval [τ_i, τ_{i+1}] is s ∈ [s_{i+1}, s_i]; u = √s ∈ [u_low, u_high].
    const double s_low = position(i + 1, n, phi);
    const double length = (i + 1 == n) ? phi : 1.0;  // s_i − s_{i+1}
    const double u_low = std::sqrt(s_low);
    const double u_high = std::sqrt(s_low + length);
    const double u_width = length / (u_high + u_low);  // u_high − u_low without cancellation

    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      const double u_offset = 0.5 * (1.0 + rule.nodes[k]) * u_width;  // u − u_low
      const double u = u_low + u_offset;
      const double from_low = u_offset * (u + u_low);  // s − s_{i+1} = u² − u_low²
      const double weight =
          rule.weights[k] * 0.5 * u_width * 2.0;  // du measure × (2 du from ds/√s)
      for (int a = first; a <= first + order; ++a) {
        double basis = 1.0;
        for (int b = first; b <= first + order; ++b) {
          if (b == a) {
            continue;
          }
          // (s − s_b)/(s_a − s_b) with s − s_b = (s − s_{i+1}) + (s_{i+1} − s_b).
          basis *= (from_low + separation(i + 1, b, n, phi)) / separation(a, b, n, phi);
        }
        mu[n - a] += weight * basis;
      }
    }
  }
}

std::vector<double> window_weights(int order, int intervals, double phi, StencilRule rule) {
  std::vector<double> mu(static_cast<std::size_t>(intervals) + 1);
  window_weights(order, intervals, phi, mu, rule);
  return mu;
}

}  // namespace riley::history

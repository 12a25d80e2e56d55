#include "reference/sqrt_pole_inverse.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "reference/faddeeva.hpp"

namespace riley::reference {
namespace {

using Complex = std::complex<double>;

constexpr double series_radius = 1.5;  // |α√t| below which the power series is summed

}  // namespace

namespace detail {

// g_m(x) = Σ_{n ≥ 2m−1} x^(n−2m+1) / Γ(n/2 + 1), m ≥ 1, summed as two interleaved series
// (odd and even n); consecutive terms of each have the ratio x² / (n/2 + 1).
Complex remainder_series(Complex x, int m) {
  const Complex x2 = x * x;
  Complex odd_term = 1.0 / std::tgamma(m + 0.5);                      // n = 2m − 1
  Complex even_term = x / std::tgamma(static_cast<double>(m) + 1.0);  // n = 2m
  Complex sum = odd_term + even_term;
  for (int n = 2 * m - 1; n < 400; n += 2) {
    odd_term *= x2 / (0.5 * (n + 2));   // n → n + 2: divide by Γ-ratio (n+2)/2
    even_term *= x2 / (0.5 * (n + 3));  // n + 1 → n + 3
    sum += odd_term + even_term;
    if (std::abs(odd_term) + std::abs(even_term) <=
        std::numeric_limits<double>::epsilon() * 0.25 * std::abs(sum)) {
      break;
    }
  }
  return sum;
}

// Same quantity from E minus its Taylor polynomial: x^(1−2m) [E − Σ_{n=0}^{2m−2} x^n/Γ(n/2+1)].
Complex remainder_closed(Complex x, int m) {
  Complex polynomial = 0.0;
  Complex power = 1.0;
  for (int n = 0; n <= 2 * m - 2; ++n) {
    polynomial += power / std::tgamma(0.5 * n + 1.0);
    power *= x;
  }
  // power = x^(2m−1)
  return (erfcx(-x) - polynomial) / power;
}

}  // namespace detail

Complex exp_erfc(Complex alpha, double t) {
  return erfcx(-alpha * std::sqrt(t));
}

Complex sqrt_pole_inverse(Complex alpha, double t, int inverse_s_power) {
  if (inverse_s_power < 0) throw std::invalid_argument("sqrt_pole_inverse: m must be ≥ 0");
  if (t < 0.0) throw std::invalid_argument("sqrt_pole_inverse: t must be ≥ 0");
  if (inverse_s_power == 0) return alpha * exp_erfc(alpha, t);
  const int m = inverse_s_power;
  const double root_t = std::sqrt(t);
  const Complex x = alpha * root_t;
  const Complex g = std::abs(x) <= series_radius ? detail::remainder_series(x, m)
                                                 : detail::remainder_closed(x, m);
  return std::pow(root_t, 2 * m - 1) * g;
}

}  // namespace riley::reference

#include "reference/faddeeva.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace riley::reference {
namespace {

using Complex = std::complex<double>;

constexpr int weideman_terms = 40;  // N in Weideman (1994); N = 40 reaches double precision
constexpr double continued_fraction_radius = 8.0;
constexpr int continued_fraction_levels = 20;  // enough for |z| ≥ 8 to ~3e-16 (measured)

// Weideman's expansion: w(z) = 2 p(Z) / (L − i z)² + π^(−1/2) / (L − i z), Z = (L + i z)/(L − i z),
// p(Z) = Σ_{n=0}^{N−1} a_{n+1} Z^n, L = (N/√2)^(1/2). The a_n are the Fourier coefficients of
// f(θ) = exp(−L² tan²(θ/2)) (L² + L² tan²(θ/2)) on θ ∈ (−π, π), computed once by a plain DFT on
// 4N points (Weideman 1994, §3 and his MATLAB listing "cef").
struct WeidemanCoefficients {
  double L = 0.0;
  std::array<double, weideman_terms> a{};  // a[n] multiplies Z^n, n = 0..N−1

  WeidemanCoefficients() {
    constexpr int N = weideman_terms;
    constexpr int M = 2 * N;
    L = std::sqrt(N / std::numbers::sqrt2);
    // Samples f_k at θ_k = kπ/M, k = −M+1..M−1, plus f(±π) = 0.
    std::array<double, 2 * M> samples{};  // index j ↔ k = j − M + 1 ... stored as periodic grid
    // Periodic grid of 2M points θ_j = (j − M)π/M, j = 0..2M−1 (θ_0 = −π where f = 0).
    for (int j = 1; j < 2 * M; ++j) {
      const double theta = (j - M) * std::numbers::pi / M;
      const double t = L * std::tan(theta / 2.0);
      samples[j] = std::exp(-t * t) * (L * L + t * t);
    }
    samples[0] = 0.0;
    // Fourier cosine coefficients c_n = (1/2M) Σ_j f(θ_j) cos(n θ_j) (f is even in θ).
    for (int n = 1; n <= N; ++n) {
      double sum = 0.0;
      for (int j = 0; j < 2 * M; ++j) {
        const double theta = (j - M) * std::numbers::pi / M;
        sum += samples[j] * std::cos(n * theta);
      }
      a[n - 1] = sum / (2 * M);
    }
  }
};

const WeidemanCoefficients& weideman_coefficients() {
  static const WeidemanCoefficients coefficients;
  return coefficients;
}

Complex weideman_upper(Complex z) {
  const auto& c = weideman_coefficients();
  const Complex i(0.0, 1.0);
  const Complex denominator = c.L - i * z;
  const Complex Z = (c.L + i * z) / denominator;
  Complex p = 0.0;
  for (int n = weideman_terms - 1; n >= 0; --n) p = p * Z + c.a[n];  // Horner
  return 2.0 * p / (denominator * denominator) + (1.0 / std::sqrt(std::numbers::pi)) / denominator;
}

Complex continued_fraction_upper(Complex z) {
  Complex tail = 0.0;
  for (int n = continued_fraction_levels; n >= 1; --n) tail = (0.5 * n) / (z - tail);
  return Complex(0.0, 1.0 / std::sqrt(std::numbers::pi)) / (z - tail);
}

Complex faddeeva_upper(Complex z) {
  return std::abs(z) < continued_fraction_radius ? weideman_upper(z) : continued_fraction_upper(z);
}

}  // namespace

Complex faddeeva_w(Complex z) {
  if (z.imag() >= 0.0) return faddeeva_upper(z);
  // Reflection (Abramowitz & Stegun ch. 7): w(−z) = 2 exp(−z²) − w(z).
  return 2.0 * std::exp(-z * z) - faddeeva_upper(-z);
}

Complex erfcx(Complex z) {
  return faddeeva_w(Complex(-z.imag(), z.real()));
}

}  // namespace riley::reference

// Kernel-approximation error routines (thesis Eq. 3.38–3.45, 3.68) against independent quadrature.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "history/kernel_error.hpp"
#include "history/kernel_table.hpp"
#include "long_double_quadrature.hpp"
#include "reference/fresnel.hpp"

namespace riley::history {
namespace {

using LD = long double;

LD error_derivative_ld(const KernelTable& k, LD tau) {
  LD tail = 0.0L;
  for (std::size_t i = 0; i < k.size(); ++i) {
    const LD t = k.t_normalized[i];
    tail += 0.5L * k.a[i] / (t * std::sqrt(t)) * std::exp(0.5L * (1.0L - tau / t));
  }
  return -0.5L / (tau * std::sqrt(tau)) + tail;
}

// e_K' from the definition (3.40) by a central difference; e_K' by the analytic derivative.
TEST(KernelError, ValueAndDerivative) {
  const KernelTable k = kernel_table("I1", 4);
  for (const double tau : {1.0, 2.5, 17.0, 300.0}) {
    const double delta = 1e-5 * tau;
    const double numeric =
        (kernel_error(k, tau + delta) - kernel_error(k, tau - delta)) / (2 * delta);
    // Truncation δ²|e'''|/6 ~ 1e-10·|e'|, rounding ε|e|/δ ~ 1e-11|e|/τ.
    EXPECT_NEAR(kernel_error_derivative(k, tau), numeric, 1e-8 * std::abs(numeric) + 1e-10 / tau);
  }
  EXPECT_NEAR(kernel_error(KernelTable{"none", {}, {}}, 4.0), 0.5, 1e-16);
}

// I_1 against brute force: ∫_1^T |e_K'| by composite Gauss–Legendre in long double on 400
// log-spaced panels per decade, each panel split at the zeros of e_K' that the test finds itself
// (sign change of e_K' at the panel ends, bisection in long double), so every piece is smooth and
// the quadrature converges to long-double rounding; plus |e_K(T)| beyond T = 200 t̃_max.
TEST(KernelError, I1BoundMatchesQuadrature) {
  for (const auto& [name, m] : std::vector<std::pair<std::string, int>>{
           {"I1", 1}, {"I1", 4}, {"I1", 10}, {"I2t", 3}, {"I2t", 10}, {"van_hinsberg_2011", 10}}) {
    const KernelTable k = kernel_table(name, m);
    double largest = 1.0;
    for (const double t : k.t_normalized) largest = std::max(largest, t);
    const LD far = 200.0L * largest;
    const int decades = static_cast<int>(std::ceil(std::log10(static_cast<double>(far))));
    const int panels = 400 * decades;
    const LD ratio = std::pow(far, 1.0L / panels);
    auto absolute = [&](LD tau) { return std::fabs(error_derivative_ld(k, tau)); };
    LD sum = std::fabs(static_cast<LD>(kernel_error(k, 1.0)));
    std::size_t zeros = 0;
    LD left = 1.0L;
    for (int p = 0; p < panels; ++p) {
      const LD right = p + 1 == panels ? far : left * ratio;
      const bool left_negative = error_derivative_ld(k, left) < 0.0L;
      if (left_negative != (error_derivative_ld(k, right) < 0.0L)) {
        LD low = left;
        LD high = right;
        for (int it = 0; it < 100; ++it) {
          const LD middle = 0.5L * (low + high);
          ((error_derivative_ld(k, middle) < 0.0L) == left_negative ? low : high) = middle;
        }
        ++zeros;
        sum += testing::integrate(absolute, left, low, 1, 12) +
               testing::integrate(absolute, high, right, 1, 12);
      } else {
        sum += testing::integrate(absolute, left, right, 1, 12);
      }
      left = right;
    }
    sum += std::fabs(static_cast<LD>(kernel_error(k, static_cast<double>(far))));
    const I1Bound bound = i1_bound(k);
    // e_K values carry ~ε absolute rounding each (≤ 2m + 2 of them): 1e-12 relative is ample.
    EXPECT_NEAR(bound.value, static_cast<double>(sum), 1e-12 * bound.value) << name << " m " << m;
    EXPECT_EQ(bound.extrema.size(), zeros) << name << " m " << m;
  }
}

// I_2 and I_2t closed forms (Eq. 3.44, 3.45) against quadrature of (e_K')² on a log grid to 10^4
// t̃_max (the remainder there is < 1e-12 of the total).
TEST(KernelError, SmoothCostsMatchQuadrature) {
  for (const int m : {1, 3, 7, 10}) {
    const KernelTable k = kernel_table("I2t", m);
    double largest = 1.0;
    for (const double t : k.t_normalized) largest = std::max(largest, t);
    const LD far = 1e4L * largest;
    const int panels = 400 * static_cast<int>(std::ceil(std::log10(static_cast<double>(far))));
    const LD ratio = std::pow(far, 1.0L / panels);
    LD i2 = 0.0L;
    LD i2t = 0.0L;
    LD left = 1.0L;
    for (int p = 0; p < panels; ++p) {
      const LD right = left * ratio;
      i2 += testing::integrate([&](LD t) { return std::pow(error_derivative_ld(k, t), 2); }, left,
                               right, 1, 12);
      i2t += testing::integrate([&](LD t) { return t * std::pow(error_derivative_ld(k, t), 2); },
                                left, right, 1, 12);
      left = right;
    }
    const LD e1 = kernel_error(k, 1.0);
    // Tails beyond `far`: ∫ τ^{-3}/4 = 1/(8 far²), ∫ τ^{-2}/4 = 1/(4 far).
    i2 += e1 * e1 + 1.0L / (8.0L * far * far);
    i2t += e1 * e1 + 1.0L / (4.0L * far);
    EXPECT_NEAR(i2_cost(k), static_cast<double>(i2), 1e-9 * i2_cost(k)) << "m " << m;
    EXPECT_NEAR(i2t_cost(k), static_cast<double>(i2t), 1e-9 * i2t_cost(k)) << "m " << m;
  }
}

// E_2π with a zero tail kernel is the error of the plain window method, whose amplitude is known
// through the Fresnel integrals: ∫_{t_w}^∞ e^{is}/√s ds = √(2π)[(1/2 − C) + i(1/2 − S)](x),
// x = √(2t_w/π) (independent of the Gauss–Legendre evaluation inside periodic_error).
TEST(KernelError, PeriodicErrorOfThePlainWindow) {
  for (const double window : {0.01, 0.2 * std::numbers::pi, 3.0, 40.0}) {
    const reference::FresnelIntegrals cs = reference::fresnel_from_phase(window);
    const double root = std::sqrt(2.0 * std::numbers::pi);
    const double ac = root * (0.5 - cs.c);
    const double as = root * (0.5 - cs.s);
    double expected = 0.0;
    for (int p = 0; p < 40; ++p) {
      const double t = 2.0 * std::numbers::pi * (1.0 - p / 40.0);
      expected += std::abs(std::sin(t) * ac - std::cos(t) * as) / 40.0;
    }
    const KernelTable zero{"zero", {0.0}, {1.0}};
    EXPECT_NEAR(periodic_error(zero, window), expected, 2e-15 * (1.0 + window)) << window;
  }
}

// One exponential: its sine convolution over (−∞, t − t_w] against long-double quadrature,
// E(t) = |∫_{t_w}^∞ (s^{-1/2} − a√(e/t_1) e^{−s/(2t_1)}) sin(t − s) ds|, Basset part via Fresnel.
TEST(KernelError, PeriodicErrorWithOneExponential) {
  const double window = 0.5;
  const KernelTable k{"one", {0.9}, {1.4}};
  const double t1 = 1.4 * window;
  const reference::FresnelIntegrals cs = reference::fresnel_from_phase(window);
  const double root = std::sqrt(2.0 * std::numbers::pi);
  double expected = 0.0;
  for (int p = 0; p < 40; ++p) {
    const LD t = 2.0L * std::numbers::pi_v<LD> * (1.0L - p / 40.0L);
    const LD basset = std::sin(t) * root * (0.5 - cs.c) - std::cos(t) * root * (0.5 - cs.s);
    // The exponential decays by e^{−s/1.4}: integrate to s = 120 (remainder e^{−85}).
    const LD exponential = testing::integrate(
        [&](LD s) {
          return 0.9L * std::sqrt(std::numbers::e_v<LD> / t1) * std::exp(-s / (2 * t1)) *
                 std::sin(t - s);
        },
        window, 120.0L, 400, 20);
    expected += static_cast<double>(std::fabs(basset - exponential)) / 40.0;
  }
  EXPECT_NEAR(periodic_error(k, window), expected, 1e-14);
}

// Appendix E: for every table, ½ aᵀAa − bᵀa + c reproduces I_2t (closed form above).
double quadratic_value(const QuadraticCost& q, const std::vector<double>& a) {
  double value = q.constant;
  for (int i = 0; i < q.size; ++i) {
    value -= q.linear[i] * a[i];
    for (int j = 0; j < q.size; ++j) value += 0.5 * a[i] * q.matrix[i * q.size + j] * a[j];
  }
  return value;
}

// |A a − b| / |b|: the relative gradient of I_2t with respect to the a_i.
double relative_gradient(const QuadraticCost& q, const std::vector<double>& a) {
  double gradient = 0.0;
  double scale = 0.0;
  for (int i = 0; i < q.size; ++i) {
    double g = -q.linear[i];
    for (int j = 0; j < q.size; ++j) g += q.matrix[i * q.size + j] * a[j];
    gradient += g * g;
    scale += q.linear[i] * q.linear[i];
  }
  return std::sqrt(gradient / scale);
}

TEST(KernelError, I2tQuadraticForm) {
  for (const char* name : {"I1", "I2t"}) {
    for (int m = 1; m <= 10; ++m) {
      const KernelTable k = kernel_table(name, m);
      const QuadraticCost q = i2t_quadratic_form(k.t_normalized);
      // The form cancels c − bᵀa ≈ 1.25 down to I_2t ~ 1e-6: rounding ≈ 1e-15·|b||a|.
      EXPECT_NEAR(quadratic_value(q, k.a), i2t_cost(k), 1e-13) << name << " m " << m;
    }
  }
}

// Table F.2 minimizes I_2t with every a_i inside (0, 1), so its gradient in a vanishes: measured
// |A a − b|/|b| ≤ 8e-11 for m = 1 … 10 (the a_i are printed to 10 digits). This checks the
// quadratic form, the closed form of I_2t and the transcription of every a_i of F.2 at once
// (a wrong k-th digit gives ~10^{−k}). The van Hinsberg a_i minimize I_2tH for their t̃_i:
// measured 4.7e-5 (their a_i were optimized on a discretized functional).
TEST(KernelError, TableF2IsStationaryInA) {
  for (int m = 1; m <= 10; ++m) {
    const KernelTable k = kernel_table("I2t", m);
    EXPECT_LT(relative_gradient(i2t_quadratic_form(k.t_normalized), k.a), 1e-9) << "m " << m;
  }
  const KernelTable vh = kernel_table("van_hinsberg_2011", 10);
  const double vh_gradient = relative_gradient(i2t_quadratic_form(vh.t_normalized), vh.a);
  std::printf("van Hinsberg set: |A a - b| / |b| = %.3e\n", vh_gradient);
  EXPECT_LT(vh_gradient, 1e-4);
}

// …and in t̃: |∂I_2t/∂ln t̃_i| / I_2t (central differences, δ = 1e-4) is ≤ 2.8e-4 for 53 of the 55
// entries (m = 1: 1.5e-8, growing with m) — asserted < 1e-3 — but 5.2e-2 for the largest t̃ of
// m = 7 and 0.14 for the largest t̃ of m = 10. Those two equal, to 7 digits,
// t̃_6 of F.1 m = 6 and t̃_9 of F.1 m = 9 (the author's code has them too): they were left at a
// seed. Optimizing them alone lowers I_2t by only 0.01 % and 0.13 %.
TEST(KernelError, TableF2IsStationaryInT) {
  for (int m = 1; m <= 10; ++m) {
    KernelTable k = kernel_table("I2t", m);
    const double base = i2t_cost(k);
    for (int i = 0; i < m; ++i) {
      const double t0 = k.t_normalized[i];
      const double delta = 1e-4;
      k.t_normalized[i] = t0 * (1 + delta);
      const double up = i2t_cost(k);
      k.t_normalized[i] = t0 * (1 - delta);
      const double down = i2t_cost(k);
      k.t_normalized[i] = t0;
      const double gradient = std::abs(up - down) / (2 * delta) / base;
      const bool left_at_seed = (m == 7 && i == 6) || (m == 10 && i == 9);
      if (left_at_seed) {
        EXPECT_GT(gradient, 1e-2) << "m " << m << " i " << i + 1;
      } else {
        EXPECT_LT(gradient, 1e-3) << "m " << m << " i " << i + 1;
      }
    }
  }
}

TEST(KernelError, RejectsBadInput) {
  EXPECT_THROW(i1_bound(KernelTable{"bad", {1.0}, {-1.0}}), std::invalid_argument);
  EXPECT_THROW(i1_bound(KernelTable{"bad", {1.0, 2.0}, {1.0}}), std::invalid_argument);
  EXPECT_THROW(periodic_error(kernel_table("I1", 2), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace riley::history

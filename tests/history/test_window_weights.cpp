// Generalized Daitche weights (thesis Eq. 3.26–3.30, App. B) against closed forms at φ = 1 and
// against an independent long-double quadrature of the piecewise Lagrange interpolant for any φ.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "history/window_weights.hpp"
#include "long_double_quadrature.hpp"

namespace riley::history {
namespace {

using testing::integrate;
using LD = long double;

LD p32(LD x) {
  return x * std::sqrt(x);
}  // x^{3/2}
LD p52(LD x) {
  return x * x * std::sqrt(x);
}  // x^{5/2}
LD p72(LD x) {
  return x * x * x * std::sqrt(x);
}  // x^{7/2}

// Thesis Eq. (3.27) (Daitche 2013), φ = 1.
LD alpha_closed_form(int j, int n) {
  if (j == 0) return 4.0L / 3.0L;
  if (j < n) return 4.0L / 3.0L * (p32(j - 1) + p32(j + 1) - 2.0L * p32(j));
  return 4.0L / 3.0L * (p32(n - 1) - p32(n) + 1.5L * std::sqrt(static_cast<LD>(n)));
}

// Thesis Eq. (3.28) (Daitche 2013), φ = 1.
LD beta_closed_form(int j, int n) {
  const LD r2 = std::sqrt(2.0L);
  const LD r3 = std::sqrt(3.0L);
  if (n == 2) {
    const LD values[] = {12.0L / 15 * r2, 16.0L / 15 * r2, 2.0L / 15 * r2};
    return values[j];
  }
  if (n == 3) {
    const LD values[] = {4.0L / 5 * r2, 14.0L / 5 * r3 - 12.0L / 5 * r2,
                         -8.0L / 5 * r3 + 12.0L / 5 * r2, 4.0L / 5 * r3 - 4.0L / 5 * r2};
    return values[j];
  }
  if (j == 0) return 4.0L / 5 * r2;
  if (j == 1) return 14.0L / 5 * r3 - 12.0L / 5 * r2;
  if (j == 2) return 176.0L / 15 - 42.0L / 5 * r3 + 12.0L / 5 * r2;
  if (j < n - 1) {
    return 8.0L / 15 * (p52(j + 2) - 3 * p52(j + 1) + 3 * p52(j) - p52(j - 1)) +
           2.0L / 3 * (-p32(j + 2) + 3 * p32(j + 1) - 3 * p32(j) + p32(j - 1));
  }
  if (j == n - 1) {
    return 8.0L / 15 * (-2 * p52(n) + 3 * p52(n - 1) - p52(n - 2)) +
           2.0L / 3 * (4 * p32(n) - 3 * p32(n - 1) + p32(n - 2));
  }
  return 8.0L / 15 * (p52(n) - p52(n - 1)) + 2.0L / 3 * (-3 * p32(n) + p32(n - 1)) +
         2 * std::sqrt(static_cast<LD>(n));
}

// Daitche (2013), third-order coefficients γ_j^n at φ = 1: the four newest and the interior ones.
LD gamma_closed_form(int j) {
  const LD r2 = std::sqrt(2.0L);
  const LD r3 = std::sqrt(3.0L);
  const LD r5 = std::sqrt(5.0L);
  switch (j) {
    case 0:
      return 244 * r2 / 315;
    case 1:
      return 362 * r3 / 105 - 976 * r2 / 315;
    case 2:
      return 5584.0L / 315 - 1448 * r3 / 105 + 1464 * r2 / 315;
    case 3:
      return 1130 * r5 / 63 - 22336.0L / 315 + 2172 * r3 / 105 - 976 * r2 / 315;
    default:
      return 48.0L / 315 *
                 (p72(j + 2) + p72(j - 2) - 4 * p72(j + 1) - 4 * p72(j - 1) + 6 * p72(j)) +
             2.0L / 9 * (4 * p32(j + 1) + 4 * p32(j - 1) - p32(j + 2) - p32(j - 2) - 6 * p32(j));
  }
}

// The closed forms are finite differences of j^{k/2} terms: evaluated in long double
// (ε_LD = 1.1e-19) they lose a factor ~ j^{p+1} (p = 1, 2) or ~ j^4 (p = 3, the 7/2 powers) to
// cancellation, i.e. ≤ 2.4e-14 for j ≤ 60 at p ≤ 2 and ≤ 4e-14 for j ≤ 24 at p = 3. The
// comparison is at 1e-13 relative, as the brief asks, within those ranges.
constexpr double kClosedFormTolerance = 1e-13;

TEST(WindowWeights, FirstOrderMatchesEq327AtPhiOne) {
  for (int n = 1; n <= 60; ++n) {
    const std::vector<double> mu = window_weights(1, n, 1.0);
    for (int j = 0; j <= n; ++j) {
      const double expected = static_cast<double>(alpha_closed_form(j, n));
      EXPECT_NEAR(mu[j], expected, kClosedFormTolerance * std::abs(expected))
          << "n=" << n << " j=" << j;
    }
  }
}

TEST(WindowWeights, SecondOrderMatchesEq328AtPhiOne) {
  for (int n = 2; n <= 60; ++n) {
    const std::vector<double> mu = window_weights(2, n, 1.0);
    for (int j = 0; j <= n; ++j) {
      const double expected = static_cast<double>(beta_closed_form(j, n));
      EXPECT_NEAR(mu[j], expected, kClosedFormTolerance * std::abs(expected))
          << "n=" << n << " j=" << j;
    }
  }
}

// γ_0…γ_3 involve the end stencils (o_i = n − 3 for i ≥ n − 2); the interior formula holds where
// all four intervals that use τ_{n−j} have centred stencils, i.e. 4 ≤ j ≤ n − 4.
TEST(WindowWeights, ThirdOrderMatchesDaitche2013AtPhiOne) {
  for (int n = 8; n <= 60; ++n) {
    const std::vector<double> mu = window_weights(3, n, 1.0);
    for (int j = 0; j <= std::min(n - 4, 24); ++j) {
      const double expected = static_cast<double>(gamma_closed_form(j));
      EXPECT_NEAR(mu[j], expected, kClosedFormTolerance * std::abs(expected))
          << "n=" << n << " j=" << j;
    }
  }
}

// The thesis' corrected derivation, App. B: Eq. (B.9) α_1 = (4/3)(1 + φ)(√(1+φ) − √φ) (n ≥ 2),
// α_0 = (4/3)√φ (the printed "(4/3)φ" of Eq. 3.29 is damaged), and Eq. (B.13)
// β_0 = (4/(15φ))√(1+φ)(4φ − 1) for n ≥ 3 (the corrected n = 2, j = 0 entry of NOTES.md).
TEST(WindowWeights, AppendixBFormulasForAnyPhi) {
  for (const double phi : {0.05, 0.25, 1.0 / 3.0, 0.5, 0.8, 1.0}) {
    for (const int n : {2, 5, 17}) {
      const std::vector<double> first = window_weights(1, n, phi);
      EXPECT_NEAR(first[0], 4.0 / 3.0 * std::sqrt(phi), 1e-15);
      EXPECT_NEAR(first[1], 4.0 / 3.0 * (1 + phi) * (std::sqrt(1 + phi) - std::sqrt(phi)), 1e-15);
      const std::vector<double> second = window_weights(2, n, phi);
      EXPECT_NEAR(second[0], 4.0 / (15.0 * phi) * std::sqrt(1 + phi) * (4 * phi - 1), 1e-15 / phi);
    }
  }
}

// Independent reference: the stencil rule written out again, the Lagrange cardinal
// function of τ_{n−j} built in global coordinates (τ_i = i, τ_n = n − 1 + φ, h = 1), and each
// interval integrated in long double after τ = τ_n − u² (a polynomial of degree 2p in u: the
// 12-point rule is exact).
LD reference_weight(int order, int n, LD phi, int j, bool newest_in_last_only = false) {
  auto tau = [&](int q) { return q == n ? static_cast<LD>(n - 1) + phi : static_cast<LD>(q); };
  const LD t_n = tau(n);
  const int point = n - j;
  LD total = 0.0L;
  for (int i = 0; i < n; ++i) {
    // The stencil as near its interval as the points allow, extra point right for even p
    // (App. B, Fig. B.3); the φ = 1 closed forms above fix this placement independently.
    int o = i - (order - 1) / 2;
    // The alternative rule keeps τ_n out of every stencil but the last interval's.
    const int last =
        (newest_in_last_only && i < n - 1 && n - 1 >= order) ? n - 1 - order : n - order;
    if (o < 0) o = 0;
    if (o > last) o = last;
    if (point < o || point > o + order) continue;
    auto cardinal = [&](LD t) {
      LD value = 1.0L;
      for (int b = o; b <= o + order; ++b) {
        if (b != point) value *= (t - tau(b)) / (tau(point) - tau(b));
      }
      return value;
    };
    const LD u_low = std::sqrt(t_n - tau(i + 1));
    const LD u_high = std::sqrt(t_n - tau(i));
    total += integrate([&](LD u) { return 2.0L * cardinal(t_n - u * u); }, u_low, u_high, 1, 12);
  }
  return total;
}

TEST(WindowWeights, MatchLongDoubleQuadratureForRandomPhi) {
  std::mt19937 generator(20240611);
  std::uniform_real_distribution<double> uniform_phi(0.02, 1.0);
  std::uniform_int_distribution<int> uniform_n(1, 120);
  for (int trial = 0; trial < 400; ++trial) {
    const int order = 1 + trial % 3;
    const int n = std::max(order, uniform_n(generator));
    const double phi = trial % 10 == 0 ? 1.0 : uniform_phi(generator);
    const bool alternative = trial % 2 == 1;
    const StencilRule rule =
        alternative ? StencilRule::newest_in_last_interval_only : StencilRule::nearest;
    const std::vector<double> mu = window_weights(order, n, phi, rule);
    for (int j = 0; j <= n; ++j) {
      const LD expected = reference_weight(order, n, phi, j, alternative);
      // Rounding: the double weights are sums of ≤ 4 interval integrals of size ≤ |μ_j|/φ^p,
      // each good to a few ε; 2e-15 (1 + |μ_j|) / φ^p bounds it with margin.
      const double tolerance =
          2e-15 * (1.0 + std::abs(static_cast<double>(expected))) / std::pow(phi, order);
      EXPECT_NEAR(mu[j], static_cast<double>(expected), tolerance)
          << "order " << order << " n " << n << " φ " << phi << " j " << j << " alt "
          << alternative;
    }
  }
}

// The weight of the newest point: negative for φ < 1/4 with the thesis rule at p = 2 (Eq. B.13),
// positive for every φ with the alternative rule (the cardinal function of τ_n is then non-negative
// on the last interval and zero elsewhere).
TEST(WindowWeights, NewestWeightSign) {
  for (const double phi : {1e-3, 0.01, 0.05, 0.1, 0.2, 0.2499, 0.3, 0.7, 1.0}) {
    for (const int n : {4, 10, 50}) {
      EXPECT_EQ(window_weights(2, n, phi)[0] < 0.0, phi < 0.25) << "φ " << phi;
      for (int order = 1; order <= 3; ++order) {
        const double w0 =
            window_weights(order, n, phi, StencilRule::newest_in_last_interval_only)[0];
        EXPECT_GT(w0, 0.0) << "order " << order << " φ " << phi;
        EXPECT_LT(w0, 2.0 * std::sqrt(phi))
            << "order " << order << " φ " << phi;  // ≤ ∫_0^φ s^{-1/2}
      }
    }
  }
}

// The quadrature integrates polynomials of degree ≤ p exactly (they are their own interpolants):
// with s = τ_n − τ, Σ_j μ_j s_{n−j}^k = ∫_0^{s_0} s^{k − 1/2} ds. Degree p + 1 is not exact.
TEST(WindowWeights, ExactForPolynomialsUpToTheOrder) {
  for (int order = 1; order <= 3; ++order) {
    for (const int n : {order, order + 1, 7, 40}) {
      for (const double phi : {0.1, 0.6, 1.0}) {
        for (const StencilRule rule :
             {StencilRule::nearest, StencilRule::newest_in_last_interval_only}) {
          const std::vector<double> mu = window_weights(order, n, phi, rule);
          auto s = [&](int q) { return q == n ? 0.0 : (n - 1 - q) + phi; };
          for (int k = 0; k <= order + 1; ++k) {
            double quadrature = 0.0;
            for (int j = 0; j <= n; ++j) quadrature += mu[j] * std::pow(s(n - j), k);
            const double exact = std::pow(s(0), k + 0.5) / (k + 0.5);
            if (k <= order) {
              EXPECT_NEAR(quadrature, exact, 1e-13 * exact / std::pow(phi, order))
                  << "order " << order << " n " << n << " φ " << phi << " k " << k;
            } else if (n > order) {
              EXPECT_GT(std::abs(quadrature - exact), 1e-10 * exact)
                  << "degree p + 1 must not be exact: order " << order << " n " << n;
            }
          }
        }
      }
    }
  }
}

// Stencils of Eq. (B.7) lie inside [0, n] and contain their interval; for even p away from the
// ends they have the extra point to the right (Fig. B.3).
TEST(WindowWeights, StencilPlacement) {
  for (int order = 1; order <= 3; ++order) {
    for (int n = order; n <= 12; ++n) {
      for (int i = 0; i < n; ++i) {
        const int o = stencil_start(order, n, i);
        EXPECT_GE(o, 0);
        EXPECT_LE(o + order, n);
        EXPECT_LE(o, i);
        EXPECT_GE(o + order, i + 1);
      }
    }
  }
  EXPECT_EQ(stencil_start(2, 10, 5), 5);  // points 5, 6, 7 for [τ_5, τ_6]
  EXPECT_EQ(stencil_start(3, 10, 5), 4);  // points 4 … 7, centred
  EXPECT_EQ(stencil_start(2, 10, 9), 8);  // the last interval: points 8, 9, 10
}

TEST(WindowWeights, RejectsInvalidArguments) {
  EXPECT_THROW(window_weights(0, 3, 1.0), std::invalid_argument);
  EXPECT_THROW(window_weights(4, 5, 1.0), std::invalid_argument);
  EXPECT_THROW(window_weights(2, 1, 1.0), std::invalid_argument);
  EXPECT_THROW(window_weights(1, 3, 0.0), std::invalid_argument);
  EXPECT_THROW(window_weights(1, 3, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace riley::history

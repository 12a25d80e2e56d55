// L^{-1}{s^−m/(√s − α)} against mpmath and against its defining properties.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "mpmath_values.hpp"
#include "record.hpp"
#include "reference/sqrt_pole_inverse.hpp"

namespace riley::reference {
namespace {

using Complex = std::complex<double>;

TEST(SqrtPoleInverse, MatchesMpmath) {
  // Table: α across the plane (|α| from 1e-6 to 9, both half planes), t from 1e-4 to 40, m = 0..3.
  // Tolerance: erfcx is good to ~1e-15·max(1, |α²t|) (conditioning of exp(α²t)); the series and
  // the subtraction form lose at most one more digit at the switch |α√t| = 1.5.
  testing::WorstError worst("worst_relative_error_over_max_1_alpha2t");
  for (const auto& entry : testing::sqrt_pole_values) {
    const Complex value = sqrt_pole_inverse(entry.alpha, entry.t, entry.m);
    const double scale = std::max(1.0, std::norm(entry.alpha) * entry.t);
    worst(std::abs(value - entry.value) / (scale * std::abs(entry.value)));
    EXPECT_LE(std::abs(value - entry.value), 2e-14 * scale * std::abs(entry.value) + 1e-300)
        << "alpha = " << entry.alpha << " t = " << entry.t << " m = " << entry.m;
  }
}

TEST(SqrtPoleInverse, SeriesAndClosedFormAgreeAroundTheSwitch) {
  // The series (used for |x| ≤ 1.5) and E minus its Taylor polynomial (|x| > 1.5) are the same
  // function. Near the switch, 1 ≤ |x| ≤ 2, both are accurate: the series' terms reach
  // ~e^{|x|²} ≈ 50 |g| at |x| = 2 (measured worst difference 1.0e-14 over all angles), the closed
  // form cancels ~(Σ|Taylor terms|)/|g| ≲ 10 at |x| = 1.
  for (int m = 1; m <= 3; ++m) {
    for (double radius : {1.0, 1.5, 2.0}) {
      for (double angle : {0.0, 0.8, 1.6, 2.4, 3.1}) {
        const Complex x = std::polar(radius, angle);
        const Complex series = detail::remainder_series(x, m);
        const Complex closed = detail::remainder_closed(x, m);
        EXPECT_LE(std::abs(series - closed), 3e-14 * std::abs(series))
            << "m = " << m << " x = " << x;
      }
    }
  }
}

TEST(SqrtPoleInverse, IntegratesTheLowerOrder) {
  // G_{m+1}(α, t) = ∫_0^t G_m(α, τ) dτ (division by s). Check d/dt G_{m+1} = G_m by central
  // differences (h = 1e-5 t: error ~1e-10 relative), for m = 0 with the 1/√(πt) term added back.
  const Complex alpha(0.71, 0.68);
  for (double t : {0.3, 2.0, 9.0}) {
    const double h = 1e-5 * t;
    for (int m = 0; m <= 2; ++m) {
      const Complex derivative =
          (sqrt_pole_inverse(alpha, t + h, m + 1) - sqrt_pole_inverse(alpha, t - h, m + 1)) /
          (2.0 * h);
      Complex lower = sqrt_pole_inverse(alpha, t, m);
      if (m == 0) lower += 1.0 / std::sqrt(std::numbers::pi * t);
      EXPECT_LE(std::abs(derivative - lower), 1e-8 * std::abs(lower))
          << "t = " << t << " m = " << m;
    }
  }
}

TEST(SqrtPoleInverse, VanishesAtTheOriginForPositivePowers) {
  EXPECT_EQ(sqrt_pole_inverse(Complex(0.3, 0.2), 0.0, 1), Complex(0.0, 0.0));
  EXPECT_EQ(sqrt_pole_inverse(Complex(0.3, 0.2), 0.0, 2), Complex(0.0, 0.0));
  // m = 0 regular part at t = 0: α E(α, 0) = α.
  EXPECT_LE(std::abs(sqrt_pole_inverse(Complex(0.3, 0.2), 0.0, 0) - Complex(0.3, 0.2)), 1e-16);
}

}  // namespace
}  // namespace riley::reference

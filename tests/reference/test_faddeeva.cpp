// The Faddeeva function against mpmath (40 digits) and against identities that hold exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "mpmath_values.hpp"
#include "record.hpp"
#include "reference/faddeeva.hpp"

namespace riley::reference {
namespace {

using Complex = std::complex<double>;

double relative_error(Complex value, Complex exact) {
  return std::abs(value - exact) / std::abs(exact);
}

// Tolerance: Weideman N = 40 and the continued fraction reach ~1e-15 (measured 1.2e-15 over the
// table); in the lower half plane exp(−z²) is conditioned like |z|², so allow a few 1e-15 · |z|²
// (the table's z are exact doubles: the error measured is the algorithm's, not the input's).
TEST(Faddeeva, MatchesMpmathOverTheComplexPlane) {
  testing::WorstError worst("worst_relative_error_over_max_1_z2");
  for (const auto& entry : testing::faddeeva_values) {
    const double tolerance = 4e-15 * std::max(1.0, std::norm(entry.z));
    const double error = relative_error(faddeeva_w(entry.z), entry.w);
    EXPECT_LE(error, tolerance) << "z = " << entry.z;
    worst(error / std::max(1.0, std::norm(entry.z)));
  }
}

TEST(Faddeeva, PureImaginaryArgumentIsTheRealScaledErfc) {
  // w(iy) = exp(y²) erfc(y) for real y (definition of w): compare with std::erfc where it does not
  // underflow; relative accuracy of exp·erfc in double ~1e-15 · y².
  for (double y : {0.0, 0.1, 0.7, 1.0, 2.0, 3.5, 5.0, 7.0, 7.99, 8.01, 10.0, 20.0}) {
    const double exact = std::exp(y * y) * std::erfc(y);
    EXPECT_NEAR(faddeeva_w(Complex(0.0, y)).real(), exact, 2e-15 * (1.0 + y * y) * exact) << y;
    EXPECT_EQ(faddeeva_w(Complex(0.0, y)).imag(), 0.0) << y;
  }
}

TEST(Faddeeva, ErfcxOfRealArgument) {
  // erfcx(x) = exp(x²) erfc(x) for real x, both signs (negative x: lower half plane of w).
  for (double x : {-4.0, -2.0, -0.5, 0.0, 0.5, 2.0, 6.0, 9.0, 25.0}) {
    const double exact = std::exp(x * x) * std::erfc(x);
    EXPECT_NEAR(erfcx(Complex(x, 0.0)).real(), exact, 4e-15 * (1.0 + x * x) * exact) << x;
  }
}

TEST(Faddeeva, SatisfiesItsDifferentialEquation) {
  // w'(z) = −2 z w(z) + 2i/√π, from the definition. Five-point central differences with h = 1e-3:
  // truncation h⁴|w⁽⁵⁾|/30 ≈ 1e-11, rounding ~1e-16/h = 1e-13, so 1e-9 relative to max(|w'|, |w|)
  // is a real test. Points on both sides of |z| = 8, where the algorithm switches, check that the
  // two branches join smoothly.
  const Complex two_i_over_root_pi(0.0, 2.0 / std::sqrt(std::numbers::pi));
  for (Complex z : {Complex(0.5, 0.5), Complex(3.0, 0.2), Complex(7.999, 0.3), Complex(8.001, 0.3),
                    Complex(-5.0, 6.0), Complex(2.0, -1.0), Complex(0.0, 8.0)}) {
    const double h = 1e-3;
    const Complex derivative = (faddeeva_w(z - 2.0 * h) - 8.0 * faddeeva_w(z - h) +
                                8.0 * faddeeva_w(z + h) - faddeeva_w(z + 2.0 * h)) /
                               (12.0 * h);
    const Complex exact = -2.0 * z * faddeeva_w(z) + two_i_over_root_pi;
    EXPECT_LE(std::abs(derivative - exact),
              1e-9 * std::max(std::abs(exact), std::abs(faddeeva_w(z))))
        << z;
  }
}

}  // namespace
}  // namespace riley::reference

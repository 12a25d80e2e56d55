// Complex polynomials: arithmetic and roots.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <vector>

#include "reference/complex_polynomial.hpp"

namespace riley::reference {
namespace {

using Complex = std::complex<double>;

// Distance from `root` to the nearest of `expected`.
double distance_to_set(Complex root, const std::vector<Complex>& expected) {
  double best = 1e300;
  for (const auto& e : expected) best = std::min(best, std::abs(root - e));
  return best;
}

ComplexPolynomial from_roots(const std::vector<Complex>& roots, Complex leading) {
  ComplexPolynomial p{leading};
  for (const auto& r : roots) p = p * ComplexPolynomial{-r, Complex(1.0)};
  return p;
}

TEST(ComplexPolynomial, ArithmeticAndDerivative) {
  const ComplexPolynomial p{Complex(1.0), Complex(0.0, 2.0), Complex(3.0)};  // 1 + 2i q + 3q²
  const ComplexPolynomial q{Complex(-1.0), Complex(1.0)};                    // q − 1
  EXPECT_EQ(p.degree(), 2);
  EXPECT_EQ((p * q).degree(), 3);
  EXPECT_EQ((p - p).degree(), -1);
  const Complex x(0.3, -0.7);
  EXPECT_NEAR(std::abs((p * q)(x)-p(x) * q(x)), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(p.derivative()(x) - (Complex(0.0, 2.0) + 6.0 * x)), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(p.shifted(2)(x) - x * x * p(x)), 0.0, 1e-15);
}

TEST(ComplexPolynomial, RootsOfWellSeparatedComplexRoots) {
  // Roots of the size of Candelier's characteristic polynomial (complex, spread over a decade);
  // Aberth's iteration converges to ~1e-16 relative.
  const std::vector<Complex> expected{{-0.75, -0.59}, {0.71, 0.68}, {-1.6, 1.1},
                                      {-0.72, -1.2},  {5.0, 0.0},   {0.05, 0.0}};
  const ComplexPolynomial p = from_roots(expected, Complex(2.0e-3, 1e-4));
  const auto roots = p.roots();
  ASSERT_EQ(roots.size(), expected.size());
  for (const auto& r : roots) EXPECT_LE(distance_to_set(r, expected), 1e-14 * std::abs(r)) << r;
}

TEST(ComplexPolynomial, DoubleRootIsFoundToSquareRootOfEpsilon) {
  // (q + 2)² (q − 1): a double root is only defined to ~√ε_long ≈ 3e-10 by the coefficients.
  const ComplexPolynomial p = from_roots({-2.0, -2.0, 1.0}, Complex(1.0));
  const auto roots = p.roots();
  ASSERT_EQ(roots.size(), 3u);
  int near_double = 0;
  for (const auto& r : roots) {
    if (std::abs(r + 2.0) < 1e-8)
      ++near_double;
    else
      EXPECT_NEAR(std::abs(r - 1.0), 0.0, 1e-15);
  }
  EXPECT_EQ(near_double, 2);
}

TEST(ComplexPolynomial, ConstantPolynomialHasNoRoots) {
  EXPECT_THROW(ComplexPolynomial{Complex(3.0)}.roots(), std::exception);
}

}  // namespace
}  // namespace riley::reference

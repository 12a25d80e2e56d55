// Partial-fraction inversion of rational functions of √s, checked against numerical inversion of
// the same transform (which never sees the roots) and against its own derivative/antiderivative.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "reference/de_hoog_inversion.hpp"
#include "reference/sqrt_rational_transform.hpp"
#include "reference/talbot_inversion.hpp"

namespace riley::reference {
namespace {

using Complex = std::complex<double>;
using LongComplex = std::complex<long double>;

LaplaceTransform as_transform(const SqrtRationalTransform& F) {
  return [&F](LongComplex s) { return F(s); };
}

// A settling-like denominator with complex roots in the left half q-plane (no poles on the
// principal sheet) and a numerator with a 1/s term: f(t) real, continuous, f(0) = 0.5.
SqrtRationalTransform example() {
  const ComplexPolynomial P{Complex(2.0), Complex(1.5), Complex(1.0),
                            Complex(0.3)};  // 0.3q³+q²+1.5q+2
  return SqrtRationalTransform(P, {ComplexPolynomial{Complex(0.7), Complex(0.15)},
                                   ComplexPolynomial{Complex(1.0), Complex(-0.4)}});
}

TEST(SqrtRationalTransform, InverseMatchesNumericalInversion) {
  // Talbot and de Hoog reach ~1e-13 on such transforms; the partial fractions ~1e-15.
  const auto F = example();
  for (double t : {1e-3, 0.2, 1.0, 7.0, 60.0}) {
    const double exact = F.inverse(t).real();
    EXPECT_NEAR(F.inverse(t).imag(), 0.0, 1e-14 * std::abs(exact));
    EXPECT_NEAR(talbot_inverse(as_transform(F), t), exact, 1e-11 * std::abs(exact)) << t;
    EXPECT_NEAR(de_hoog_inverse(as_transform(F), t), exact, 1e-11 * std::abs(exact)) << t;
  }
}

TEST(SqrtRationalTransform, InitialValueAndSingularity) {
  const auto F = example();
  // f(0) = lim s F(s) = lim q² N_0(q)/P(q) = 0.15/0.3 (the N_1/s term vanishes in the limit).
  EXPECT_EQ(F.singular_coefficient(), Complex(0.0));
  EXPECT_NEAR(std::abs(F.initial_value() - Complex(0.5)), 0.0, 1e-16);
  EXPECT_NEAR(std::abs(F.inverse(1e-12) - F.initial_value()), 0.0, 1e-5);  // f − f(0) = O(√t)
  // 1/(√s + 1) ↔ 1/√(πt) − e^{t} erfc(√t): singular coefficient 1.
  const SqrtRationalTransform G(ComplexPolynomial{Complex(1.0), Complex(1.0)},
                                {ComplexPolynomial{Complex(1.0)}});
  EXPECT_EQ(G.singular_coefficient(), Complex(1.0));
  EXPECT_THROW(G.initial_value(), std::domain_error);
}

TEST(SqrtRationalTransform, DerivativeAndAntiderivativeAreConsistent) {
  // Central differences, h = 1e-5 t: truncation ~1e-10 t²|f'''|, rounding 1e-16/h.
  const auto F = example();
  const auto dF = F.derivative();
  const auto IF = F.antiderivative();
  for (double t : {0.05, 0.8, 5.0}) {
    const double h = 1e-5 * t;
    const Complex df = (F.inverse(t + h) - F.inverse(t - h)) / (2.0 * h);
    EXPECT_LE(std::abs(df - dF.inverse(t)), 1e-8 * std::abs(dF.inverse(t))) << t;
    const Complex dI = (IF.inverse(t + h) - IF.inverse(t - h)) / (2.0 * h);
    EXPECT_LE(std::abs(dI - F.inverse(t)), 1e-8 * std::abs(F.inverse(t))) << t;
  }
  EXPECT_EQ(IF.inverse(0.0), Complex(0.0));
}

TEST(SqrtRationalTransform, DoubleRootIsHandledByTheClusterContour) {
  // P = (q + 1)² (q + 3) has a double root. The cluster contour must give the same f as the
  // numerical inversion and as the (continuous) limit of nearby simple-root denominators.
  const ComplexPolynomial double_root = ComplexPolynomial{Complex(1.0), Complex(1.0)} *
                                        ComplexPolynomial{Complex(1.0), Complex(1.0)} *
                                        ComplexPolynomial{Complex(3.0), Complex(1.0)};
  const SqrtRationalTransform F(double_root,
                                {ComplexPolynomial{}, ComplexPolynomial{Complex(2.0)}});
  for (double t : {0.01, 0.5, 3.0, 30.0}) {
    const double exact = talbot_inverse(as_transform(F), t);
    EXPECT_NEAR(F.inverse(t).real(), exact, 1e-11 * std::abs(exact)) << t;
    // Roots split by ε = 1e-2 (outside the cluster tolerance): f changes by O(ε²) = 1e-4.
    const ComplexPolynomial split = ComplexPolynomial{Complex(1.01), Complex(1.0)} *
                                    ComplexPolynomial{Complex(0.99), Complex(1.0)} *
                                    ComplexPolynomial{Complex(3.0), Complex(1.0)};
    const SqrtRationalTransform G(split, {ComplexPolynomial{}, ComplexPolynomial{Complex(2.0)}});
    EXPECT_NEAR(G.inverse(t).real(), exact, 3e-4 * std::abs(exact)) << t;
  }
}

TEST(SqrtRationalTransform, RejectsImproperFractions) {
  const ComplexPolynomial P{Complex(1.0), Complex(1.0)};
  EXPECT_THROW(SqrtRationalTransform(P, {ComplexPolynomial{Complex(1.0), Complex(1.0)}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace riley::reference

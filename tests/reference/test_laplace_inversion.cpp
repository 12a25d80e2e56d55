// Numerical Laplace inversion (fixed Talbot, de Hoog, pole subtraction) on transform pairs with
// known inverses, including the branch point at s = 0 of the history force.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>

#include "record.hpp"
#include "reference/de_hoog_inversion.hpp"
#include "reference/faddeeva.hpp"
#include "reference/pole_subtraction.hpp"
#include "reference/talbot_inversion.hpp"

namespace riley::reference {
namespace {

using LongComplex = std::complex<long double>;
using Real = long double;

struct TransformPair {
  const char* name;
  LaplaceTransform transform;
  std::function<double(double)> inverse;
};

// Pairs (A&S 29.3): 1/(s + a) ↔ e^{−at}; 1/√s ↔ 1/√(πt); 1/s² ↔ t;
// 1/(√s (√s + a)) ↔ e^{a²t} erfc(a√t) (the Basset-type pair);
// e^{−k√s}/s ↔ erfc(k/(2√t)); 1/(s√s) ↔ 2√(t/π); 1/(√s + a) ↔ 1/√(πt) − a e^{a²t}erfc(a√t).
std::vector<TransformPair> pairs() {
  const Real a = 0.7L, k = 1.3L;
  return {
      {"1/(s+a)", [=](LongComplex s) { return 1.0L / (s + a); },
       [](double t) { return std::exp(-0.7 * t); }},
      {"1/sqrt(s)", [](LongComplex s) { return 1.0L / std::sqrt(s); },
       [](double t) { return 1.0 / std::sqrt(std::numbers::pi * t); }},
      {"1/s^2", [](LongComplex s) { return 1.0L / (s * s); }, [](double t) { return t; }},
      {"1/(sqrt(s)(sqrt(s)+a))",
       [=](LongComplex s) { return 1.0L / (std::sqrt(s) * (std::sqrt(s) + a)); },
       [](double t) { return erfcx(std::complex<double>(0.7 * std::sqrt(t), 0.0)).real(); }},
      {"exp(-k sqrt(s))/s", [=](LongComplex s) { return std::exp(-k * std::sqrt(s)) / s; },
       [](double t) { return std::erfc(1.3 / (2.0 * std::sqrt(t))); }},
      {"1/(s sqrt(s))", [](LongComplex s) { return 1.0L / (s * std::sqrt(s)); },
       [](double t) { return 2.0 * std::sqrt(t / std::numbers::pi); }},
      {"1/(sqrt(s)+a)", [=](LongComplex s) { return 1.0L / (std::sqrt(s) + a); },
       [](double t) {
         return 1.0 / std::sqrt(std::numbers::pi * t) -
                0.7 * erfcx(std::complex<double>(0.7 * std::sqrt(t), 0.0)).real();
       }},
  };
}

// Both methods in long double reach ~1e-13 on these pairs (measured); 1e-10 is the requirement
// for the reference solutions and leaves a margin of ~1000 for other parameters. The error is
// relative to max(|f(t)|, |f(1)|): where f has decayed by e^{−70} (e^{−0.7t} at t = 100), or not
// yet risen (erfc(k/2√t) ≈ 1e-196 at t = 1e-3), only the absolute error on the function's scale
// means anything.
constexpr double required_accuracy = 1e-10;

double error_scale(const TransformPair& pair, double t) {
  return std::max(std::abs(pair.inverse(t)), std::abs(pair.inverse(1.0)));
}

TEST(TalbotInversion, KnownPairs) {
  testing::WorstError worst("worst_scaled_error");
  for (const auto& pair : pairs()) {
    for (double t : {1e-3, 0.1, 1.0, 10.0, 100.0}) {
      const double exact = pair.inverse(t);
      const double value = talbot_inverse(pair.transform, t);
      worst(std::abs(value - exact) / error_scale(pair, t));
      EXPECT_LE(std::abs(value - exact), required_accuracy * error_scale(pair, t))
          << pair.name << " t = " << t;
    }
  }
}

TEST(DeHoogInversion, KnownPairs) {
  testing::WorstError worst("worst_scaled_error");
  for (const auto& pair : pairs()) {
    for (double t : {1e-3, 0.1, 1.0, 10.0, 100.0}) {
      const double exact = pair.inverse(t);
      const double value = de_hoog_inverse(pair.transform, t);
      worst(std::abs(value - exact) / error_scale(pair, t));
      EXPECT_LE(std::abs(value - exact), required_accuracy * error_scale(pair, t))
          << pair.name << " t = " << t;
    }
  }
}

TEST(TalbotInversion, ShiftHandlesAGrowingExponential) {
  // 1/(s − 0.5) ↔ e^{t/2}: the pole at s = 0.5 is outside the unshifted contour for large t.
  const LaplaceTransform F = [](LongComplex s) { return 1.0L / (s - 0.5L); };
  for (double t : {1.0, 10.0, 40.0}) {
    const double exact = std::exp(0.5 * t);
    EXPECT_LE(std::abs(talbot_inverse(F, t, {.nodes = 24, .shift = 0.5}) - exact),
              required_accuracy * exact);
    EXPECT_LE(std::abs(de_hoog_inverse(F, t, {.abscissa = 0.5}) - exact),
              required_accuracy * exact);
  }
}

TEST(DeHoogInversion, OscillationOverAFewPeriods) {
  // ω/(s² + ω²) ↔ sin ωt, with the poles ±iω off the real axis: de Hoog's straight line copes with
  // a few periods over [0, 2T]; compare near the maxima (|sin| ≈ 1) to measure relative accuracy.
  const double omega = 1.0;
  const LaplaceTransform F = [=](LongComplex s) {
    const Real w = omega;
    return w / (s * s + w * w);
  };
  for (double t : {std::numbers::pi / 2.0, 2.5 * std::numbers::pi, 4.5 * std::numbers::pi}) {
    EXPECT_NEAR(de_hoog_inverse(F, t, {.terms = 40}), std::sin(omega * t), required_accuracy) << t;
  }
}

TEST(PoleSubtraction, LocatesPoleAndResidueFromTheTransform) {
  // F = 1/(√s (√s + a)) + 2/(s − p): the pole p is found from a guess 0.1 away, exactly.
  const LongComplex p(0.03L, 0.97L);
  const LaplaceTransform F = [=](LongComplex s) {
    return 1.0L / (std::sqrt(s) * (std::sqrt(s) + 0.7L)) + 2.0L / (s - p);
  };
  const SimplePole pole = locate_simple_pole(F, {0.1, 1.0}, 0.3);
  EXPECT_LE(std::abs(pole.location - p), 1e-16L);
  EXPECT_LE(std::abs(pole.residue - 2.0L), 1e-16L);
}

TEST(PoleSubtraction, LongOscillatingSignalWithBranchPoint) {
  // f = e^{a²t} erfc(a√t) + 2 Re e^{pt}, p = 0.03 + 0.97i, at t = 100 (15 periods, e^{3} growth):
  // Talbot alone cannot enclose p (contour height 2πM/(5t) ≈ 0.3); with p and p̄ subtracted the
  // remainder has only the branch cut.
  const LongComplex p(0.03L, 0.97L);
  const LaplaceTransform F = [=](LongComplex s) {
    return 1.0L / (std::sqrt(s) * (std::sqrt(s) + 0.7L)) + 1.0L / (s - p) +
           1.0L / (s - std::conj(p));
  };
  const std::vector<SimplePole> poles{locate_simple_pole(F, {0.0, 1.0}, 0.3),
                                      locate_simple_pole(F, {0.0, -1.0}, 0.3)};
  for (double t : {10.0, 50.0, 100.0}) {
    const double exact = erfcx(std::complex<double>(0.7 * std::sqrt(t), 0.0)).real() +
                         2.0 * std::exp(0.03 * t) * std::cos(0.97 * t);
    const double value = talbot_inverse_complex_without_poles(F, poles, t).real();
    EXPECT_LE(std::abs(value - exact), required_accuracy * std::exp(0.03 * t)) << t;
  }
}

}  // namespace
}  // namespace riley::reference

// simd_sincos() against the C library's sin and cos (glibc: correctly rounded in practice, < 1 ulp)
// over the ranges the flows use and beyond: the requirement is a relative error < 1e-15 for
// |x| < 1e6. The hardest arguments are the doubles nearest to multiples of π/2, where the result
// is tiny and every bit of the reduction x − nπ/2 counts; they are tested separately.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "flows/simd_sincos.hpp"

namespace riley::flows {
namespace {

struct ErrorStats {
  double worst_sin = 0;
  double worst_cos = 0;
  void add(double x) {
    const SinCos sc = simd_sincos(x);
    worst_sin = std::max(worst_sin, relative_error(sc.sin, std::sin(x)));
    worst_cos = std::max(worst_cos, relative_error(sc.cos, std::cos(x)));
  }
  static double relative_error(double value, double reference) {
    if (reference == 0) return value == 0 ? 0 : std::numeric_limits<double>::infinity();
    return std::abs(value - reference) / std::abs(reference);
  }
};

constexpr double required = 1e-15;

void expect_accurate_on(double lo, double hi, const char* label) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> uniform(lo, hi);
  ErrorStats stats;
  for (int i = 0; i < 400000; ++i) stats.add(uniform(rng));
  std::printf("[ sincos  ] %-28s max relative error: sin %.3e  cos %.3e\n", label, stats.worst_sin,
              stats.worst_cos);
  EXPECT_LT(stats.worst_sin, required) << label;
  EXPECT_LT(stats.worst_cos, required) << label;
}

TEST(SimdSinCos, KernelInterval) {
  expect_accurate_on(-std::numbers::pi / 4, std::numbers::pi / 4, "|x| <= pi/4");
}
TEST(SimdSinCos, ModerateArguments) {
  expect_accurate_on(-20.0, 20.0, "|x| <= 20");
}
TEST(SimdSinCos, LargeArguments) {
  expect_accurate_on(-1e3, 1e3, "|x| <= 1e3");
}
TEST(SimdSinCos, UpToOneMillion) {
  expect_accurate_on(-1e6, 1e6, "|x| <= 1e6");
}

TEST(SimdSinCos, NearMultiplesOfHalfPi) {
  // x = the doubles at and next to fl(k·π/2) for k up to 636000 (|x| ≤ 1e6): sin or cos is
  // as small as ~1e-11 there, and a reduction error of 1e-27 would already cost 1e-16.
  ErrorStats stats;
  const double half_pi = std::numbers::pi / 2;
  for (long k = -636000; k <= 636000; k += 7) {
    const double x = static_cast<double>(k) * half_pi;
    stats.add(x);
    stats.add(std::nextafter(x, 2e6));
    stats.add(std::nextafter(x, -2e6));
  }
  std::printf("[ sincos  ] %-28s max relative error: sin %.3e  cos %.3e\n", "x near k pi/2",
              stats.worst_sin, stats.worst_cos);
  EXPECT_LT(stats.worst_sin, required);
  EXPECT_LT(stats.worst_cos, required);
}

TEST(SimdSinCos, SpecialValues) {
  EXPECT_EQ(simd_sincos(0.0).sin, 0.0);
  EXPECT_EQ(simd_sincos(0.0).cos, 1.0);
  EXPECT_EQ(simd_sincos(1e-300).sin, 1e-300);  // sin x = x below the first rounding
  EXPECT_EQ(simd_sincos(1e-300).cos, 1.0);
  EXPECT_EQ(simd_sincos(-1e-10).sin, std::sin(-1e-10));
  EXPECT_TRUE(std::isnan(simd_sincos(std::numeric_limits<double>::quiet_NaN()).sin));
}

TEST(SimdSinCos, VectorizedLoopGivesTheSameValues) {
  // The kernel under `#pragma omp simd` (as the flows use it) against its scalar calls.
  std::vector<double> x(1000), s(1000), c(1000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = -500.0 + 1.0123 * static_cast<double>(i);
  double* __restrict sp = s.data();
  double* __restrict cp = c.data();
  const double* __restrict xp = x.data();
#pragma omp simd
  for (std::size_t i = 0; i < x.size(); ++i) {
    const SinCos sc = simd_sincos(xp[i]);
    sp[i] = sc.sin;
    cp[i] = sc.cos;
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_LT(ErrorStats::relative_error(s[i], std::sin(x[i])), required);
    EXPECT_LT(ErrorStats::relative_error(c[i], std::cos(x[i])), required);
  }
}

}  // namespace
}  // namespace riley::flows

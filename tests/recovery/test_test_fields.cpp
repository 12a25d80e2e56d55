// The analytic fields' derivatives, checked against finite differences of their velocity and,
// for Ethier–Steinman, against the Navier–Stokes identities it satisfies: ∇·u = 0, Δu = −d²u and
// u·∇u = −∇p with the pressure of NOTES.md.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "recovery/test_fields.hpp"

using namespace riley;
using namespace riley::recovery;

namespace {

// Pressure of the Ethier–Steinman flow at t = 0 (NOTES.md), a = π/4, d = π/2.
double ethier_pressure(const Vec3& x) {
  const double a = std::numbers::pi / 4, d = std::numbers::pi / 2;
  return -(a * a / 2) * (std::exp(2 * a * x[0]) + std::exp(2 * a * x[1]) + std::exp(2 * a * x[2]) +
                         2 * std::sin(a * x[0] + d * x[1]) * std::cos(a * x[2] + d * x[0]) *
                             std::exp(a * (x[1] + x[2])) +
                         2 * std::sin(a * x[1] + d * x[2]) * std::cos(a * x[0] + d * x[1]) *
                             std::exp(a * (x[2] + x[0])) +
                         2 * std::sin(a * x[2] + d * x[0]) * std::cos(a * x[1] + d * x[2]) *
                             std::exp(a * (x[0] + x[1])));
}

Vec3 unit(int j) {
  return Vec3::Unit(j);
}

}  // namespace

TEST(TestFields, GradientAndLaplacianMatchFiniteDifferences) {
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> coordinate(0.0, 4.0);
  for (const TestField field : {TestField::sines, TestField::ethier_steinman}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Vec3 x(coordinate(random), coordinate(random), coordinate(random));
      const TestFieldSample s = evaluate(field, x);
      // Velocities are O(1)–O(20) on [0,4]³ (e^{π} ≈ 23 for Ethier): scale the tolerances by it.
      const double scale = 1.0 + s.velocity.norm() + s.gradient.norm();
      // Central differences, step 1e-5: truncation h²/6 |u'''| ~ 1e-10 · scale, round-off
      // ε|u|/h ~ 1e-11 · scale: 1e-8 · scale has a wide margin.
      const double h = 1e-5;
      for (int j = 0; j < 3; ++j) {
        const Vec3 derivative = (evaluate(field, x + h * unit(j)).velocity -
                                 evaluate(field, x - h * unit(j)).velocity) /
                                (2 * h);
        EXPECT_LT((derivative - s.gradient.col(j)).norm(), 1e-8 * scale);
      }
      // Second differences, step 1e-3: truncation h²/12 |u''''| ~ 1e-7 · scale, round-off
      // 4ε|u|/h² ~ 1e-9 · scale: 1e-5 · scale.
      const double k = 1e-3;
      Vec3 laplacian = Vec3::Zero();
      for (int j = 0; j < 3; ++j) {
        laplacian += (evaluate(field, x + k * unit(j)).velocity - 2 * s.velocity +
                      evaluate(field, x - k * unit(j)).velocity) /
                     (k * k);
      }
      EXPECT_LT((laplacian - s.laplacian).norm(), 1e-5 * scale * scale);
      EXPECT_LT((s.convective - s.gradient * s.velocity).norm(), 1e-14 * scale * scale);
    }
  }
}

TEST(TestFields, EthierSteinmanSolvesNavierStokes) {
  std::mt19937_64 random(2);
  std::uniform_real_distribution<double> coordinate(0.0, 4.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 x(coordinate(random), coordinate(random), coordinate(random));
    const TestFieldSample s = evaluate(TestField::ethier_steinman, x);
    const double scale = 1.0 + s.gradient.norm() * (1.0 + s.velocity.norm());
    EXPECT_LT(std::abs(s.gradient.trace()), 1e-13 * scale);  // divergence free
    // Steady part of Navier–Stokes for a Beltrami flow: u·∇u = −∇p (central differences of p,
    // step 1e-5: error ~1e-10 · |∇p|).
    Vec3 pressure_gradient;
    const double h = 1e-5;
    for (int j = 0; j < 3; ++j) {
      pressure_gradient[j] =
          (ethier_pressure(x + h * unit(j)) - ethier_pressure(x - h * unit(j))) / (2 * h);
    }
    EXPECT_LT((s.convective + pressure_gradient).norm(), 1e-7 * scale);
  }
}

TEST(TestFields, SinesIsThesisEquation495) {
  const Vec3 x(0.3, 1.1, 2.7);
  const double w = std::numbers::pi / 2;
  const TestFieldSample s = evaluate(TestField::sines, x);
  EXPECT_DOUBLE_EQ(s.velocity[0], std::sin(w * 0.3) * std::sin(w * 1.1) * std::sin(w * 2.7));
  EXPECT_EQ(s.velocity[1], 0.0);
  EXPECT_EQ(s.velocity[2], 0.0);
  EXPECT_NEAR(s.laplacian[0], -3 * w * w * s.velocity[0], 1e-15);
}

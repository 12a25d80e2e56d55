// Candelier, Angilella & Souhar (2004): heavy sphere in a fluid in solid-body rotation, with the
// parameters of the Riley example (Daitche 2013; thesis §3.6.2).
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <cmath>
#include <complex>

#include "core/error.hpp"
#include "mpmath_values.hpp"
#include "mre_residual.hpp"
#include "record.hpp"
#include "reference/candelier_vortex.hpp"
#include "reference/de_hoog_inversion.hpp"
#include "reference/pole_subtraction.hpp"

namespace riley::reference {
namespace {

using Complex = std::complex<double>;
using LongComplex = std::complex<long double>;

double relative_error(Complex value, Complex exact) {
  return std::abs(value - exact) / std::abs(exact);
}

TEST(CandelierVortex, MatchesMpmathTalbotInversion) {
  // mpmath inverts the transform, written out independently in the generator, by Talbot's method
  // in 150 digits (self-checked to 1e-20). The closed form here is accurate to rounding times the
  // size of the terms (the spiral amplitude): measured 1.8e-14; 1e-13.
  const CandelierSolution with(CandelierParameters{}, BassetHistory::included);
  const CandelierSolution without(CandelierParameters{}, BassetHistory::neglected);
  testing::WorstError worst("worst_relative_error");
  for (const auto& entry : testing::candelier_values) {
    EXPECT_LE(worst(relative_error(with.planar_position(entry.t), entry.position_with_history)),
              1e-13)
        << entry.t;
    EXPECT_LE(worst(relative_error(with.planar_velocity(entry.t), entry.velocity_with_history)),
              1e-13)
        << entry.t;
    EXPECT_LE(
        worst(relative_error(without.planar_position(entry.t), entry.position_without_history)),
        1e-13)
        << entry.t;
    EXPECT_LE(
        worst(relative_error(without.planar_velocity(entry.t), entry.velocity_without_history)),
        1e-13)
        << entry.t;
  }
}

TEST(CandelierVortex, NoHistoryLaplaceSolutionMatchesTheCharacteristicRoots) {
  // Without history the √s partial fractions (four roots ±√s_i) must reduce to the two
  // exponentials of the roots s_1, s_2 of M s² + k s + (3/2) m_f Ω² − iΩk: same to rounding.
  const CandelierParameters parameters;
  const CandelierSolution without(parameters, BassetHistory::neglected);
  for (double t : {0.0, 0.1, 1.0, 10.0, 37.0, 100.0}) {
    const Complex closed = candelier_position_without_history_closed_form(parameters, t);
    EXPECT_LE(relative_error(without.planar_position(t), closed), 1e-13) << t;
  }
}

TEST(CandelierVortex, InitialConditions) {
  const CandelierSolution with(CandelierParameters{}, BassetHistory::included);
  EXPECT_LE(std::abs(with.planar_position(0.0) - Complex(1.0, 0.0)), 1e-15);
  EXPECT_LE(std::abs(with.planar_velocity(0.0) - Complex(0.0, 1.0)), 1e-15);  // u(x0) = Ω e_z × x0
  EXPECT_LE((with.position(0.0) - Vec3(1.0, 0.0, 0.0)).norm(), 1e-15);
}

TEST(CandelierVortex, PoleSubtractedTalbotInversionFromTheTransformAlone) {
  // Independent of the roots: the spiral's pole is located by contour integrals of Ẑ(s) itself,
  // starting from the no-history pole as a guess (0.035 away); the rest (branch cut) by Talbot.
  // Talbot (M = 24, long double) on the remainder: measured 1.7e-14; 1e-12.
  const CandelierSolution with(CandelierParameters{}, BassetHistory::included);
  const auto& transform = with.planar_position_transform();
  const LaplaceTransform F = [&](LongComplex s) { return transform(s); };
  const Complex guess(0.0617, 0.953);  // no-history pole (candelier_position_without_history_...)
  const std::vector<SimplePole> poles{locate_simple_pole(F, guess, 0.2)};
  EXPECT_LE(std::abs(Complex(static_cast<double>(poles[0].location.real()),
                             static_cast<double>(poles[0].location.imag())) -
                     with.growth_exponent()),
            1e-13);
  testing::WorstError worst("worst_relative_error");
  for (double t : {0.5, 5.0, 20.0, 50.0, 100.0}) {
    const Complex numerical = talbot_inverse_complex_without_poles(F, poles, t);
    EXPECT_LE(worst(relative_error(numerical, with.planar_position(t))), 1e-12) << t;
  }
}

TEST(CandelierVortex, DeHoogInversionOverTheFirstRevolutions) {
  // de Hoog's method on the raw transform (no pole information) is accurate while the spiral
  // makes few turns over [0, 2T]: measured 3.7e-14 up to t = 20 (3 revolutions); 1e-12.
  const CandelierSolution with(CandelierParameters{}, BassetHistory::included);
  const auto& transform = with.planar_position_transform();
  const LaplaceTransform F = [&](LongComplex s) { return transform(s); };
  const DeHoogOptions options{
      .terms = 40, .period_factor = 2.0, .tolerance = 1e-19, .abscissa = 0.035};
  testing::WorstError worst("worst_relative_error_up_to_t20");
  for (double t : {0.5, 2.0, 8.0, 20.0}) {
    EXPECT_LE(
        worst(relative_error(de_hoog_inverse_complex(F, t, options), with.planar_position(t))),
        1e-12)
        << t;
  }
  // Beyond a few revolutions the accuracy degrades (recorded, documented in de_hoog_inversion.hpp).
  for (double t : {30.0, 50.0, 100.0}) {
    RecordProperty(fmt::format("relative_error_t{:g}", t),
                   fmt::format("{:.3g}", relative_error(de_hoog_inverse_complex(F, t, options),
                                                        with.planar_position(t))));
  }
}

TEST(CandelierVortex, SatisfiesTheMaxeyRileyEquationInTheTimeDomain) {
  // Residual of M dV/dt = −(3/2) m_f Ω² Z + k g + C_B d/dt ∫ g/√(t−τ), g = iΩZ − V, with the
  // history integral by quadrature of g' = iΩV − A: zero to rounding and quadrature accuracy
  // (measured 3.3e-15 of the largest force); 1e-12.
  const CandelierParameters parameters;
  for (BassetHistory history : {BassetHistory::included, BassetHistory::neglected}) {
    const CandelierSolution solution(parameters, history);
    const Complex i(0.0, 1.0);
    const double omega = parameters.rotation_rate;
    const auto slip = [&](double tau) {
      return i * omega * solution.planar_position(tau) - solution.planar_velocity(tau);
    };
    const auto slip_rate = [&](double tau) {
      return i * omega * solution.planar_velocity(tau) - solution.planar_acceleration(tau);
    };
    testing::WorstError worst(history == BassetHistory::included
                                  ? "worst_relative_residual_with_history"
                                  : "worst_relative_residual_without_history");
    for (double t : {0.01, 0.7, 6.0, 45.0, 100.0}) {
      const auto terms = testing::mre_residual(
          solution.coefficients(), t, solution.planar_acceleration(t),
          -omega * omega * solution.planar_position(t), slip, slip_rate, Complex(0.0));
      EXPECT_LE(worst(terms.relative()), 1e-12) << "t = " << t;
    }
  }
}

TEST(CandelierVortex, LongTimeSpiralFollowsTheCharacteristicExponent) {
  // Z(t) − A e^{λt} = O(t^{−3/2}) (the algebraic branch-cut part; its 1/√t term cancels), while
  // A e^{λt} grows: the relative difference must fall below 1e-4 by t = 100 and decrease.
  // λ solves Candelier et al.'s characteristic equation P(√λ) = 0 on the principal branch; check
  // that directly by Newton in the s plane from the no-history exponent.
  const CandelierSolution with(CandelierParameters{}, BassetHistory::included);
  const Complex lambda = with.growth_exponent();
  const auto& P = with.planar_position_transform().denominator();
  Complex s(0.0617, 0.953);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Complex q = std::sqrt(s);
    const Complex dP_ds = P.derivative()(q) / (2.0 * q);
    s -= P(q) / dP_ds;
  }
  EXPECT_LE(std::abs(s - lambda), 1e-14);
  double previous = 1.0;
  for (double t : {25.0, 50.0, 100.0}) {
    const Complex asymptote = with.asymptotic_amplitude() * std::exp(lambda * t);
    const double difference = relative_error(asymptote, with.planar_position(t));
    EXPECT_LT(difference, previous) << t;
    previous = difference;
  }
  EXPECT_LT(previous, 1e-4);
  // Growth rate of the radius at late times: d ln r/dt → Re λ.
  const double rate =
      (std::log(with.distance_from_axis(100.0)) - std::log(with.distance_from_axis(90.0))) / 10.0;
  EXPECT_NEAR(rate, lambda.real(), 1e-6);
}

TEST(CandelierVortex, HistorySlowsTheRadialMigration) {
  // Thesis §3.6.2: neglecting the history force overestimates r(100) by a relative error > 14.
  const CandelierSolution with(CandelierParameters{}, BassetHistory::included);
  const CandelierSolution without(CandelierParameters{}, BassetHistory::neglected);
  const double r_with = with.distance_from_axis(100.0);
  const double r_without = without.distance_from_axis(100.0);
  RecordProperty("r100_with_history", fmt::format("{:.15g}", r_with));
  RecordProperty("r100_without_history", fmt::format("{:.15g}", r_without));
  RecordProperty("growth_rate_with_history", fmt::format("{:.15g}", with.growth_exponent().real()));
  RecordProperty("growth_rate_without_history",
                 fmt::format("{:.15g}", without.growth_exponent().real()));
  EXPECT_GT((r_without - r_with) / r_with, 14.0);
  // Values from the mpmath table (t = 100): r = |Z|, 31.1334943295... and 475.967285591...
  EXPECT_NEAR(r_with, 31.133494329515240279, 1e-11);
  EXPECT_NEAR(r_without, 475.96728559187856477, 1e-10);
}

TEST(CandelierVortex, AxialSettlingIsIndependentOfTheRotation) {
  // With gravity along the axis, z(t) is the rectilinear settling solution and x, y are unchanged.
  CandelierParameters parameters;
  parameters.axial_gravity = -9.81;
  const CandelierSolution solution(parameters, BassetHistory::included);
  const CandelierSolution planar(CandelierParameters{}, BassetHistory::included);
  SettlingParameters settling;
  settling.radius = parameters.radius;
  settling.particle_density = parameters.particle_density;
  settling.fluid_density = parameters.fluid_density;
  settling.kinematic_viscosity = parameters.kinematic_viscosity;
  settling.gravity = Vec3(0.0, 0.0, -9.81);
  const SettlingSolution axial(settling, BassetHistory::included);
  for (double t : {0.3, 3.0, 30.0}) {
    EXPECT_EQ(solution.position(t).z(), axial.position(t).z());
    EXPECT_EQ(solution.position(t).x(), planar.position(t).x());
    EXPECT_LT(solution.velocity(t).z(), 0.0);
  }
}

TEST(CandelierVortex, RejectsNonPhysicalParameters) {
  CandelierParameters parameters;
  parameters.radius = -1.0;
  EXPECT_THROW(CandelierSolution(parameters, BassetHistory::included), core::InputError);
  parameters = CandelierParameters{};
  parameters.kinematic_viscosity = 0.0;
  EXPECT_THROW(CandelierSolution(parameters, BassetHistory::included), core::InputError);
}

}  // namespace
}  // namespace riley::reference

// The damping that gives a prescribed restitution (restitution_damping.hpp), against closed
// forms: the undamped Hertz impact (duration 2.9432 δ_max/v) and the clamped linear
// spring–dashpot (Schwager & Pöschel 2007, Granular Matter 9:465; derived in the comments).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/hertz_theory.hpp"
#include "dem/restitution_damping.hpp"

namespace riley::dem {
namespace {

// Clamped linear dashpot x'' = −x − 2β x' (γ = 2β), x(0) = 0, x'(0) = 1:
//   x = e^{−βs} sin(ωs)/ω, ω = √(1 − β²); the force x + 2βx' vanishes when
//   tan(ωs) = −2βω/(1 − 2β²); after that the clamp keeps it zero and the velocity is constant,
//   so e = −x'(s_e) with ω s_e = π − atan(2βω/(1 − 2β²)) for β < 1/√2.
double clamped_linear_restitution(double beta) {
  const double omega = std::sqrt(1 - beta * beta);
  const double phase = std::numbers::pi - std::atan(2 * beta * omega / (1 - 2 * beta * beta));
  const double s = phase / omega;
  return -std::exp(-beta * s) * (std::cos(phase) - beta / omega * std::sin(phase));
}

TEST(RestitutionDamping, NoDampingIsElastic) {
  // Energy is conserved: e = 1 up to the integration error (RK4, h = 2e-4: ~1e-12).
  EXPECT_NEAR(restitution_of_damping(NormalLaw::hertz, 0.0), 1.0, 1e-9);
  EXPECT_NEAR(restitution_of_damping(NormalLaw::linear, 0.0), 1.0, 1e-9);
  EXPECT_EQ(damping_for_restitution(NormalLaw::hertz, 1.0), 0.0);
}

TEST(RestitutionDamping, UndampedHertzDurationIsTheClosedForm) {
  // Units of restitution_damping.hpp (m* = 1, k = 1, v0 = 1): δ_max = (5/4)^{2/5},
  // t_c = (4/5) B(2/5, 1/2) δ_max = 2.94325 × 1.09336 = 3.21804.
  const double expected = hertz_duration_constant() * std::pow(1.25, 0.4);
  EXPECT_NEAR(hertz_duration_constant(), 2.9432, 1e-4);
  EXPECT_NEAR(dimensionless_contact_duration(NormalLaw::hertz, 0.0), expected, 1e-8);
  // Linear: half a period, π.
  EXPECT_NEAR(dimensionless_contact_duration(NormalLaw::linear, 0.0), std::numbers::pi, 1e-8);
}

TEST(RestitutionDamping, ClampedLinearDashpotMatchesTheClosedForm) {
  // The exit is interpolated (cubic Hermite) and RK4 is exact to ~h⁴: 1e-9 with margin.
  for (double beta : {0.02, 0.1, 0.3, 0.5, 0.65}) {
    EXPECT_NEAR(restitution_of_damping(NormalLaw::linear, 2 * beta),
                clamped_linear_restitution(beta), 1e-9)
        << "beta = " << beta;
  }
}

TEST(RestitutionDamping, HertzRestitutionConvergesWithTheStep) {
  // The Hertz damping ∝ x^{1/4} x' is not smooth at the ends of the contact, so RK4 converges
  // below fourth order there; the default step (2e-4) must agree with a 4× finer one to 1e-7,
  // far below the 1 % the DEM tests ask for.
  for (double g : {0.1, 0.5, 1.5}) {
    const double coarse = restitution_of_damping(NormalLaw::hertz, g);
    const double fine = restitution_of_damping(NormalLaw::hertz, g, 5e-5);
    EXPECT_NEAR(coarse, fine, 1e-7) << "damping " << g;
  }
}

TEST(RestitutionDamping, InversionRoundTripsAndIsMonotone) {
  double previous = 0;
  for (double e : {0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 0.9, 0.99}) {
    for (NormalLaw law : {NormalLaw::hertz, NormalLaw::linear}) {
      const double g = damping_for_restitution(law, e);
      EXPECT_NEAR(restitution_of_damping(law, g), e, 1e-10) << e;
    }
    const double g = damping_for_restitution(NormalLaw::hertz, e);
    if (previous > 0) {
      EXPECT_LT(g, previous);  // more restitution, less damping
    }
    previous = g;
  }
  EXPECT_THROW((void)damping_for_restitution(NormalLaw::hertz, 0.0), std::invalid_argument);
  EXPECT_THROW((void)damping_for_restitution(NormalLaw::hertz, 1.2), std::invalid_argument);
}

TEST(RestitutionDamping, LinearOscillatorFormulaIsOnlyApproximateForHertz) {
  // The common γ(e) of the unclamped linear oscillator, γ = −2 ln e/√(π² + ln² e), used for the
  // Hertz law (as many codes do) misses the set restitution by more than 1 % at e = 0.3: the
  // reason the damping is computed here (Thornton, Cummins & Cleary 2013, §3).
  const double e = 0.3;
  const double l = std::log(e);
  const double naive = -2 * l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
  // The linear law's γ is 2β; in the Hertz law the same coefficient multiplies √(m k(δ)).
  EXPECT_GT(std::abs(restitution_of_damping(NormalLaw::hertz, naive) - e), 0.01);
}

}  // namespace
}  // namespace riley::dem

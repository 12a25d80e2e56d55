// Rarefaction (thesis §2.2.5, Eq. 2.60–2.64) against hand computations.
#include <gtest/gtest.h>

#include <cmath>

#include "validity/conventions.hpp"
#include "validity/rarefaction.hpp"

namespace riley::validity {
namespace {

TEST(Rarefaction, KnudsenAndSlipCoefficient) {
  // Kn = λ/a = 6.5e-8/1e-6 = 0.065 (Eq. 2.60).
  EXPECT_NEAR(knudsen_number(6.5e-8, 1e-6), 0.065, 1e-15);
  // β⁻¹ = (2 − σ)/σ Kn: 1.5 Kn for σ = 0.8 and 9 Kn for σ = 0.2 (Eq. 2.63; NOTES.md).
  EXPECT_NEAR(inverse_slip_coefficient(0.065, typical_accommodation), 1.5 * 0.065, 1e-15);
  EXPECT_NEAR(inverse_slip_coefficient(0.065, polished_accommodation), 9 * 0.065, 1e-14);
}

TEST(Rarefaction, DragErrorFollowsFromTheDragRatio) {
  // Eq. (2.62): ratio (1 + 2b)/(1 + 3b); b = 0.0975: 1.195/1.2925 = 0.924565, so the error is
  // 1 − ratio = b/(1 + 3b) = 0.0975/1.2925 = 0.0754352 (the thesis prints 2b/(1 + 3b)).
  const double b = 0.0975;
  EXPECT_NEAR(slip_drag_ratio(b), 1.195 / 1.2925, 1e-15);
  EXPECT_NEAR(slip_drag_error(b), 0.0975 / 1.2925, 1e-15);
  EXPECT_NEAR(slip_drag_error(b), 1 - slip_drag_ratio(b), 1e-15);
}

TEST(Rarefaction, OnePercentBoundOfEquationTwoSixtyFour) {
  // Kn = 0.01 on typical surfaces: E = 0.015/1.045 = 1.44 % ("one percent error bound", Eq. 2.64);
  // polished surfaces reach ~1 % already at Kn = 1e-3: 0.009/1.027 = 0.88 %.
  EXPECT_NEAR(slip_drag_error(inverse_slip_coefficient(0.01, typical_accommodation)), 0.015 / 1.045,
              1e-15);
  EXPECT_NEAR(slip_drag_error(inverse_slip_coefficient(1e-3, polished_accommodation)),
              0.009 / 1.027, 1e-15);
}

TEST(Rarefaction, KineticMeanFreePathOfAir) {
  // λ = (μ/p)√(πRθ/2) (thesis footnote to Eq. 2.63), air at 20 °C and 1 atm: μ = 1.81e-5 Pa s,
  // R = 287.05 J/(kg K): (1.81e-5/101325) × √(π × 287.05 × 293.15/2) = 1.78633e-10 × 363.566
  // = 6.4945e-8 m, the textbook ~65 nm ("about 3 μm" minimum radius for Kn < 0.01 after Eq. 2.64
  // uses the same order: 65 nm/0.01 = 6.5 μm diameter).
  EXPECT_NEAR(kinetic_mean_free_path(1.81e-5, 101325, 287.05, 293.15), 6.494498574813452e-08,
              1e-20);
}

}  // namespace
}  // namespace riley::validity

// The kernel-approximation error of the periodic case (thesis §3.6.1, Eq. 3.68, Fig. 3.12a):
// E_2π(t_w = 0.2π, m) for the tables F.1 and F.2 stays below its bound I_1/√t_w and decreases
// with m, though not strictly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "history/kernel_error.hpp"
#include "history/kernel_table.hpp"

namespace riley::history {
namespace {

constexpr double kWindow = 0.2 * std::numbers::pi;

// Independent values: mpmath at 30 digits, Basset part by mpmath.quadosc, exponentials in closed
// form, 40 phases (script in docs/verification/history.md).
TEST(PeriodicError, MatchesMpmath) {
  EXPECT_NEAR(periodic_error(kernel_table("I1", 4), kWindow), 0.0014553028837, 1e-13);
  EXPECT_NEAR(periodic_error(kernel_table("I1", 5), kWindow), 0.00180362422752, 1e-13);
  EXPECT_NEAR(periodic_error(kernel_table("I1", 6), kWindow), 0.00196841069597, 1e-13);
}

// Eq. (3.68): E(t) ≤ I_1/√t_w at every t, hence for the mean. The measured margin (E/bound) is
// 0.015 … 0.17 (docs/verification/history.md), i.e. "up to more than an order of magnitude" below.
TEST(PeriodicError, BelowTheBound) {
  for (const char* name : {"I1", "I2t"}) {
    std::printf("table %s, t_w = 0.2π:   m   I_1          E_2π        I_1/√t_w    E/bound\n", name);
    for (int m = 1; m <= 10; ++m) {
      const KernelTable kernel = kernel_table(name, m);
      const double error = periodic_error(kernel, kWindow);
      const double bound = i1_bound(kernel).value / std::sqrt(kWindow);
      std::printf("                          %2d   %.4e   %.4e   %.4e   %.3f\n", m,
                  i1_bound(kernel).value, error, bound, error / bound);
      EXPECT_LT(error, bound) << name << " m = " << m;
      EXPECT_LT(error, 0.2 * bound) << name << " m = " << m;
    }
  }
}

// "Decreases (not strictly)": the error falls by three orders of magnitude from m = 1 to 10 and its
// running minimum decreases, but E_2π(0.2π) rises from m = 4 to m = 6
// (I1: 1.46e-3, 1.80e-3, 1.97e-3; I2t from m = 5 to 6: 1.28e-3 → 1.90e-3), as the thesis notes for
// Fig. 3.12 ("not as robustly"). We assert the overall decrease and that no increase exceeds a
// factor 1.5.
TEST(PeriodicError, DecreasesWithM) {
  for (const char* name : {"I1", "I2t"}) {
    double previous = periodic_error(kernel_table(name, 1), kWindow);
    const double first = previous;
    double running_minimum = previous;
    for (int m = 2; m <= 10; ++m) {
      const double error = periodic_error(kernel_table(name, m), kWindow);
      EXPECT_LT(error, 1.5 * previous) << name << " m = " << m;
      running_minimum = std::min(running_minimum, error);
      previous = error;
    }
    EXPECT_LT(previous, first / 500.0) << name;
    EXPECT_EQ(previous, running_minimum) << name << ": m = 10 is the best";
  }
}

}  // namespace
}  // namespace riley::history

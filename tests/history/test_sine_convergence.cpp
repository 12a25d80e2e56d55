// Verification of the history quadrature on the sine convolution (thesis Eq. 3.8, 3.9, Fig. 3.1,
// Fig. 3.14): convergence orders of the generalized Daitche weights, substepping, and the window +
// exponential tail against the exact integral with the kernel-approximation error included.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "history/history_integral.hpp"
#include "history/kernel_table.hpp"
#include "long_double_quadrature.hpp"
#include "reference/sine_convolution.hpp"
#include "sine_driver.hpp"

namespace riley::history {
namespace {

using testing::drive_sine;

constexpr double kEndTime = 10.0;

// Observed orders log2(e(2h)/e(h)) of a sequence of errors for h halving.
std::vector<double> observed_orders(const std::vector<double>& errors) {
  std::vector<double> orders;
  for (std::size_t i = 1; i < errors.size(); ++i)
    orders.push_back(std::log2(errors[i - 1] / errors[i]));
  return orders;
}

// Prints the measured table (docs/verification/history.md quotes it).
void print_convergence(const char* what, int first_steps, const std::vector<double>& errors) {
  std::printf("%s\n", what);
  int steps = first_steps;
  for (std::size_t i = 0; i < errors.size(); ++i, steps *= 2) {
    if (i == 0) {
      std::printf("  N = %5d  error %.3e\n", steps, errors[i]);
    } else {
      std::printf("  N = %5d  error %.3e  order %.3f\n", steps, errors[i],
                  std::log2(errors[i - 1] / errors[i]));
    }
  }
}

// Thesis Eq. (3.9): the max error over 32 equidistant times of [0, 10] (t = 10 j/32), method
// "full", N_q = 1. Daitche (2013): order p weights give a global error O(h^{p+1}).
// Measured (docs/verification/history.md): p = 1: 1.98, 1.99, 1.99; p = 2: 2.87, 2.89, 2.91;
// p = 3: 3.90, 3.91, 3.91 for N = 128 … 1024 — they rise monotonically to p + 1 (2.96 and 3.96 at
// N = 4096), so the last two orders are asserted within 0.15 of p + 1.
TEST(HistorySine, FullHistoryConvergesAtOrderPPlusOne) {
  Settings settings;
  settings.method = Method::full;
  for (int order = 1; order <= 3; ++order) {
    settings.order = order;
    std::vector<double> errors;
    for (int steps = 128; steps <= 1024; steps *= 2) {
      const std::vector<double> integral = drive_sine(settings, steps, kEndTime);
      double error = 0.0;
      for (int j = 1; j <= 32; ++j) {
        const int k = steps * j / 32;
        error = std::max(error,
                         std::abs(integral[k] - reference::sine_convolution(k * kEndTime / steps)));
      }
      errors.push_back(error);
    }
    print_convergence(
        ("full, N_q = 1, order " + std::to_string(order) + ": max error over t = 10j/32").c_str(),
        128, errors);
    const std::vector<double> orders = observed_orders(errors);
    for (std::size_t i = orders.size() - 2; i < orders.size(); ++i) {
      EXPECT_NEAR(orders[i], order + 1.0, 0.15) << "order " << order << " pair " << i;
    }
    // Error levels at h = 10/1024 (measured 1.86e-5, 6.16e-8, 2.84e-10), 1.5× margin.
    const double level[] = {0.0, 2.8e-5, 9.3e-8, 4.3e-10};
    EXPECT_LT(errors.back(), level[order]) << "order " << order;
  }
}

// Quadrature substepping (thesis §3.3.1): with N_q = 4 fixed and Δt refined, I converges to the
// N_q = 1 result at the quadrature order, |I_{N_q} − I_1| = O((N_q Δt)^{p+1}), at every step
// t_k ∈ [1, 10] (φ = 1/4 … 1). Measured orders (N = 256 … 1024): p = 1: 1.97, 1.98, 1.99;
// p = 2: 2.87, 2.90, 2.93; p = 3: 3.94, 3.89, 3.93. (Over the first steps the start-up — fewer
// points than p + 1, so a lower order — limits p = 3 to 3.5.)
TEST(HistorySine, SubsteppingConvergesToTheUnsubsteppedResult) {
  Settings settings;
  settings.method = Method::full;
  for (int order = 1; order <= 3; ++order) {
    settings.order = order;
    std::vector<double> differences;
    for (int steps = 128; steps <= 1024; steps *= 2) {
      settings.quadrature_substeps = 1;
      const std::vector<double> reference = drive_sine(settings, steps, kEndTime);
      settings.quadrature_substeps = 4;
      const std::vector<double> substepped = drive_sine(settings, steps, kEndTime);
      double difference = 0.0;
      for (int k = steps / 10; k <= steps; ++k) {
        difference = std::max(difference, std::abs(substepped[k] - reference[k]));
      }
      differences.push_back(difference);
    }
    print_convergence(
        ("full, order " + std::to_string(order) + ": max |I(N_q=4) - I(N_q=1)| over t in [1, 10]")
            .c_str(),
        128, differences);
    const std::vector<double> orders = observed_orders(differences);
    for (std::size_t i = orders.size() - 2; i < orders.size(); ++i) {
      EXPECT_NEAR(orders[i], order + 1.0, 0.15) << "order " << order << " pair " << i;
    }
  }
}

// The alternative stencil rule (τ_n only in the last interval) keeps the quadrature order with
// substeps: full history, N_q = 4, max error against the closed form over t ∈ [1, 10]. Measured
// (N = 128 … 4096): p = 2: 3.33, 2.99, 2.87, 2.90, 2.92; p = 3: 4.35, 4.25, 3.97, 3.90, 3.92 —
// the error levels are those of the thesis rule (e.g. 6.2e-8 vs 6.6e-8 at p = 2, N = 4096), the
// pre-asymptotic orders are not monotone; asserted on N = 1024 … 4096.
TEST(HistorySine, AlternativeStencilKeepsTheOrder) {
  Settings settings;
  settings.method = Method::full;
  settings.quadrature_substeps = 4;
  settings.stencil = StencilRule::newest_in_last_interval_only;
  for (int order = 2; order <= 3; ++order) {
    settings.order = order;
    std::vector<double> errors;
    for (int steps = 1024; steps <= 4096; steps *= 2) {
      const std::vector<double> integral = drive_sine(settings, steps, kEndTime);
      double error = 0.0;
      for (int k = steps / 10; k <= steps; ++k) {
        error = std::max(error,
                         std::abs(integral[k] - reference::sine_convolution(k * kEndTime / steps)));
      }
      errors.push_back(error);
    }
    print_convergence(("full, N_q = 4, newest_in_last_interval_only, order " +
                       std::to_string(order) + ": max error over t in [1, 10]")
                          .c_str(),
                      1024, errors);
    const std::vector<double> orders = observed_orders(errors);
    for (std::size_t i = orders.size() - 2; i < orders.size(); ++i) {
      EXPECT_NEAR(orders[i], order + 1.0, 0.15) << "order " << order << " pair " << i;
    }
  }
}

// The kernel-approximation error of a finite history (t0 = 0):
//   E_K(t) = ∫_D^t (K_B − K_T)(s) sin(t − s) ds,
// where D = (N_w − 1 + φ)h is the window length at that step and K_T uses t_i = t̃_i N_w h. The
// integrand is smooth on [D, t] (D ≥ 0.9): composite 20-point Gauss–Legendre in long double.
double kernel_error_of_sine(const KernelTable& kernel, double window_time, double distance,
                            double t) {
  using LD = long double;
  if (t <= distance) return 0.0;
  return static_cast<double>(testing::integrate(
      [&](LD s) {
        LD tail = 0.0L;
        for (std::size_t i = 0; i < kernel.size(); ++i) {
          const LD t_i = kernel.t_normalized[i] * window_time;
          tail += kernel.a[i] * std::sqrt(std::numbers::e_v<LD> / t_i) * std::exp(-s / (2 * t_i));
        }
        return (1.0L / std::sqrt(s) - tail) * std::sin(t - s);
      },
      distance, t, 100, 20));
}

// |I_h(10) − expected| for N = first, 2 first, …, last steps (expected: the exact integral of the
// kernel the method uses, i.e. with the kernel-approximation or truncation error included).
std::vector<double> deviations_at_end(const Settings& settings, int first, int last,
                                      double expected) {
  std::vector<double> deviations;
  for (int steps = first; steps <= last; steps *= 2) {
    const std::vector<double> integral = drive_sine(settings, steps, kEndTime);
    deviations.push_back(std::abs(integral[steps] - expected));
  }
  return deviations;
}

// Window + tail cover [t0, t] exactly once: I_h → I − E_K at the quadrature order (a skipped or
// doubled interval would leave an O(h) error), and the error against the exact I stagnates at the
// kernel-approximation error (the plateau of thesis Fig. 3.14), here t_w = 1, m = 10 (Table F.1).
// Measured orders (N = 1280 … 5120): 2.89, 2.92, 2.95 (order 2), rising to 3.
TEST(HistorySine, WindowTailConvergesToTheKernelApproximation) {
  Settings settings;
  settings.method = Method::window_tail;
  settings.order = 2;
  settings.window = 1.0;
  settings.kernel = kernel_table("I1", 10);
  const double kernel_error = kernel_error_of_sine(settings.kernel, 1.0, 1.0, kEndTime);
  std::vector<double> deviations;
  double last_error = 0.0;
  for (int steps = 1280; steps <= 5120; steps *= 2) {
    const std::vector<double> integral = drive_sine(settings, steps, kEndTime);
    const double exact = reference::sine_convolution(kEndTime);
    deviations.push_back(std::abs(integral[steps] - (exact - kernel_error)));
    last_error = std::abs(integral[steps] - exact);
  }
  print_convergence("window_tail I1 m=10, t_w=1, order 2: |I_h(10) - (I(10) - E_K(10))|", 1280,
                    deviations);
  std::printf("  E_K(10) = %.4e, |I_h(10) - I(10)| at N = 5120: %.4e\n", kernel_error, last_error);
  for (const double order : observed_orders(deviations)) EXPECT_NEAR(order, 3.0, 0.15);
  // Plateau: |I_h − I| = |E_K(10)| = 5.03e-5 up to the quadrature error (5e-10 here).
  EXPECT_NEAR(last_error, std::abs(kernel_error), 1e-3 * std::abs(kernel_error));
  EXPECT_NEAR(std::abs(kernel_error), 5.03e-5, 0.01e-5);
}

// The same with substepping N_q = 3, sampled at 40 steps of every phase φ = 1/3, 2/3, 1: the tail
// boundary sits at D = (N_w − 1 + φ)h (thesis Eq. 3.33). Measured orders: 2.94, 2.95.
TEST(HistorySine, WindowTailWithSubstepsAtEveryPhase) {
  Settings settings;
  settings.method = Method::window_tail;
  settings.order = 2;
  settings.window = 1.0;
  settings.quadrature_substeps = 3;
  settings.kernel = kernel_table("I1", 10);
  std::vector<double> deviations;
  for (int steps = 960; steps <= 3840; steps *= 2) {
    const std::vector<double> integral = drive_sine(settings, steps, kEndTime);
    const double dt = kEndTime / steps;
    const double h = 3 * dt;
    const int window_steps = static_cast<int>(std::lround(1.0 / h));
    double deviation = 0.0;
    for (int k = steps / 5; k <= steps; k += steps / 40 + 1) {
      const double phi = ((k - 1) % 3 + 1) / 3.0;
      const double distance = (window_steps - 1 + phi) * h;
      const double t = k * dt;
      const double expected = reference::sine_convolution(t) -
                              kernel_error_of_sine(settings.kernel, window_steps * h, distance, t);
      deviation = std::max(deviation, std::abs(integral[k] - expected));
    }
    deviations.push_back(deviation);
  }
  print_convergence(
      "window_tail I1 m=10, t_w=1, order 2, N_q=3: max over 40 steps of |I_h - (I - E_K)|", 960,
      deviations);
  for (const double order : observed_orders(deviations)) EXPECT_NEAR(order, 3.0, 0.15);
}

// First-order weights and the first-order tail increment (thesis Eq. 3.36, derived): order 2.
TEST(HistorySine, FirstOrderWindowTail) {
  Settings settings;
  settings.method = Method::window_tail;
  settings.order = 1;
  settings.window = 1.0;
  settings.kernel = kernel_table("I2t", 6);
  const double kernel_error = kernel_error_of_sine(settings.kernel, 1.0, 1.0, kEndTime);
  const std::vector<double> deviations =
      deviations_at_end(settings, 640, 2560, reference::sine_convolution(kEndTime) - kernel_error);
  print_convergence("window_tail I2t m=6, t_w=1, order 1: |I_h(10) - (I(10) - E_K(10))|", 640,
                    deviations);
  for (const double order : observed_orders(deviations)) EXPECT_NEAR(order, 2.0, 0.15);
}

// Third order (Daitche 2013 weights, cubic departing-interval increment) with N_q = 2: order 4.
// Measured (N = 640, 1280, 2560; h = 2Δt): 3.92, 3.94.
TEST(HistorySine, ThirdOrderWindowTailWithSubsteps) {
  Settings settings;
  settings.method = Method::window_tail;
  settings.order = 3;
  settings.quadrature_substeps = 2;
  settings.window = 1.0;
  settings.kernel = kernel_table("I1", 10);
  const double kernel_error = kernel_error_of_sine(settings.kernel, 1.0, 1.0, kEndTime);
  const std::vector<double> deviations =
      deviations_at_end(settings, 640, 2560, reference::sine_convolution(kEndTime) - kernel_error);
  print_convergence("window_tail I1 m=10, t_w=1, order 3, N_q=2: |I_h(10) - (I(10) - E_K(10))|",
                    640, deviations);
  for (const double order : observed_orders(deviations)) EXPECT_NEAR(order, 4.0, 0.15);
}

// The plain window (no tail, Dorgan & Loth 2007) converges to the truncated integral
// ∫_{t−t_w}^t sin τ/√(t−τ) dτ. Measured orders (N = 1280, 2560, 5120): 2.89, 2.93.
TEST(HistorySine, WindowWithoutTail) {
  Settings settings;
  settings.method = Method::window;
  settings.order = 2;
  settings.window = 1.0;
  const KernelTable no_tail{"zero", {0.0}, {1.0}};
  const double truncated =
      reference::sine_convolution(kEndTime) - kernel_error_of_sine(no_tail, 1.0, 1.0, kEndTime);
  const std::vector<double> deviations = deviations_at_end(settings, 1280, 5120, truncated);
  print_convergence("window (no tail), t_w=1, order 2: |I_h(10) - truncated integral|", 1280,
                    deviations);
  for (const double order : observed_orders(deviations)) EXPECT_NEAR(order, 3.0, 0.15);
}

}  // namespace
}  // namespace riley::history

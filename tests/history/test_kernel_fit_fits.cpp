// Tiny kernel fits (m = 1–3, thesis §3.3.2) against known optima: the published Table F.2 (I_2t)
// and F.1 (I_1, m = 1 without the weight bound), and independent one-dimensional minimizations
// of the history module's cost functions.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12 + AVX-512 + Eigen false positive

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "history/kernel_error.hpp"
#include "history/kernel_fit/kernel_fit.hpp"
#include "history/kernel_fit/nelder_mead.hpp"
#include "history/kernel_table.hpp"

namespace riley::history {
namespace {

KernelFitSettings settings_for(KernelFitCost cost, int m, double max_weight = 1.0) {
  KernelFitSettings s;
  s.cost = cost;
  s.exponentials = m;
  s.restarts = 8;
  s.max_weight = max_weight;
  return s;
}

// Golden-section minimization of a unimodal f on [low, high] to |interval| ≤ 1e-10.
double golden_minimum(const std::function<double(double)>& f, double low, double high) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = high - ratio * (high - low), d = low + ratio * (high - low);
  double fc = f(c), fd = f(d);
  while (high - low > 1e-10) {
    if (fc < fd) {
      high = d;
      d = c;
      fd = fc;
      c = high - ratio * (high - low);
      fc = f(c);
    } else {
      low = c;
      c = d;
      fc = fd;
      d = low + ratio * (high - low);
      fd = f(d);
    }
  }
  return 0.5 * (low + high);
}

// I_2t, m = 1 … 3: the fits reproduce Table F.2 (all a_i inside the box there) to its printed
// 10 digits: measured ≤ 8.4e-11 relative in every a_i, t̃_i (≤ 1.6e-7 up to m = 9, except m = 7
// and 10, where the fit is 0.26 % and 3.0 % lower in I_2t than F.2), asserted 1e-9; the cost to
// 4e-14 relative, asserted 1e-12.
TEST(KernelFitFits, I2tReproducesTableF2) {
  const std::vector<KernelFit> fits = fit_kernel_sequence(settings_for(KernelFitCost::i2t, 3));
  ASSERT_EQ(fits.size(), 3u);
  for (int m = 1; m <= 3; ++m) {
    const KernelFit& fit = fits[static_cast<std::size_t>(m - 1)];
    const KernelTable published = kernel_table("I2t", m);
    ASSERT_EQ(fit.table.size(), static_cast<std::size_t>(m));
    EXPECT_NEAR(fit.cost_value, i2t_cost(published), 1e-12 * fit.cost_value) << "m " << m;
    EXPECT_LE(fit.cost_value, i2t_cost(published) * (1.0 + 1e-12));
    for (int i = 0; i < m; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      EXPECT_NEAR(fit.table.a[ui], published.a[ui], 1e-9 * published.a[ui])
          << "m " << m << " a_" << i;
      EXPECT_NEAR(fit.table.t_normalized[ui], published.t_normalized[ui],
                  1e-9 * published.t_normalized[ui])
          << "m " << m << " t_" << i;
    }
    EXPECT_NEAR(fit.bound_i1, i1_bound(fit.table).value, 1e-15);
  }
}

// I_1, m = 1, with the bound a_1 ≤ 1 lifted (a_max = 2): Table F.1 has a_1 = 1.046347992 > 1
// (thesis App. F: "for m = 1 we obtained a_1 > 1"), t̃_1 = 1.581186674. The optimum lies on the
// kink e_K(1) = 0, i.e. a_1 = 1/K̃_1(1); along it I_1(t̃) is smooth and its minimum, computed with
// mpmath at 30 digits (docs/verification/kernel-fit.md), is t̃_1 = 1.5814002884, a_1 =
// 1.0463739845, I_1 = 0.59294439427417. F.1 is 1.4e-4 off in t̃_1 (I_1 higher by 8.4e-9: the
// thesis optimizer's tolerance); the fit must match the mpmath optimum.
TEST(KernelFitFits, I1WithoutWeightBoundMatchesHighPrecisionOptimum) {
  const KernelFit fit = fit_kernel(settings_for(KernelFitCost::i1, 1, 2.0));
  // I_1 is quadratic along the kink: a value converged to ~1e-15 pins t̃ to ~3e-8.
  EXPECT_NEAR(fit.table.t_normalized[0], 1.5814002884, 2e-7);
  EXPECT_NEAR(fit.table.a[0], 1.0463739845, 2e-8);
  EXPECT_NEAR(fit.bound_i1, 0.59294439427417, 1e-13);
  const KernelTable published = kernel_table("I1", 1);
  EXPECT_NEAR(fit.bound_i1, i1_bound(published).value, 1e-8);
  EXPECT_LT(fit.bound_i1, i1_bound(published).value);
}

// I_1, m = 1, with the bound of Eq. (3.42): the optimum has a_1 = 1 (the unbounded optimum lies
// beyond it), and t̃_1 minimizes I_1(1, t̃) — found here by golden section on history::i1_bound.
// This is the one m where our constrained optimum (0.60537) exceeds Table F.1 (0.59294, which
// violates the bound), by 2.1 %.
TEST(KernelFitFits, I1BoxConstrainedOneExponential) {
  const KernelFit fit = fit_kernel(settings_for(KernelFitCost::i1, 1));
  EXPECT_EQ(fit.table.a[0], 1.0);
  const auto bound_at = [](double log_t) {
    return i1_bound(KernelTable{"scan", {1.0}, {std::exp(log_t)}}).value;
  };
  const double best_log_t = golden_minimum(bound_at, std::log(0.5), std::log(4.0));
  // I_1 is smooth in t̃ here (e_K(1) = 0.025 ≠ 0), quadratic at the minimum: a 1e-10 tolerance in
  // the value maps to ~1e-5 in ln t̃.
  EXPECT_NEAR(std::log(fit.table.t_normalized[0]), best_log_t, 1e-5);
  EXPECT_NEAR(fit.bound_i1, bound_at(best_log_t), 1e-10);
  EXPECT_NEAR(fit.bound_i1, 0.605368, 1e-6);
  EXPECT_NEAR(fit.bound_i1 / i1_bound(kernel_table("I1", 1)).value, 1.021, 1e-3);
}

// I_1, m = 2 and 3: below Table F.1, and not improvable by an independent local search — Nelder–
// Mead on history::i1_bound (not the optimizer's fast I_1), started at the published F.1 row and
// at our fit; neither finds a lower value than the fit by more than 1e-9 relative.
TEST(KernelFitFits, I1TwoAndThreeExponentialsAreLocalOptima) {
  const std::vector<KernelFit> fits = fit_kernel_sequence(settings_for(KernelFitCost::i1, 3));
  for (int m = 2; m <= 3; ++m) {
    const KernelFit& fit = fits[static_cast<std::size_t>(m - 1)];
    const KernelTable published = kernel_table("I1", m);
    EXPECT_LT(fit.bound_i1, i1_bound(published).value) << "m " << m;
    const auto objective = [m](const Eigen::VectorXd& x) {
      KernelTable k{"nm", {}, {}};
      for (int i = 0; i < m; ++i) {
        k.a.push_back(x(i));
        k.t_normalized.push_back(std::exp(x(m + i)));
      }
      return i1_bound(k).value;
    };
    for (const KernelTable& start : {published, fit.table}) {
      Eigen::VectorXd x(2 * m), step(2 * m), lower(2 * m), upper(2 * m);
      for (int i = 0; i < m; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        x(i) = start.a[ui];
        x(m + i) = std::log(start.t_normalized[ui]);
        step(i) = 0.01;
        step(m + i) = 0.01;
        lower(i) = 0.0;
        upper(i) = 1.0;
        lower(m + i) = -20.0;
        upper(m + i) = 20.0;
      }
      NelderMeadSettings nm;
      nm.max_evaluations = 3000;
      const NelderMeadResult r = minimize_nelder_mead(objective, x, step, lower, upper, nm);
      EXPECT_GE(r.value, fit.bound_i1 * (1.0 - 1e-9)) << "m " << m;
    }
  }
}

// I_2, m = 1: the weight minimizing the quadratic I_2(a) for fixed t̃ (coefficients from three
// evaluations of history::i2_cost), then golden section over ln t̃ — independent of the fitter.
TEST(KernelFitFits, I2OneExponentialMatchesScan) {
  const auto best_for = [](double log_t) {
    const double t = std::exp(log_t);
    const double c0 = i2_cost(KernelTable{"s", {0.0}, {t}});
    const double c1 = i2_cost(KernelTable{"s", {0.5}, {t}});
    const double c2 = i2_cost(KernelTable{"s", {1.0}, {t}});
    // I(a) = c0 + β a + γ a²: from the three values.
    const double gamma = 2.0 * (c2 - 2.0 * c1 + c0);
    const double beta = c2 - c0 - gamma;
    const double a = std::clamp(-beta / (2.0 * gamma), 0.0, 1.0);
    return std::pair{a, i2_cost(KernelTable{"s", {a}, {t}})};
  };
  const double log_t =
      golden_minimum([&](double x) { return best_for(x).second; }, std::log(0.1), std::log(10.0));
  const KernelFit fit = fit_kernel(settings_for(KernelFitCost::i2, 1));
  // The quadratic's coefficients from differences lose ~1e-15/0.25 in γ: a to ~1e-13.
  EXPECT_NEAR(fit.table.a[0], best_for(log_t).first, 1e-6);
  EXPECT_NEAR(std::log(fit.table.t_normalized[0]), log_t, 1e-5);
  EXPECT_NEAR(fit.cost_value, best_for(log_t).second, 1e-12);
  EXPECT_NEAR(fit.cost_value, i2_cost(fit.table), 1e-15);
}

// I_2tH (Eq. 3.46–3.47) with the t̃_i of van Hinsberg et al. (2011): all optimal a_i are inside
// (0, 1); the paper's a_i (from a discretized functional, |Aa − b|/|b| = 4.7e-5 in the exact
// form) differ from the exact optimum by up to 1.9e-3 (measured; asserted 3e-3) and cost more
// (I_2tH 1.080359e-5 against 1.080013e-5).
TEST(KernelFitFits, I2tHWithVanHinsbergTimes) {
  const KernelTable paper = kernel_table("van_hinsberg_2011", 10);
  KernelFitSettings s;
  s.cost = KernelFitCost::i2th;
  s.exponentials = 0;
  s.fixed_times = paper.t_normalized;
  const KernelFit fit = fit_kernel(s);
  ASSERT_EQ(fit.table.size(), 10u);
  EXPECT_EQ(fit.table.t_normalized, paper.t_normalized);
  const QuadraticCost q = i2t_quadratic_form(fit.table.t_normalized);
  for (int i = 0; i < 10; ++i) {
    double gradient = -q.linear[static_cast<std::size_t>(i)];
    for (int j = 0; j < 10; ++j)
      gradient +=
          q.matrix[static_cast<std::size_t>(i * 10 + j)] * fit.table.a[static_cast<std::size_t>(j)];
    EXPECT_GT(fit.table.a[static_cast<std::size_t>(i)], 0.0);
    EXPECT_LT(fit.table.a[static_cast<std::size_t>(i)], 1.0);
    // Interior optimum: ∂I/∂a_i = 0 in the history module's double form (measured max 4e-16;
    // |b| ~ 1): asserted 1e-13.
    EXPECT_NEAR(gradient, 0.0, 1e-13) << "a_" << i;
    EXPECT_NEAR(fit.table.a[static_cast<std::size_t>(i)], paper.a[static_cast<std::size_t>(i)],
                3e-3);
  }
  EXPECT_LE(fit.cost_value, i2t_cost(paper));
  EXPECT_NEAR(fit.cost_value, i2t_cost(fit.table), 1e-15);
}

// A fixed seed gives bit-identical fits; the fixed times of i2th must be positive.
TEST(KernelFitFits, DeterministicAndValidated) {
  const KernelFit first = fit_kernel(settings_for(KernelFitCost::i1, 2));
  const KernelFit second = fit_kernel(settings_for(KernelFitCost::i1, 2));
  EXPECT_EQ(first.table.a, second.table.a);
  EXPECT_EQ(first.table.t_normalized, second.table.t_normalized);
  KernelFitSettings bad;
  bad.cost = KernelFitCost::i2th;
  bad.exponentials = 0;
  bad.fixed_times = {1.0, -2.0};
  EXPECT_THROW(fit_kernel(bad), std::invalid_argument);
  bad.fixed_times.clear();
  EXPECT_THROW(fit_kernel(bad), std::invalid_argument);
  EXPECT_THROW(parse_kernel_fit_cost("i3"), std::invalid_argument);
  EXPECT_EQ(parse_kernel_fit_cost("i2th"), KernelFitCost::i2th);
}

}  // namespace
}  // namespace riley::history

// The costs of `riley kernel-fit` (thesis Eq. 3.41–3.47, App. E) against independent evaluations:
// the history module's closed forms (i2_cost, i2t_cost, i2t_quadratic_form, i1_bound, written
// separately), long-double quadrature, and finite differences for the analytic gradients.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12 + AVX-512 + Eigen false positive

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "history/kernel_error.hpp"
#include "history/kernel_fit/i1_cost.hpp"
#include "history/kernel_fit/tail_quadratic_form.hpp"
#include "history/kernel_table.hpp"
#include "long_double_quadrature.hpp"

namespace riley::history {
namespace {

Eigen::VectorXd vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<KernelTable> published_tables() {
  std::vector<KernelTable> tables;
  for (int m = 1; m <= 10; ++m) {
    tables.push_back(kernel_table("I1", m));
    tables.push_back(kernel_table("I2t", m));
  }
  tables.push_back(kernel_table("van_hinsberg_2011", 10));
  return tables;
}

// A wide table (t̃ up to 1e9, as the m = 20 fits) that stresses cancellation in the forms.
KernelTable wide_table() {
  KernelTable k;
  double t = 0.08;
  for (int i = 0; i < 20; ++i) {
    k.t_normalized.push_back(t);
    k.a.push_back(0.22 + 0.02 * i);
    t *= 2.9;
  }
  return k;
}

// I_2t and I_2 from the long-double forms against history::i2t_cost / i2_cost (double closed
// forms by another author): the double versions round at ~1e-16 of the O(1) terms, so they agree
// to 1e-15 absolute; relative to the costs (≥ 1e-6 for the published tables) that is ≤ 1e-9.
TEST(KernelFitCosts, QuadraticFormsMatchClosedForms) {
  for (const KernelTable& k : published_tables()) {
    const TailQuadraticForm i2t = tail_quadratic_form(SmoothKernelCost::i2t, k.t_normalized);
    const TailQuadraticForm i2 = tail_quadratic_form(SmoothKernelCost::i2, k.t_normalized);
    EXPECT_NEAR(static_cast<double>(quadratic_form_value(i2t, vec(k.a))), i2t_cost(k), 2e-15);
    EXPECT_NEAR(static_cast<double>(quadratic_form_value(i2, vec(k.a))), i2_cost(k), 2e-15);
    // The same A, B, c as the history module's Appendix-E form (E.4, E.7, E.9).
    const QuadraticCost q = i2t_quadratic_form(k.t_normalized);
    const int m = q.size;
    EXPECT_NEAR(static_cast<double>(i2t.constant), q.constant, 1e-16);
    for (int i = 0; i < m; ++i) {
      EXPECT_NEAR(static_cast<double>(i2t.linear(i)), q.linear[i], 1e-14 * std::abs(q.linear[i]));
      for (int j = 0; j < m; ++j) {
        const double reference = q.matrix[static_cast<std::size_t>(i * m + j)];
        EXPECT_NEAR(static_cast<double>(i2t.matrix(i, j)), reference,
                    1e-14 * std::abs(reference) + 1e-300);
      }
    }
  }
}

// I_2 and I_2t of the wide table against long-double quadrature of (e_K')² and τ(e_K')² on
// log-spaced Gauss panels up to 1e4 t̃_max (the remaining Basset-only tail is added exactly).
TEST(KernelFitCosts, QuadraticFormsMatchQuadratureForWideTables) {
  using LD = long double;
  const KernelTable k = wide_table();
  auto slope = [&](LD tau) {
    LD tail = 0.0L;
    for (std::size_t i = 0; i < k.size(); ++i) {
      const LD t = k.t_normalized[i];
      tail += 0.5L * k.a[i] / (t * std::sqrt(t)) * std::exp(0.5L * (1.0L - tau / t));
    }
    return -0.5L / (tau * std::sqrt(tau)) + tail;
  };
  const LD far = 1e4L * k.t_normalized.back();
  const int panels = 200 * static_cast<int>(std::ceil(std::log10(static_cast<double>(far))));
  const LD ratio = std::pow(far, 1.0L / panels);
  LD i2 = 0.0L;
  LD i2t = 0.0L;
  LD left = 1.0L;
  for (int p = 0; p < panels; ++p) {
    const LD right = left * ratio;
    i2 += testing::integrate([&](LD t) { return slope(t) * slope(t); }, left, right, 1, 16);
    i2t += testing::integrate([&](LD t) { return t * slope(t) * slope(t); }, left, right, 1, 16);
    left = right;
  }
  const LD e1 = static_cast<LD>(kernel_error(k, 1.0));
  i2 += e1 * e1 + 1.0L / (8.0L * far * far);
  i2t += e1 * e1 + 1.0L / (4.0L * far);
  const LD form_i2 =
      quadratic_form_value(tail_quadratic_form(SmoothKernelCost::i2, k.t_normalized), vec(k.a));
  const LD form_i2t =
      quadratic_form_value(tail_quadratic_form(SmoothKernelCost::i2t, k.t_normalized), vec(k.a));
  // Long double everywhere: both sides are good to ~1e-17 absolute; the costs are ~1e-3.
  EXPECT_NEAR(static_cast<double>(form_i2), static_cast<double>(i2),
              1e-14 * static_cast<double>(i2));
  EXPECT_NEAR(static_cast<double>(form_i2t), static_cast<double>(i2t),
              1e-14 * static_cast<double>(i2t));
}

// The I_2 cross integral switches to the asymptotic series of erfc at λ = 200 (t̃ = 1/400):
// check both sides against long-double quadrature of ∫_1^∞ ½τ^{−3/2} e^{−λτ} dτ (on [1, 1 + 60/λ],
// the rest is < e^{−60}). The linear coefficient B = 2(k + C) isolates C.
TEST(KernelFitCosts, I2CrossIntegralAcrossTheSeriesSwitch) {
  using LD = long double;
  for (const double lambda : {20.0, 199.0, 201.0, 900.0}) {
    const double t = 0.5 / lambda;
    const TailQuadraticForm form = tail_quadratic_form(SmoothKernelCost::i2, {t});
    const LD k = std::exp(0.5L * (1.0L - 1.0L / t)) / std::sqrt(static_cast<LD>(t));
    const LD q = 0.5L * std::sqrt(std::numbers::e_v<LD>) / (t * std::sqrt(static_cast<LD>(t)));
    const LD integral = testing::integrate(
        [&](LD tau) {
          return 0.5L / (tau * std::sqrt(tau)) * std::exp(-static_cast<LD>(lambda) * tau);
        },
        1.0L, 1.0L + 60.0L / lambda, 60, 20);
    const LD expected = 2.0L * (k + q * integral);
    // mpmath (40 digits) gives B = 3.7027899305074444e-85 at λ = 199, 5.0364232490945780e-86 at
    // λ = 201; the form is within 5e-16 and 5e-18 of them (the direct branch loses ~2λ ulp of erfc
    // to cancellation), this quadrature within ~1.3e-15: tolerance 3e-15.
    EXPECT_NEAR(static_cast<double>(form.linear(0) / expected), 1.0, 3e-15) << "λ = " << lambda;
  }
}

// Analytic gradients of I_2t and I_2 (a and ln t̃) against central differences. Step 1e-6:
// truncation ~1e-12·|I'''| ≈ 1e-12 of the largest gradient; rounding of the long-double values
// (~1e-19 of the O(1) terms) / 1e-6 ≈ 1e-13 absolute, which matters at the I_2t optimum of F.2
// (gradients ~1e-11): tolerance 1e-7 · max|∇I| + 5e-13.
TEST(KernelFitCosts, SmoothGradientsMatchFiniteDifferences) {
  for (const SmoothKernelCost cost : {SmoothKernelCost::i2t, SmoothKernelCost::i2}) {
    for (const KernelTable& k : {kernel_table("I1", 4), kernel_table("I2t", 10), wide_table()}) {
      const Eigen::VectorXd a = vec(k.a);
      const TailQuadraticForm form = tail_quadratic_form(cost, k.t_normalized);
      const SmoothCostGradient g = smooth_cost_gradient(form, a);
      EXPECT_NEAR(g.value, static_cast<double>(quadratic_form_value(form, a)), 1e-18);
      const double h = 1e-6;
      double scale = 0.0;
      for (Eigen::Index i = 0; i < a.size(); ++i)
        scale = std::max({scale, std::abs(g.weights(i)), std::abs(g.log_times(i))});
      for (Eigen::Index i = 0; i < a.size(); ++i) {
        Eigen::VectorXd ap = a, am = a;
        ap(i) += h;
        am(i) -= h;
        const long double da =
            (quadratic_form_value(form, ap) - quadratic_form_value(form, am)) / (2 * h);
        EXPECT_NEAR(g.weights(i), static_cast<double>(da), 1e-7 * scale + 5e-13) << "a_" << i;
        std::vector<double> tp = k.t_normalized, tm = k.t_normalized;
        tp[static_cast<std::size_t>(i)] *= std::exp(h);
        tm[static_cast<std::size_t>(i)] *= std::exp(-h);
        const long double ds = (quadratic_form_value(tail_quadratic_form(cost, tp, false), a) -
                                quadratic_form_value(tail_quadratic_form(cost, tm, false), a)) /
                               (2 * h);
        EXPECT_NEAR(g.log_times(i), static_cast<double>(ds), 1e-7 * scale + 5e-13) << "ln t_" << i;
      }
    }
  }
}

// The optimizer's fast I_1 (64 scan points per decade, Newton-refined zeros) against
// history::i1_bound (1000 per decade, bisection; itself checked against long-double quadrature):
// both sum |e_K| differences at the same extrema, so they agree to rounding.
TEST(KernelFitCosts, FastI1MatchesTheBound) {
  std::vector<KernelTable> tables = published_tables();
  tables.push_back(wide_table());
  for (const KernelTable& k : tables) {
    const double bound = i1_bound(k).value;
    EXPECT_NEAR(i1_cost(vec(k.a), vec(k.t_normalized)), bound, 1e-12 * bound)
        << k.name << " m " << k.size();
    const I1CostGradient g = i1_cost_gradient(vec(k.a), vec(k.t_normalized));
    EXPECT_NEAR(g.value, bound, 1e-12 * bound);
    EXPECT_EQ(static_cast<std::size_t>(g.extrema), i1_bound(k).extrema.size());
  }
}

// The envelope-theorem gradient of I_1 against central differences of the exact I_1, at points
// where I_1 is differentiable (e_K(1) clearly ≠ 0: the weights scaled by 0.97 and 1.03).
TEST(KernelFitCosts, I1GradientMatchesFiniteDifferences) {
  for (const double scale_a : {0.97, 1.03}) {
    for (const KernelTable& reference :
         {kernel_table("I1", 3), kernel_table("I2t", 8), wide_table()}) {
      KernelTable scaled = reference;
      for (double& w : scaled.a) w *= scale_a;
      // Away from the kink by far more than the difference step below.
      ASSERT_GT(std::abs(kernel_error(scaled, 1.0)), 1e-3);
      const Eigen::VectorXd a = vec(scaled.a);
      const Eigen::VectorXd t = vec(scaled.t_normalized);
      const I1CostGradient g = i1_cost_gradient(a, t);
      // h = 1e-6: I_1 is piecewise smooth with curvature O(1), so the central difference is good
      // to ~1e-12; its rounding is ~1e-16·I_1/h ≈ 1e-10·I_1.
      const double h = 1e-6;
      for (Eigen::Index i = 0; i < a.size(); ++i) {
        Eigen::VectorXd ap = a, am = a, tp = t, tm = t;
        ap(i) += h;
        am(i) -= h;
        tp(i) *= std::exp(h);
        tm(i) *= std::exp(-h);
        const double da = (i1_cost(ap, t) - i1_cost(am, t)) / (2 * h);
        const double ds = (i1_cost(a, tp) - i1_cost(a, tm)) / (2 * h);
        EXPECT_NEAR(g.weights(i), da, 1e-6 * (1.0 + std::abs(da))) << "a_" << i;
        EXPECT_NEAR(g.log_times(i), ds, 1e-6 * (1.0 + std::abs(ds))) << "ln t_" << i;
      }
    }
  }
}

// With the window term omitted the cost is the total variation alone: I_1 − |e_K(1)|.
TEST(KernelFitCosts, WindowTermCanBeOmitted) {
  const KernelTable k = kernel_table("I1", 5);
  I1CostSettings settings;
  settings.window_term = WindowTerm::omitted;
  const I1Bound bound = i1_bound(k);
  EXPECT_NEAR(i1_cost(vec(k.a), vec(k.t_normalized), settings), bound.variation,
              1e-12 * bound.value);
  settings.window_term = WindowTerm::included;
  settings.window_smoothing = 1e-3;
  // √(e² + ε²) − |e| ∈ (0, ε].
  const double smoothed = i1_cost(vec(k.a), vec(k.t_normalized), settings);
  EXPECT_GT(smoothed, bound.value);
  EXPECT_LE(smoothed, bound.value + 1e-3);
}

}  // namespace
}  // namespace riley::history

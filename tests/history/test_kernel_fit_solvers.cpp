// The small optimizers of `riley kernel-fit` on problems with known solutions: the box QP
// against exhaustive enumeration of active sets, projected L-BFGS and Nelder–Mead on Rosenbrock
// and kinked functions with and without active bounds, and the starting-point rules (3.48).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12 + AVX-512 + Eigen false positive

#include <gtest/gtest.h>

#include <cmath>

#include "history/kernel_fit/bounded_quasi_newton.hpp"
#include "history/kernel_fit/box_qp.hpp"
#include "history/kernel_fit/fit_starts.hpp"
#include "history/kernel_fit/nelder_mead.hpp"
#include "history/kernel_table.hpp"

namespace riley::history {
namespace {

// The minimizer of a strictly convex box QP by brute force: for each of the 3^n assignments
// (free / at lower / at upper) solve the free block and keep the feasible point with the lowest
// value. Independent of the active-set logic.
Eigen::VectorXd enumerate_box_qp(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                 const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  const int n = static_cast<int>(b.size());
  int patterns = 1;
  for (int i = 0; i < n; ++i) patterns *= 3;
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x;
  for (int p = 0; p < patterns; ++p) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<int> free;
    int code = p;
    for (int i = 0; i < n; ++i, code /= 3) {
      if (code % 3 == 0)
        free.push_back(i);
      else
        x(i) = code % 3 == 1 ? lo(i) : hi(i);
    }
    if (!free.empty()) {
      const int f = static_cast<int>(free.size());
      Eigen::MatrixXd block(f, f);
      Eigen::VectorXd rhs(f);
      for (int r = 0; r < f; ++r) {
        rhs(r) = b(free[r]);
        for (int i = 0; i < n; ++i) {
          if (std::find(free.begin(), free.end(), i) == free.end()) rhs(r) -= A(free[r], i) * x(i);
        }
        for (int c = 0; c < f; ++c) block(r, c) = A(free[r], free[c]);
      }
      const Eigen::VectorXd y = block.llt().solve(rhs);
      for (int r = 0; r < f; ++r) x(free[r]) = y(r);
    }
    if ((x.array() < lo.array() - 1e-12).any() || (x.array() > hi.array() + 1e-12).any()) continue;
    const double value = 0.5 * x.dot(A * x) - b.dot(x);
    if (value < best) {
      best = value;
      best_x = x;
    }
  }
  return best_x;
}

TEST(KernelFitSolvers, BoxQpMatchesEnumeration) {
  FitRandom random(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial % 6;
    Eigen::MatrixXd g(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) g(i, j) = random.normal();
    const Eigen::MatrixXd A = g * g.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd b(n), lo(n), hi(n);
    for (int i = 0; i < n; ++i) {
      b(i) = 3.0 * random.normal();
      lo(i) = -random.uniform();
      hi(i) = random.uniform();
    }
    const BoxQpResult qp = solve_box_qp(A, b, lo, hi);
    const Eigen::VectorXd expected = enumerate_box_qp(A, b, lo, hi);
    EXPECT_TRUE(qp.converged);
    // cond(A) ≤ ~1e3 here: the two solutions agree to ~1e-13.
    EXPECT_LT((qp.x - expected).lpNorm<Eigen::Infinity>(), 1e-10) << "trial " << trial;
    EXPECT_LT(box_qp_kkt_violation(A, b, lo, hi, qp.x), 1e-12);
    // A warm start from any feasible point reaches the same minimizer.
    const BoxQpResult warm = solve_box_qp(A, b, lo, hi, hi);
    EXPECT_LT((warm.x - expected).lpNorm<Eigen::Infinity>(), 1e-10);
  }
}

// The I_2tH problem of van Hinsberg et al. (2011): their t̃_i, the QP of Eq. (3.47). Every a_i
// lies inside (0, 1), so the box QP solution is the unconstrained A⁻¹b.
TEST(KernelFitSolvers, BoxQpInteriorSolutionIsTheLinearSolve) {
  const Eigen::MatrixXd A = (Eigen::MatrixXd(3, 3) << 4, 1, 0, 1, 3, 1, 0, 1, 2).finished();
  const Eigen::VectorXd b = (Eigen::VectorXd(3) << 1, 1, 1).finished();
  const BoxQpResult qp = solve_box_qp(A, b, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3));
  EXPECT_LT((qp.x - A.ldlt().solve(b)).norm(), 1e-15);
}

double rosenbrock(const Eigen::VectorXd& x, Eigen::VectorXd& g) {
  const double a = 1.0 - x(0);
  const double b = x(1) - x(0) * x(0);
  g(0) = -2.0 * a - 400.0 * x(0) * b;
  g(1) = 200.0 * b;
  return a * a + 100.0 * b * b;
}

TEST(KernelFitSolvers, QuasiNewtonRosenbrock) {
  const Eigen::VectorXd start = (Eigen::VectorXd(2) << -1.2, 1.0).finished();
  const Eigen::VectorXd inf = Eigen::VectorXd::Constant(2, std::numeric_limits<double>::infinity());
  QuasiNewtonSettings settings;
  settings.gradient_tolerance = 0.0;  // run until no descent step remains
  settings.value_tolerance = 0.0;
  const QuasiNewtonResult free =
      minimize_bounded_quasi_newton(rosenbrock, start, -inf, inf, settings);
  // Unconstrained minimum (1, 1); L-BFGS reaches it to ~√ε in the narrow valley.
  EXPECT_NEAR(free.x(0), 1.0, 1e-7);
  EXPECT_NEAR(free.x(1), 1.0, 1e-7);
  // With x ≤ 0.5 the minimum is on the bound: x = 0.5, y = x² = 0.25 (∂f/∂y = 0), ∂f/∂x < 0.
  const Eigen::VectorXd upper = (Eigen::VectorXd(2) << 0.5, 10.0).finished();
  const QuasiNewtonResult bounded =
      minimize_bounded_quasi_newton(rosenbrock, start, -inf, upper, settings);
  EXPECT_EQ(bounded.x(0), 0.5);
  EXPECT_NEAR(bounded.x(1), 0.25, 1e-8);
  EXPECT_NEAR(bounded.value, 0.25, 1e-14);
}

// A strictly convex quadratic in 10 variables with half of them at bounds: L-BFGS must agree with
// the box QP.
TEST(KernelFitSolvers, QuasiNewtonMatchesBoxQp) {
  FitRandom random(3);
  const int n = 10;
  Eigen::MatrixXd g(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g(i, j) = random.normal();
  const Eigen::MatrixXd A = g * g.transpose() + Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b(i) = 4.0 * random.normal();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Ones(n);
  const BoxQpResult qp = solve_box_qp(A, b, lo, hi);
  QuasiNewtonSettings settings;
  settings.gradient_tolerance = 0.0;
  settings.value_tolerance = 0.0;
  const QuasiNewtonResult r = minimize_bounded_quasi_newton(
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
        grad = A * x - b;
        return 0.5 * x.dot(A * x) - b.dot(x);
      },
      Eigen::VectorXd::Constant(n, 0.5), lo, hi, settings);
  EXPECT_LT((r.x - qp.x).lpNorm<Eigen::Infinity>(), 1e-7);
  EXPECT_NEAR(r.value, qp.value, 1e-12 * std::abs(qp.value));
}

// Nelder–Mead on a kinked function, 2|x − 1| + |y + 2| + (x − y)²/10: minimum where the
// subgradient contains 0 — at (1, −2)? ∂/∂x of the smooth part there is 0.6 < 2 and ∂/∂y is
// −0.6 with |−0.6| < 1, so yes: f = 0.9 at (1, −2).
TEST(KernelFitSolvers, NelderMeadToleratesKinks) {
  const auto f = [](const Eigen::VectorXd& x) {
    return 2.0 * std::abs(x(0) - 1.0) + std::abs(x(1) + 2.0) + (x(0) - x(1)) * (x(0) - x(1)) / 10.0;
  };
  const Eigen::VectorXd inf = Eigen::VectorXd::Constant(2, std::numeric_limits<double>::infinity());
  const NelderMeadResult r = minimize_nelder_mead(f, Eigen::VectorXd::Zero(2),
                                                  Eigen::VectorXd::Constant(2, 0.5), -inf, inf);
  EXPECT_NEAR(r.x(0), 1.0, 1e-9);
  EXPECT_NEAR(r.x(1), -2.0, 1e-9);
  EXPECT_NEAR(r.value, 0.9, 1e-12);
  // Bounded: y ≥ −1 makes the bound active; then x minimizes 2|x − 1| + (x + 1)²/10 → x = 1.
  const Eigen::VectorXd lower = (Eigen::VectorXd(2) << -10.0, -1.0).finished();
  const NelderMeadResult b = minimize_nelder_mead(f, Eigen::VectorXd::Zero(2),
                                                  Eigen::VectorXd::Constant(2, 0.5), lower, inf);
  EXPECT_NEAR(b.x(0), 1.0, 1e-9);
  EXPECT_NEAR(b.x(1), -1.0, 1e-9);
  EXPECT_NEAR(b.value, 1.0 + 0.4, 1e-12);
}

// Eq. (3.48) on the t̃ of Table F.1, m = 2: seeds t̃_1, (t̃_1 + t̃_2)/2, 10 t̃_2.
TEST(KernelFitStarts, SeedingHeuristic) {
  const KernelTable k = kernel_table("I1", 2);
  const std::vector<double> seeds = seeding_heuristic(k.t_normalized);
  ASSERT_EQ(seeds.size(), 3u);
  EXPECT_EQ(seeds[0], 0.717656182);
  EXPECT_EQ(seeds[1], 0.5 * (0.717656182 + 8.925153279));
  EXPECT_EQ(seeds[2], 10.0 * 8.925153279);
  EXPECT_EQ(seeding_heuristic({2.0}), (std::vector<double>{2.0, 20.0}));
  EXPECT_EQ(insert_time({1.0, 4.0}, 0), (std::vector<double>{0.25, 1.0, 4.0}));
  EXPECT_EQ(insert_time({1.0, 4.0}, 1), (std::vector<double>{1.0, 2.0, 4.0}));
  EXPECT_EQ(insert_time({1.0, 4.0}, 2), (std::vector<double>{1.0, 4.0, 32.0}));
}

// Random starts are reproducible from the seed, sorted, positive.
TEST(KernelFitStarts, RandomStartsAreReproducible) {
  FitRandom first(11), second(11);
  const std::vector<double> incumbent{0.2, 1.0, 5.0, 40.0};
  for (int index = 0; index < 8; ++index) {
    const std::vector<double> a = random_start(incumbent, index, first);
    EXPECT_EQ(a, random_start(incumbent, index, second));
    EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
    EXPECT_GT(a.front(), 0.0);
  }
  // Uniform deviates: mean 1/2 and variance 1/12 over 10^5 draws (standard errors 9e-4, 3e-4).
  FitRandom random(5);
  double sum = 0.0, squares = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = random.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    squares += u * u;
  }
  EXPECT_NEAR(sum / 1e5, 0.5, 5e-3);
  EXPECT_NEAR(squares / 1e5 - 0.25, 1.0 / 12.0, 2e-3);
}

}  // namespace
}  // namespace riley::history

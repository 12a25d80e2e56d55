// Verification of the Maxey–Riley integrator against the closed-form spiral of Candelier,
// Angilella & Souhar (2004): a heavy particle released with the fluid velocity in a fluid in
// solid-body rotation (thesis §3.6.2, Eq. 3.71, Figs. 3.16–3.17; parameters of Daitche 2013).
// E(t) = (r − r_num)/r with r the distance from the axis.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flows/solid_body_rotation.hpp"
#include "mre_test_support.hpp"
#include "reference/candelier_vortex.hpp"

namespace {

using namespace riley;
using testing_support::run_single;

struct CandelierRun {
  double error;  // E(100)
  double radius;
};

particles::MreModel candelier_model(history::Method method) {
  return testing_support::candelier_model(method, history::kernel_table("I1", 10));
}

CandelierRun run_candelier(history::Method method, double dt, double end = 100.0) {
  const flows::SolidBodyRotation flow(testing_support::candelier_rotation());
  const auto samples =
      run_single(flow, candelier_model(method), testing_support::candelier_release(), dt, end);
  const Vec3 x = samples.back().position;
  const reference::CandelierSolution exact(reference::CandelierParameters{},
                                           method == history::Method::none
                                               ? reference::BassetHistory::neglected
                                               : reference::BassetHistory::included);
  const double r = exact.distance_from_axis(end);
  const double error = (r - std::hypot(x.x(), x.y())) / r;
  std::printf("measured Candelier dt = %g: E(%g) = %.3e\n", dt, end, error);
  return {error, r};
}

}  // namespace

// Issue tolerance: full history, order 2, Δt = 0.005: |E(100)| ≤ 2e-3.
TEST(MreCandelier, FullHistorySecondOrder) {
  const CandelierRun run = run_candelier(history::Method::full, 0.005);
  RecordProperty("E100", std::to_string(run.error));
  EXPECT_LE(std::abs(run.error), 2e-3) << "E(100) = " << run.error;
}

// Issue tolerance: window_tail, m = 10 (Table F.1), t_w = 0.1 s, Δt = 0.005: |E(100)| ≤ 1e-2.
TEST(MreCandelier, WindowTailTenExponentials) {
  const CandelierRun run = run_candelier(history::Method::window_tail, 0.005);
  RecordProperty("E100", std::to_string(run.error));
  EXPECT_LE(std::abs(run.error), 1e-2) << "E(100) = " << run.error;
}

// Without history, against the closed form without history: same tolerance.
TEST(MreCandelier, WithoutHistory) {
  const CandelierRun run = run_candelier(history::Method::none, 0.005);
  EXPECT_LE(std::abs(run.error), 2e-3) << "E(100) = " << run.error;
}

// The scheme is second order: halving Δt divides the error by ≈ 4 (no history: an ODE, AB2).
TEST(MreCandelier, SecondOrderWithoutHistory) {
  const double coarse = run_candelier(history::Method::none, 0.02).error;
  const double fine = run_candelier(history::Method::none, 0.01).error;
  const double order = testing_support::observed_order(coarse, fine);
  EXPECT_NEAR(order, 2.0, 0.2) << "E(0.02) = " << coarse << ", E(0.01) = " << fine;
}

// With the full history the quadrature is O(h^2.5) (order-2 Daitche weights) and AB2 O(h²): the
// observed order of E(100) must be at least ≈ 2.
TEST(MreCandelier, ConvergesWithFullHistory) {
  const double coarse = run_candelier(history::Method::full, 0.02).error;
  const double fine = run_candelier(history::Method::full, 0.01).error;
  const double order = testing_support::observed_order(coarse, fine);
  EXPECT_GE(order, 1.8) << "E(0.02) = " << coarse << ", E(0.01) = " << fine;
}

// The history force matters: without it the particle ends far from the history solution
// (thesis §3.6.2: relative difference > 14 at t = 100 s).
TEST(MreCandelier, HistoryChangesTheSpiral) {
  const CandelierRun no_history = run_candelier(history::Method::none, 0.005);
  const reference::CandelierSolution with(reference::CandelierParameters{},
                                          reference::BassetHistory::included);
  const double r = with.distance_from_axis(100.0);
  const double r_no = r * (1.0 - no_history.error) * no_history.radius / r;
  EXPECT_GT((r_no - r) / r, 14.0) << "r(100) = " << r << ", no history " << r_no;
}

// The shipped kernel-fit tables in the Maxey–Riley engine (`riley kernel-fit`, thesis §3.3.2):
// the Candelier, Angilella & Souhar (2004) spiral (thesis §3.6.2, parameters of Daitche 2013)
// with the window-tail method, m = 10 against m = 15 exponentials of the riley_I1 set.
//
// Two errors at t = 20 s (4000 steps of Δt = 0.005; the tail then spans τ̃ = 1 … 200 of the
// window, and the full-history reference stays cheap): E = (r − r_num)/r against the closed form
// (history from t = 0), and the tail error D = |x_tail − x_full|/r against the full-history run
// with the same Δt, window and order — the same discretization except for the tail kernel, so D
// isolates the kernel approximation that I_1 bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "flows/solid_body_rotation.hpp"
#include "history/kernel_error.hpp"
#include "mre_test_support.hpp"
#include "reference/candelier_vortex.hpp"

namespace {

using namespace riley;
using testing_support::run_single;

struct SpiralEnd {
  Vec3 position;
  double exact_radius;
};

constexpr double kEnd = 20.0;

SpiralEnd run_spiral(history::Method method, const history::KernelTable& kernel) {
  const flows::SolidBodyRotation flow(testing_support::candelier_rotation());
  const auto samples = run_single(flow, testing_support::candelier_model(method, kernel),
                                  testing_support::candelier_release(), 0.005, kEnd);
  const reference::CandelierSolution exact(reference::CandelierParameters{},
                                           reference::BassetHistory::included);
  return {samples.back().position, exact.distance_from_axis(kEnd)};
}

std::string scientific(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", x);
  return text;
}

double closed_form_error(const SpiralEnd& end) {
  return (end.exact_radius - std::hypot(end.position.x(), end.position.y())) / end.exact_radius;
}

}  // namespace

// Issue criterion: the Candelier error with m = 15 is no worse than with m = 10. Measured (Δt =
// 0.005, t_w = 0.1, t = 20 s): see docs/verification/kernel-fit.md for E and D with each table.
TEST(CandelierKernelTables, FifteenExponentialsNoWorseThanTen) {
  const SpiralEnd full = run_spiral(history::Method::full, history::KernelTable{});
  const history::KernelTable ten = history::kernel_table("riley_I1", 10);
  const history::KernelTable fifteen = history::kernel_table("riley_I1", 15);
  const SpiralEnd with_ten = run_spiral(history::Method::window_tail, ten);
  const SpiralEnd with_fifteen = run_spiral(history::Method::window_tail, fifteen);
  const double e10 = closed_form_error(with_ten);
  const double e15 = closed_form_error(with_fifteen);
  const double d10 = (with_ten.position - full.position).norm() / full.exact_radius;
  const double d15 = (with_fifteen.position - full.position).norm() / full.exact_radius;
  // For the record (docs/verification/kernel-fit.md): the full-history run against the closed
  // form, and the thesis's Table F.1 with m = 10 in the same run.
  const SpiralEnd with_f1 =
      run_spiral(history::Method::window_tail, history::kernel_table("I1", 10));
  RecordProperty("E_full", scientific(closed_form_error(full)));
  RecordProperty("E_F1_m10", scientific(closed_form_error(with_f1)));
  RecordProperty("D_F1_m10",
                 scientific((with_f1.position - full.position).norm() / full.exact_radius));
  RecordProperty("E_m10", scientific(e10));
  RecordProperty("E_m15", scientific(e15));
  RecordProperty("D_m10", scientific(d10));
  RecordProperty("D_m15", scientific(d15));
  EXPECT_LE(std::abs(e15), std::abs(e10)) << "E(20): m = 10 " << e10 << ", m = 15 " << e15;
  EXPECT_LE(d15, d10) << "tail error: m = 10 " << d10 << ", m = 15 " << d15;
  // The tail error is bounded by the kernel error: the history force error is at most
  // C_B ‖f‖ I_1/√t_w (thesis Eq. 3.23), so D should shrink roughly like I_1 (ratio of the bounds
  // 7.8e-4/4.8e-3 = 0.16). Asserted loosely: at least a factor 2.
  EXPECT_LT(d15, 0.5 * d10) << "tail error: m = 10 " << d10 << ", m = 15 " << d15;
}

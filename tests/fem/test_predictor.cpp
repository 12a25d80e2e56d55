// The first Picard iterate of a time step (FluidSettings::predictor): u^n (previous) or the
// constant-acceleration prediction u^n + Δt u̇^n, from the Bossak update (4.57) with
// u̇^{n+1} = u̇^n. On a flow smooth in time the prediction is O(Δt²) from u^{n+1} instead of
// O(Δt), so the Picard iterations start closer and stop earlier; the converged step does not
// depend on where they start.
//
// Case: the forced Ethier–Steinman flow u = U(x) cos(2πt), ν = 0.1 (convective enough that Picard
// needs several iterations), on the 4³ cube, Δt = 0.025 for 10 steps, started with the exact
// initial acceleration (so the predictor is active from the first step), Picard tolerance 1e-9.
// Asserted:
//  - the two runs end at the same solution: velocity difference ≤ 1e-7 of the velocity (both
//    are converged to 1e-9 per step; measured 1.9e-10 ‖u‖), and the predictor needs no more
//    Picard iterations (measured 73 against 80: here the stop ‖R_i‖ ≤ tol ‖R_0‖, relative to the
//    smaller first residual, takes back most of the closer start; on the periodic Schäfer–Turek
//    2D-2 with tolerance 1e-4 it saves 30 %, docs/benchmarks/fluid.md);
//  - the first iterate is one order in Δt closer (next test), which a predictor with a wrong sign
//    or factor is not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ethier_steinman.hpp"
#include "transient_run.hpp"

namespace fem = riley::fem;

namespace {

fem::testing::TransientRun run(fem::Predictor predictor, double dt, int steps) {
  const auto exact = fem::testing::ethier_steinman(0.1, "cos(2*pi*t)", "-2*pi*sin(2*pi*t)");
  fem::FluidSettings settings;
  settings.picard_tolerance = 1e-9;
  settings.max_picard_iterations = 30;
  settings.petsc_options = fem::testing::kIluGmres;
  settings.predictor = predictor;
  return fem::testing::run_exact_flow(fem::testing::ethier_steinman_cube(4), exact, settings, dt,
                                      steps,
                                      /*exact_acceleration=*/true);
}

}  // namespace

TEST(Predictor, SameSolutionFromACloserStart) {
  const fem::testing::TransientRun previous = run(fem::Predictor::previous, 0.025, 10);
  const fem::testing::TransientRun predicted =
      run(fem::Predictor::constant_acceleration, 0.025, 10);
  const auto mesh = fem::testing::ethier_steinman_cube(4);
  fem::testing::TransientRun zero;
  zero.unknowns.assign(previous.unknowns.size(), 0.0);
  const double difference = fem::testing::velocity_difference(mesh, previous, predicted);
  const double size = fem::testing::velocity_difference(mesh, previous, zero);
  std::printf(
      "Picard iterations: previous %d, constant acceleration %d; velocity difference "
      "%.3e of %.3e\n",
      previous.picard_iterations, predicted.picard_iterations, difference, size);
  EXPECT_LE(difference, 1e-7 * size);
  EXPECT_LE(predicted.picard_iterations, previous.picard_iterations);
}

// The residual of the first iterate, R(u^{n+1,0}) ≈ J (u^{n+1,0} − u^{n+1}), J ~ M/Δt: with u^n
// the start is O(Δt) away and ‖R_0‖ = O(1); with the prediction it is O(Δt²) away and
// ‖R_0‖ = O(Δt). ‖R_0‖ of the step ending at t = 0.25 with Δt = 0.025/2^k, k = 0…3; the order
// between the two smallest steps is asserted: 0 ± 0.15 without the predictor (measured −0.20,
// −0.05, −0.00) and 1 ± 0.2 with it (measured 1.67, 1.17, 1.11).
TEST(Predictor, FirstResidualIsOneOrderSmallerInTimeStep) {
  for (const auto predictor : {fem::Predictor::previous, fem::Predictor::constant_acceleration}) {
    double r[4];
    for (int k = 0; k < 4; ++k)
      r[k] = run(predictor, 0.025 / (1 << k), 10 << k).last_first_residual;
    const double order = std::log2(r[2] / r[3]);
    const bool predicted = predictor == fem::Predictor::constant_acceleration;
    std::printf("%s: first residuals %.3e %.3e %.3e %.3e, orders %.2f %.2f %.2f\n",
                predicted ? "constant acceleration" : "previous", r[0], r[1], r[2], r[3],
                std::log2(r[0] / r[1]), std::log2(r[1] / r[2]), order);
    EXPECT_NEAR(order, predicted ? 1.0 : 0.0, predicted ? 0.2 : 0.15);
  }
}

// Ethier–Steinman flow (ethier_steinman.hpp) on the cube [−1, 1]³, velocity Dirichlet data on
// the whole boundary, pressure up to a constant:
//  - space: three meshes (4, 8, 12 cells per side, 6 tetrahedra per cell), ν = 0.1, to
//    t = 0.1 with Δt = 0.01: by then the pressure transient of the (not discretely
//    divergence-free) initial interpolant has decayed, and the time error is negligible
//    (measured on 8³: halving Δt changes the velocity and pressure errors by < 0.2 %); observed
//    L² orders between the two finer meshes ≥ 1.8 (velocity) and ≥ 1.2 (pressure).
//  - time: one mesh, Δt, Δt/2, Δt/4 to the same time; the differences of successive solutions
//    give the observed order of the Bossak scheme, which must be ≈ 2 (1.8–2.2), started with the
//    exact initial acceleration, and with the backward-Euler first step (no initial acceleration).
//    The free decay at ν = 1 shows a time error of order 3 (measured 3.0; its Δt² term is
//    negligible there), so the order test uses the forced variant u = U(x) cos(ωt)
//    (ethier_steinman.hpp), ν = 1, ω = 2π, over a quarter period: measured orders 1.96 (exact
//    start) and 1.98 (backward-Euler start). With ν = 0.01 on this 4³ mesh Δt ≪ τ₁ and the
//    quasi-static subscales reduce the order (0.8; 1.7–2.0 on 8³), see
//    docs/verification/fluid.md.
#include <gtest/gtest.h>

#include <cmath>

#include "ethier_steinman.hpp"
#include "transient_run.hpp"

namespace fem = riley::fem;

namespace {

fem::FluidSettings method() {
  fem::FluidSettings settings;
  settings.picard_tolerance = 1e-9;
  settings.max_picard_iterations = 30;
  settings.petsc_options = fem::testing::kIluGmres;
  return settings;
}

fem::testing::TransientRun run(const riley::mesh::Mesh& mesh,
                               const fem::testing::SeparableFlow& exact, double dt, int steps,
                               bool exact_acceleration) {
  return fem::testing::run_exact_flow(mesh, exact, method(), dt, steps, exact_acceleration);
}

}  // namespace

TEST(EthierSteinman, SpatialOrdersOnThreeMeshes) {
  // ν = 0.1: convection matters (|u| ~ 2, Re_h = |u| h / ν up to 10 on the coarsest mesh).
  const double nu = 0.1, dt = 0.01;
  const int steps = 10;
  double velocity[3], pressure[3];
  const int cells[3] = {4, 8, 12};
  for (int k = 0; k < 3; ++k) {
    const fem::testing::TransientRun r = run(fem::testing::ethier_steinman_cube(cells[k]),
                                             fem::testing::ethier_steinman(nu), dt, steps, true);
    velocity[k] = r.errors.velocity / r.errors.velocity_norm;
    pressure[k] = r.errors.pressure / r.errors.pressure_norm;
  }
  auto order = [&](const double* e, int k) {
    return std::log(e[k] / e[k + 1]) / std::log(double(cells[k + 1]) / cells[k]);
  };
  std::printf(
      "Ethier-Steinman space: relative L2 errors u %.3e %.3e %.3e, p %.3e %.3e %.3e; "
      "orders u %.2f %.2f, p %.2f %.2f\n",
      velocity[0], velocity[1], velocity[2], pressure[0], pressure[1], pressure[2],
      order(velocity, 0), order(velocity, 1), order(pressure, 0), order(pressure, 1));
  EXPECT_GE(order(velocity, 1), 1.8);
  EXPECT_GE(order(pressure, 1), 1.2);
}

TEST(EthierSteinman, BossakIsSecondOrderInTime) {
  const auto exact = fem::testing::ethier_steinman(1.0, "cos(2*pi*t)", "-2*pi*sin(2*pi*t)");
  const auto mesh = fem::testing::ethier_steinman_cube(4);
  for (const bool exact_acceleration : {true, false}) {
    const double order = fem::testing::observed_time_order("Ethier-Steinman time", mesh, exact,
                                                           method(), 0.025, 10, exact_acceleration);
    EXPECT_NEAR(order, 2.0, 0.2);
  }
}

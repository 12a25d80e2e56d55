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
#include "fem/error_norms.hpp"
#include "fem/fluid_solver.hpp"
#include "fluid_test_support.hpp"

namespace fem = riley::fem;

namespace {

riley::mesh::Mesh cube(int cells) {
  riley::mesh::BoxSpec spec;
  spec.cells = {cells, cells, cells};
  spec.lower = {-1.0, -1.0, -1.0};
  spec.upper = {1.0, 1.0, 1.0};
  spec.split = riley::mesh::BoxSplit::kuhn_six;
  return riley::mesh::make_box_mesh(spec);
}

struct RunResult {
  std::vector<double> unknowns;
  fem::SolutionErrors errors;
};

RunResult run(const riley::mesh::Mesh& mesh, const fem::testing::EthierSteinman& exact, double dt,
              int steps, bool exact_acceleration) {
  const double nu = exact.nu;
  fem::FluidSettings settings = fem::testing::newtonian(nu);
  settings.body_force = exact.body_force();
  settings.picard_tolerance = 1e-9;
  settings.max_picard_iterations = 30;
  settings.petsc_options =
      "-ksp_type gmres -ksp_gmres_restart 100 -ksp_rtol 1e-10 -pc_type ilu "
      "-pc_factor_mat_ordering_type rcm";
  const auto u = exact.velocity();
  fem::FluidSolver solver(mesh, settings,
                          fem::testing::on_all_box_faces(3, fem::BoundaryType::velocity, u));
  solver.set_initial_velocity(u);
  solver.set_initial_pressure(exact.pressure());
  if (exact_acceleration) solver.set_initial_acceleration(exact.acceleration());
  for (int k = 0; k < steps; ++k) {
    const auto report = solver.advance(dt);
    EXPECT_TRUE(report.converged);
  }
  RunResult r;
  r.unknowns.assign(solver.unknowns().begin(), solver.unknowns().end());
  r.errors = fem::solution_errors(solver, u, exact.pressure(), solver.time(), true);
  return r;
}

// L² norm (lumped) of the velocity difference of two runs on one mesh.
double velocity_difference(const riley::mesh::Mesh& mesh, const RunResult& a, const RunResult& b) {
  const auto volumes = riley::mesh::nodal_volumes(mesh);
  double sum = 0.0;
  for (riley::mesh::Index node = 0; node < mesh.node_count(); ++node) {
    for (int i = 0; i < 3; ++i) {
      const double d = a.unknowns[4 * node + i] - b.unknowns[4 * node + i];
      sum += volumes[node] / 4.0 * d * d;
    }
  }
  return std::sqrt(sum);
}

}  // namespace

TEST(EthierSteinman, SpatialOrdersOnThreeMeshes) {
  // ν = 0.1: convection matters (|u| ~ 2, Re_h = |u| h / ν up to 10 on the coarsest mesh).
  const double nu = 0.1, dt = 0.01;
  const int steps = 10;
  double velocity[3], pressure[3];
  const int cells[3] = {4, 8, 12};
  for (int k = 0; k < 3; ++k) {
    const RunResult r =
        run(cube(cells[k]), fem::testing::EthierSteinman{nu, "", ""}, dt, steps, true);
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
  const fem::testing::EthierSteinman exact{1.0, "cos(2*pi*t)", "-2*pi*sin(2*pi*t)"};
  const auto mesh = cube(4);
  for (const bool exact_acceleration : {true, false}) {
    const RunResult r1 = run(mesh, exact, 0.025, 10, exact_acceleration);
    const RunResult r2 = run(mesh, exact, 0.0125, 20, exact_acceleration);
    const RunResult r4 = run(mesh, exact, 0.00625, 40, exact_acceleration);
    const double d12 = velocity_difference(mesh, r1, r2);
    const double d24 = velocity_difference(mesh, r2, r4);
    const double order = std::log2(d12 / d24);
    std::printf(
        "Ethier-Steinman time (%s start): |u(dt) - u(dt/2)| = %.3e, |u(dt/2) - u(dt/4)| "
        "= %.3e, order %.2f\n",
        exact_acceleration ? "exact-acceleration" : "backward-Euler", d12, d24, order);
    EXPECT_NEAR(order, 2.0, 0.2);
  }
}

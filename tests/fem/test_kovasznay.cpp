// Kovasznay flow (Kovasznay 1948), Re = 40, on [−0.5, 1] × [−0.5, 1.5]: a steady exact solution
// of the 2D Navier–Stokes equations,
//   u = 1 − e^{λx} cos 2πy,  v = λ/(2π) e^{λx} sin 2πy,  p = (1 − e^{2λx})/2 (ρ = 1),
//   λ = Re/2 − √(Re²/4 + 4π²),  ν = 1/Re.
// Velocity Dirichlet data on the whole boundary, pressure up to a constant. Three jittered
// meshes (h, h/2, h/4, h = 1/8 m): the observed L² orders between the two finer ones must reach
// ≥ 1.8 (velocity) and ≥ 1.2 (pressure); P1/P1 with VMS stabilization is second order in the
// velocity, and ≥ 1.5 in the pressure. ASGS uses the default projected-stress viscous term
// (without it the velocity order is 1.64–1.69 on these meshes: docs/verification/fluid.md).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fem/error_norms.hpp"
#include "fem/fluid_solver.hpp"
#include "fluid_test_support.hpp"

namespace fem = riley::fem;

namespace {

struct Result {
  double velocity, pressure;
  int picard;
};

Result kovasznay(int cells, fem::Stabilization stabilization) {
  const double re = 40.0;
  const double pi = std::numbers::pi;
  const double lambda = re / 2.0 - std::sqrt(re * re / 4.0 + 4.0 * pi * pi);
  const std::string l = fmt::format("({:.17g})", lambda);
  const auto u = fem::testing::vector_expression("1 - exp(" + l + "*x)*cos(2*pi*y)",
                                                 l + "/(2*pi)*exp(" + l + "*x)*sin(2*pi*y)");
  const auto p = fem::Expression::parse("(1 - exp(2*" + l + "*x))/2");
  riley::mesh::BoxSpec spec;
  spec.cells = {cells, 4 * cells / 3, 1};
  spec.lower = {-0.5, -0.5, 0.0};
  spec.upper = {1.0, 1.5, 0.0};
  spec.split = riley::mesh::BoxSplit::alternating_diagonal;
  spec.jitter = 0.15;
  spec.seed = 3;
  const auto mesh = riley::mesh::make_box_mesh(spec);
  fem::FluidSettings settings = fem::testing::newtonian(1.0 / re);
  settings.stabilization = stabilization;
  settings.steady = true;
  settings.picard_tolerance = 1e-9;
  settings.max_picard_iterations = 60;
  // The staggered OSS projection converges slowly (factor ~0.75 per iteration here).
  if (stabilization == fem::Stabilization::oss) {
    settings.anderson_depth = 5;
    settings.max_picard_iterations = 150;
  }
  fem::FluidSolver solver(mesh, settings,
                          fem::testing::on_all_box_faces(2, fem::BoundaryType::velocity, u));
  const auto report = solver.solve_steady();
  EXPECT_TRUE(report.converged);
  const auto e = fem::solution_errors(solver, u, p, 0.0, true);
  return {e.velocity, e.pressure, report.iterations};
}

void check_orders(fem::Stabilization stabilization) {
  const Result coarse = kovasznay(12, stabilization);
  const Result medium = kovasznay(24, stabilization);
  const Result fine = kovasznay(48, stabilization);
  const double velocity_order = std::log2(medium.velocity / fine.velocity);
  const double pressure_order = std::log2(medium.pressure / fine.pressure);
  std::printf(
      "Kovasznay %s: velocity L2 %.3e %.3e %.3e, pressure L2 %.3e %.3e %.3e, "
      "orders %.2f %.2f (u) %.2f %.2f (p), Picard %d %d %d\n",
      stabilization == fem::Stabilization::asgs ? "ASGS" : "OSS", coarse.velocity, medium.velocity,
      fine.velocity, coarse.pressure, medium.pressure, fine.pressure,
      std::log2(coarse.velocity / medium.velocity), velocity_order,
      std::log2(coarse.pressure / medium.pressure), pressure_order, coarse.picard, medium.picard,
      fine.picard);
  EXPECT_GE(velocity_order, 1.8);
  EXPECT_GE(pressure_order, 1.2);
}

}  // namespace

TEST(Kovasznay, AsgsConvergesAtOptimalOrders) {
  check_orders(fem::Stabilization::asgs);
}
TEST(Kovasznay, OssConvergesAtOptimalOrders) {
  check_orders(fem::Stabilization::oss);
}

// Plane Poiseuille flow of a power-law fluid (thesis Eqs. (4.103)–(4.106), τ₀ = 0): between the
// plates y = ±H, driven by the pressure gradient −G (p = −ρ G x), the fully developed flow is
//   u(y) = n/(n+1) (ρG/K)^{1/n} (H^{(n+1)/n} − |y|^{(n+1)/n}),  v = 0,
// (momentum balance dτ_xy/dy = −ρG with τ_xy = K |γ̇|^{n−1} γ̇). Here n = 0.5 (shear thinning,
// like drilling muds), K = 0.5 Pa sⁿ, ρ = 1 kg/m³, G = 1 m/s², H = 0.5 m, on [0, 2] × [−H, H]:
// the exact profile on the inlet and the outlet, no-slip walls. The regularization below
// γ̇₀ = 1e-4 1/s (Eq. 4.106) changes the exact profile by ~ y₀ γ̇₀ ~ 1e-7 m/s
// (y₀ = K γ̇₀^{1/2}/(ρG) = 5e-3 m), far below the discretization errors measured here.
// Three jittered meshes: observed L² orders ≥ 1.8 (velocity) and ≥ 1.2 (pressure).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fem/error_norms.hpp"
#include "fem/fluid_solver.hpp"
#include "fluid_test_support.hpp"

namespace fem = riley::fem;

namespace {

struct Result {
  double velocity, pressure;
  int picard;
};

Result power_law_channel(int cells, double n) {
  const double K = 0.5, rho = 1.0, G = 1.0, H = 0.5;
  const double c = n / (n + 1.0) * std::pow(rho * G / K, 1.0 / n);
  const double e = (n + 1.0) / n;
  const auto u = fem::testing::vector_expression(
      fmt::format("{:.17g}*({:.17g} - abs(y)^{:.17g})", c, std::pow(H, e), e), "0");
  const auto p = fem::Expression::parse(fmt::format("-{:.17g}*x", rho * G));
  riley::mesh::BoxSpec spec;
  spec.cells = {2 * cells, cells, 1};
  spec.lower = {0.0, -H, 0.0};
  spec.upper = {2.0, H, 0.0};
  spec.split = riley::mesh::BoxSplit::alternating_diagonal;
  spec.jitter = 0.15;
  const auto mesh = riley::mesh::make_box_mesh(spec);
  fem::FluidSettings settings;
  settings.rheology.model = fem::RheologyModel::power_law;
  settings.rheology.density = rho;
  settings.rheology.consistency = K;
  settings.rheology.flow_index = n;
  settings.rheology.regularization_rate = 1e-4;
  settings.steady = true;
  settings.picard_tolerance = 1e-9;
  settings.max_picard_iterations = 100;
  settings.anderson_depth = 3;  // the viscosity iteration contracts by ~|n − 1| per step
  std::vector<fem::BoundaryCondition> bcs = {
      {"x_min", fem::BoundaryType::velocity, u},
      {"x_max", fem::BoundaryType::velocity, u},
      {"y_min", fem::BoundaryType::no_slip, fem::constant_vector(0, 0, 0)},
      {"y_max", fem::BoundaryType::no_slip, fem::constant_vector(0, 0, 0)}};
  fem::FluidSolver solver(mesh, settings, bcs);
  const auto report = solver.solve_steady();
  EXPECT_TRUE(report.converged);
  const auto errors = fem::solution_errors(solver, u, p, 0.0, true);
  return {errors.velocity / errors.velocity_norm, errors.pressure / errors.pressure_norm,
          report.iterations};
}

}  // namespace

TEST(PowerLawPoiseuille, ShearThinningProfileConvergesAtOptimalOrders) {
  const Result r8 = power_law_channel(8, 0.5);
  const Result r16 = power_law_channel(16, 0.5);
  const Result r32 = power_law_channel(32, 0.5);
  const double velocity_order = std::log2(r16.velocity / r32.velocity);
  const double pressure_order = std::log2(r16.pressure / r32.pressure);
  std::printf(
      "power law n = 0.5: relative L2 errors u %.3e %.3e %.3e, p %.3e %.3e %.3e; orders "
      "u %.2f %.2f, p %.2f %.2f; Picard %d %d %d\n",
      r8.velocity, r16.velocity, r32.velocity, r8.pressure, r16.pressure, r32.pressure,
      std::log2(r8.velocity / r16.velocity), velocity_order, std::log2(r8.pressure / r16.pressure),
      pressure_order, r8.picard, r16.picard, r32.picard);
  EXPECT_GE(velocity_order, 1.8);
  EXPECT_GE(pressure_order, 1.2);
}

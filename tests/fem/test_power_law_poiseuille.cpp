// Plane Poiseuille flow of a power-law fluid (thesis Eqs. (4.103)–(4.106), τ₀ = 0): between the
// plates y = ±H, driven by the pressure gradient −G (p = −ρ G x), the fully developed flow is
//   u(y) = n/(n+1) (ρG/K)^{1/n} (H^{(n+1)/n} − |y|^{(n+1)/n}),  v = 0,
// (momentum balance dτ_xy/dy = −ρG with τ_xy = K |γ̇|^{n−1} γ̇). Here n = 0.5 (shear thinning,
// like drilling muds), K = 0.5 Pa sⁿ, ρ = 1 kg/m³, G = 1 m/s², H = 0.5 m, on [0, 2] × [−H, H]:
// the exact profile on the inlet and the outlet, no-slip walls. The regularization below
// γ̇₀ = 1e-4 1/s (Eq. 4.106) changes the exact profile by ~ y₀ γ̇₀ ~ 1e-7 m/s
// (y₀ = K γ̇₀^{1/2}/(ρG) = 5e-3 m), far below the discretization errors measured here.
// Three jittered meshes: observed L² orders ≥ 1.8 (velocity) and ≥ 1.2 (pressure).
//
// Herschel–Bulkley (τ₀ > 0), regularized as in Eq. (4.106): μ = K γ̇ⁿ⁻¹ + τ₀/γ̇ for γ̇ ≥ γ̇₀ and
// the constant μ₀ = K γ̇₀ⁿ⁻¹ + τ₀/γ̇₀ below. The shear stress is still τ_xy = −ρG y, so the
// regularized law has an exact profile: with the stress τ_c = K γ̇₀ⁿ + τ₀ at γ̇₀ and
// y_c = τ_c/(ρG), the outer layer |y| ≥ y_c has γ̇ = ((ρG|y| − τ₀)/K)^{1/n} and the core a
// Newtonian γ̇ = ρG|y|/μ₀ (continuous at y_c, where both are γ̇₀); integrating from the wall,
//   u(y) = n/(n+1) K/(ρG) [((ρGH − τ₀)/K)^{(n+1)/n} − ((ρG max(|y|, y_c) − τ₀)/K)^{(n+1)/n}]
//          + ρG (y_c² − min(|y|, y_c)²)/(2μ₀).
// With τ₀ = 0.1 Pa and γ̇₀ = 0.1 1/s the core is half the channel (y_c = 0.258 m, μ₀ = 2.58):
// a nearly rigid plug whose edge the meshes do not follow. u is C¹ with a jump of u'' at ±y_c
// (H² but not H³), which still allows the optimal L² orders of P1. (A 20 % error in μ₀ of the
// reference profile drops the observed velocity order to 0.6: the test sees the core.)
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

// The exact regularized profile above; τ₀ = 0 gives the power law (the core is then negligible:
// y_c = K γ̇₀ⁿ/(ρG)).
std::string channel_profile(double n, double K, double rho_g, double H, double yield_stress,
                            double regularization_rate) {
  const double e = (n + 1.0) / n;
  const double tau_c = K * std::pow(regularization_rate, n) + yield_stress;
  const double y_c = tau_c / rho_g;
  const double mu_0 = tau_c / regularization_rate;
  const double outer = n / (n + 1.0) * K / rho_g;
  return fmt::format(
      "{0:.17g}*({1:.17g} - (({2:.17g}*max(abs(y), {3:.17g}) - {4:.17g})/{5:.17g})^{6:.17g})"
      " + {2:.17g}*({3:.17g}^2 - min(abs(y), {3:.17g})^2)/(2*{7:.17g})",
      outer, std::pow((rho_g * H - yield_stress) / K, e), rho_g, y_c, yield_stress, K, e, mu_0);
}

Result channel(int cells, double n, double yield_stress, double regularization_rate) {
  const double K = 0.5, rho = 1.0, G = 1.0, H = 0.5;
  const auto u = fem::testing::vector_expression(
      channel_profile(n, K, rho * G, H, yield_stress, regularization_rate), "0");
  const auto p = fem::Expression::parse(fmt::format("-{:.17g}*x", rho * G));
  riley::mesh::BoxSpec spec;
  spec.cells = {2 * cells, cells, 1};
  spec.lower = {0.0, -H, 0.0};
  spec.upper = {2.0, H, 0.0};
  spec.split = riley::mesh::BoxSplit::alternating_diagonal;
  spec.jitter = 0.15;
  const auto mesh = riley::mesh::make_box_mesh(spec);
  fem::FluidSettings settings;
  settings.rheology.model =
      yield_stress > 0 ? fem::RheologyModel::herschel_bulkley : fem::RheologyModel::power_law;
  settings.rheology.density = rho;
  settings.rheology.consistency = K;
  settings.rheology.flow_index = n;
  settings.rheology.yield_stress = yield_stress;
  settings.rheology.regularization_rate = regularization_rate;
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

// Solves the channel on the three meshes, prints the errors and asserts the observed orders
// between the two finer ones: ≥ 1.8 (velocity), ≥ 1.2 (pressure).
void expect_optimal_orders(const char* label, double n, double yield_stress,
                           double regularization_rate) {
  const Result r8 = channel(8, n, yield_stress, regularization_rate);
  const Result r16 = channel(16, n, yield_stress, regularization_rate);
  const Result r32 = channel(32, n, yield_stress, regularization_rate);
  const double velocity_order = std::log2(r16.velocity / r32.velocity);
  const double pressure_order = std::log2(r16.pressure / r32.pressure);
  std::printf(
      "%s: relative L2 errors u %.3e %.3e %.3e, p %.3e %.3e %.3e; orders u %.2f %.2f, p %.2f "
      "%.2f; Picard %d %d %d\n",
      label, r8.velocity, r16.velocity, r32.velocity, r8.pressure, r16.pressure, r32.pressure,
      std::log2(r8.velocity / r16.velocity), velocity_order, std::log2(r8.pressure / r16.pressure),
      pressure_order, r8.picard, r16.picard, r32.picard);
  EXPECT_GE(velocity_order, 1.8);
  EXPECT_GE(pressure_order, 1.2);
}

}  // namespace

TEST(PowerLawPoiseuille, ShearThinningProfileConvergesAtOptimalOrders) {
  expect_optimal_orders("power law n = 0.5", 0.5, 0.0, 1e-4);
}

TEST(HerschelBulkleyPoiseuille, RegularizedPlugFlowConvergesAtOptimalOrders) {
  expect_optimal_orders("Herschel-Bulkley n = 0.5, tau0 = 0.1", 0.5, 0.1, 0.1);
}

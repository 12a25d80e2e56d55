// Lid-driven square cavity (unit square, lid u = 1 at y = 1, no-slip elsewhere; the lid's end
// nodes belong to the walls): steady centreline velocities against Ghia, Ghia & Shin (1982),
// Re = 100 and 1000, on uniform criss-cross-free meshes of N × N squares split in two.
// Measured maximum deviations from the 15 + 15 interior tabulated values (docs/verification/
// fluid.md): Re = 100, N = 64: |Δu| 0.0051, |Δv| 0.0088; Re = 1000, N = 80: |Δu| 0.0133,
// |Δv| 0.0084 (Ghia's own values are second-order results on 129², good to ~1e-3). The
// tolerances are ~1.5 × the measured deviations, 1–2 % of the lid velocity: a wrong term, a
// first-order error or a missing stabilization shows as deviations of 0.05 and more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fem/fluid_output.hpp"
#include "fem/fluid_solver.hpp"
#include "fluid_test_support.hpp"
#include "ghia_1982.hpp"

namespace fem = riley::fem;

namespace {

struct Deviation {
  double u = 0.0, v = 0.0;
  int picard = 0;
};

Deviation cavity(int reynolds, int cells) {
  riley::mesh::BoxSpec spec;
  spec.cells = {cells, cells, 1};
  spec.split = riley::mesh::BoxSplit::alternating_diagonal;
  const auto mesh = riley::mesh::make_box_mesh(spec);
  fem::FluidSettings settings = fem::testing::newtonian(1.0 / reynolds);
  settings.steady = true;
  settings.picard_tolerance = 1e-8;
  settings.max_picard_iterations = 200;
  settings.anderson_depth = 5;
  std::vector<fem::BoundaryCondition> bcs = {
      {"x_min", fem::BoundaryType::no_slip, fem::constant_vector(0, 0, 0)},
      {"x_max", fem::BoundaryType::no_slip, fem::constant_vector(0, 0, 0)},
      {"y_min", fem::BoundaryType::no_slip, fem::constant_vector(0, 0, 0)},
      {"y_max", fem::BoundaryType::velocity, fem::constant_vector(1, 0, 0)}};
  fem::FluidSolver solver(mesh, settings, bcs);
  const auto report = solver.solve_steady();
  EXPECT_TRUE(report.converged);
  const riley::mesh::PointLocator locator(mesh);
  const auto ghia = fem::testing::ghia_profiles(reynolds);
  Deviation d;
  d.picard = report.iterations;
  for (std::size_t k = 1; k + 1 < ghia.y.size(); ++k) {  // interior points
    const auto at_u = locator.locate({0.5, ghia.y[k], 0.0});
    const auto at_v = locator.locate({ghia.x[k], 0.5, 0.0});
    d.u = std::max(d.u, std::abs(fem::sample_at(solver, at_u).velocity.x() - ghia.u[k]));
    d.v = std::max(d.v, std::abs(fem::sample_at(solver, at_v).velocity.y() - ghia.v[k]));
  }
  std::printf(
      "cavity Re = %d, %d x %d: max |u - u_Ghia| = %.4f, max |v - v_Ghia| = %.4f, "
      "Picard %d\n",
      reynolds, cells, cells, d.u, d.v, d.picard);
  return d;
}

}  // namespace

TEST(Cavity, Reynolds100MatchesGhia) {
  const Deviation d = cavity(100, 64);
  EXPECT_LT(d.u, 0.008);
  EXPECT_LT(d.v, 0.013);
}

TEST(Cavity, Reynolds1000MatchesGhia) {
  const Deviation d = cavity(1000, 80);
  EXPECT_LT(d.u, 0.02);
  EXPECT_LT(d.v, 0.013);
}

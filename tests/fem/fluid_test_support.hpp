#pragma once
// Helpers shared by the fluid-solver tests: structured meshes, boundary conditions on the box
// boundaries, exact fields as expressions, and error norms.
#include <cstdint>
#include <string>
#include <vector>

#include "fem/fluid_settings.hpp"
#include "mesh/box_mesh.hpp"

namespace riley::fem::testing {

inline VectorExpression vector_expression(const std::string& x, const std::string& y,
                                          const std::string& z = "0") {
  return {Expression::parse(x), Expression::parse(y), Expression::parse(z)};
}

// The same condition on every box boundary (x_min, x_max, y_min, y_max, z_min, z_max).
inline std::vector<BoundaryCondition> on_all_box_faces(int dimension, BoundaryType type,
                                                       const VectorExpression& value) {
  std::vector<std::string> names = {"x_min", "x_max", "y_min", "y_max"};
  if (dimension == 3) {
    names.push_back("z_min");
    names.push_back("z_max");
  }
  std::vector<BoundaryCondition> conditions;
  for (const auto& name : names) conditions.push_back({name, type, value});
  return conditions;
}

// GMRES with ILU(0) in reverse Cuthill–McKee order, tight tolerance: for the order studies on
// small meshes (PETSc's LU in natural order is 3× slower there).
inline constexpr const char* kIluGmres =
    "-ksp_type gmres -ksp_gmres_restart 100 -ksp_rtol 1e-10 -pc_type ilu "
    "-pc_factor_mat_ordering_type rcm";

// The unit square in n×n cells, alternating diagonals, interior nodes jittered by 0.15 cell.
inline mesh::Mesh jittered_unit_square(int cells, std::uint64_t seed) {
  mesh::BoxSpec spec;
  spec.cells = {cells, cells, 1};
  spec.split = mesh::BoxSplit::alternating_diagonal;
  spec.jitter = 0.15;
  spec.seed = seed;
  return mesh::make_box_mesh(spec);
}

// The cube [−1, 1]³ of the Ethier–Steinman tests: cells³ cubes, 6 tetrahedra each.
inline mesh::Mesh ethier_steinman_cube(int cells) {
  mesh::BoxSpec spec;
  spec.cells = {cells, cells, cells};
  spec.lower = {-1.0, -1.0, -1.0};
  spec.upper = {1.0, 1.0, 1.0};
  spec.split = mesh::BoxSplit::kuhn_six;
  return mesh::make_box_mesh(spec);
}

inline FluidSettings newtonian(double viscosity, double density = 1.0) {
  FluidSettings s;
  s.rheology.viscosity = viscosity;
  s.rheology.density = density;
  return s;
}

}  // namespace riley::fem::testing

// The two matrix storages of fem::LinearSolver (src/fem/linear_solver.hpp): with PETSc's ILU the
// matrix is copied into block storage (SeqBAIJ, one (Dim+1)² block per pair of neighbouring
// nodes, each block column by column), with the other preconditioners PETSc uses Riley's CSR
// arrays (SeqAIJ). Both hold the same matrix, and ILU(0) has the same fill on both (every block
// of the node graph is dense), so GMRES runs the same iterates on either: the same Krylov
// iteration counts and the same solution up to rounding. A block copied transposed, at the wrong
// neighbour or not refreshed after a reassembly is another matrix: GMRES would then solve another
// system, the Picard residual (computed with the CSR matrix) would not fall, and the two runs
// would differ at O(1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fem/fluid_solver.hpp"
#include "fem/linear_solver.hpp"
#include "fluid_test_support.hpp"

namespace fem = riley::fem;
using fem::testing::vector_expression;

namespace {

struct StorageRun {
  std::vector<double> unknowns;
  std::vector<int> krylov_per_step;
  std::string description;
  bool converged = true;
};

// Three transient steps from rest of a flow driven by a non-uniform boundary velocity, on a
// jittered box (irregular blocks), 2D or 3D.
StorageRun run_steps(int dimension, const std::string& petsc_options) {
  riley::mesh::BoxSpec spec;
  spec.cells = dimension == 2 ? std::array<int, 3>{9, 7, 1} : std::array<int, 3>{5, 4, 4};
  spec.split = dimension == 2 ? riley::mesh::BoxSplit::alternating_diagonal
                              : riley::mesh::BoxSplit::kuhn_six;
  spec.jitter = 0.2;
  const riley::mesh::Mesh mesh = riley::mesh::make_box_mesh(spec);
  fem::FluidSettings settings = fem::testing::newtonian(0.01);
  settings.picard_tolerance = 1e-8;
  settings.petsc_options = petsc_options;
  const auto wall = vector_expression("y*(1 - y) + z", "x*x - 0.5*z", "0.3*x*y");
  fem::FluidSolver solver(
      mesh, settings, fem::testing::on_all_box_faces(dimension, fem::BoundaryType::velocity, wall));
  StorageRun run;
  run.description = solver.linear_solver_description();
  for (int step = 0; step < 3; ++step) {
    const fem::PicardReport report = solver.advance(0.1);
    run.converged = run.converged && report.converged;
    run.krylov_per_step.push_back(report.linear_iterations);
  }
  run.unknowns.assign(solver.unknowns().begin(), solver.unknowns().end());
  return run;
}

void check_storages_agree(int dimension) {
  const std::string ilu = fem::testing::kIluGmres;
  const StorageRun block = run_steps(dimension, ilu);
  const StorageRun scalar = run_steps(dimension, ilu + " -mat_type aij");
  EXPECT_NE(block.description.find("block storage (SeqBAIJ"), std::string::npos)
      << block.description;
  EXPECT_NE(scalar.description.find("scalar storage (SeqAIJ)"), std::string::npos)
      << scalar.description;
  EXPECT_TRUE(block.converged);
  EXPECT_TRUE(scalar.converged);
  // The same iterates: equal Krylov counts (a different matrix or a different ILU changes them).
  EXPECT_EQ(block.krylov_per_step, scalar.krylov_per_step);
  double difference = 0.0, size = 0.0;
  for (std::size_t k = 0; k < block.unknowns.size(); ++k) {
    difference = std::max(difference, std::abs(block.unknowns[k] - scalar.unknowns[k]));
    size = std::max(size, std::abs(scalar.unknowns[k]));
  }
  std::printf("%dD: Krylov iterations per step %d %d %d; max |block − scalar| = %.2e of %.2e\n",
              dimension, block.krylov_per_step[0], block.krylov_per_step[1],
              block.krylov_per_step[2], difference, size);
  // Rounding only: the GMRES tolerance (1e-10) bounds how far rounding can carry the iterates.
  EXPECT_LT(difference, 1e-9 * size);
}

}  // namespace

TEST(MatrixStorage, BlockAndScalarStorageSolveTheSameSystem2D) {
  check_storages_agree(2);
}

TEST(MatrixStorage, BlockAndScalarStorageSolveTheSameSystem3D) {
  check_storages_agree(3);
}

TEST(MatrixStorage, TheDefaultUsesBlockStorageAndOtherPreconditionersTheCsrArrays) {
  EXPECT_NE(run_steps(3, fem::kDefaultFluidSolverOptions).description.find("block storage"),
            std::string::npos);
  EXPECT_NE(run_steps(2, "-ksp_type gmres -pc_type lu -pc_factor_shift_type nonzero")
                .description.find("scalar storage"),
            std::string::npos);
}

TEST(MatrixStorage, AnUnknownMatTypeIsRefused) {
  EXPECT_NO_THROW(fem::parse_petsc_options("-pc_type ilu -mat_type baij"));
  try {
    fem::parse_petsc_options("-pc_type ilu -mat_type dense");
    ADD_FAILURE() << "-mat_type dense was accepted";
  } catch (const riley::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected aij (scalar storage) or baij"),
              std::string::npos)
        << e.what();
  }
}

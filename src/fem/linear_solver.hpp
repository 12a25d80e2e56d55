#pragma once
// Sparse linear solves with PETSc KSP/PC on Riley's own CSR arrays.
//
// Storage: for PETSc's own ILU (the default preconditioner) the matrix is copied into PETSc's block
// format (SeqBAIJ, one dense (Dim+1)² block per pair of neighbouring nodes), whose block kernels
// make the ILU(0) factorization and the triangular solves faster (docs/benchmarks/fluid.md, "Block
// storage"); for every other preconditioner (fieldsplit, hypre, GAMG, MUMPS) PETSc uses the CSR
// arrays themselves, with no copy. "-mat_type aij" or "-mat_type baij" in the options overrides the
// choice.
//
// The solver is configured with PETSc's own option names, exactly as on a PETSc command line
// ("-ksp_type gmres -pc_type hypre"), given in the case file. Each solver gets its own options
// prefix, so two solvers in one process do not share settings. When the PC is "fieldsplit",
// the velocity and pressure unknowns are given to it as the fields "u" and "p" (options
// -fieldsplit_u_..., -fieldsplit_p_...).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fem/sparse_matrix.hpp"

namespace riley::fem {

// Works without tuning in 2D and 3D (see docs/benchmarks/fluid.md): GMRES(100) with an ILU(0)
// preconditioner in reverse Cuthill–McKee order on the coupled (interleaved) system, relative
// tolerance 1e-6 (the Picard loop checks the nonlinear residual itself).
extern const char* const kDefaultFluidSolverOptions;

struct LinearSolveReport {
  int iterations = 0;
  double initial_residual = 0.0;  // ‖b‖ (preconditioned or not, as PETSc monitors it)
  double final_residual = 0.0;
  bool converged = false;
  std::string reason;          // PETSc's KSPConvergedReason name
  double setup_seconds = 0.0;  // preconditioner set-up (with the block-storage copy)
  double solve_seconds = 0.0;  // Krylov iterations
};

class LinearSolver {
 public:
  // `block`: unknowns per node (Dim + 1); the last component of each block is the pressure.
  LinearSolver(const BlockPattern& pattern, const std::string& options);
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  // The matrix whose values live in `matrix` (same pattern). Call once; after each change of
  // the values call matrix_changed() so that the preconditioner is rebuilt.
  void set_matrix(BlockCsrMatrix& matrix);
  void matrix_changed();
  // Declares the constant pressure a null space of A and of Aᵀ (only Dirichlet velocity
  // boundaries, the Dirichlet columns zeroed): the right-hand side is made compatible and the
  // solution has no constant-pressure component.
  void set_constant_pressure_null_space(bool enabled);

  LinearSolveReport solve(std::span<const double> rhs, std::span<double> solution);

  const std::string& options_prefix() const { return prefix_; }
  // The KSP/PC and matrix storage description, for logs.
  std::string describe() const;
  // Memory of the block-storage copy of the matrix (0 with scalar storage).
  std::size_t matrix_copy_bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string prefix_;
};

// Splits a PETSc options string into (name, value) pairs; value "" for flags. Names must start
// with '-'; a token starting with '-' followed by a digit or '.' is a (negative) value.
// Throws core::InputError (where = "petsc_options") on a value without a name, and on a
// -mat_type other than aij or baij (the two storages of LinearSolver).
std::vector<std::pair<std::string, std::string>> parse_petsc_options(const std::string& options);

}  // namespace riley::fem

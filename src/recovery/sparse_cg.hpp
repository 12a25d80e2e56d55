#pragma once
// Symmetric positive-definite sparse solves for the global recoveries ("l2", "ffc"): the matrix
// in Eigen's compressed row storage, conjugate gradients with a Jacobi preconditioner
// (Eigen::ConjugateGradient, Lower|Upper so that the product is OpenMP-parallel), and the
// iteration statistics every pass reports.
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <memory>
#include <span>

#include "recovery/recovery.hpp"

namespace riley::recovery {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

// Copies a CSR matrix (row offsets, column indices, values) into an Eigen matrix.
SparseMatrix csr_to_eigen(Index rows, std::span<const Index> offsets,
                          std::span<const Index> columns, std::span<const double> values);

class CgSolver {
 public:
  CgSolver(SparseMatrix matrix, const SolverOptions& options, Preconditioner preconditioner);
  ~CgSolver();
  // Solves A x = b (x starts from zero). Throws core::SolverError when CG does not reach the
  // tolerance within the iteration limit, with the residual reached.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);
  const SparseMatrix& matrix() const { return matrix_; }
  // Statistics accumulated over all solves since construction.
  int solves() const { return solves_; }
  int max_iterations() const { return max_iterations_; }
  double max_residual() const { return max_residual_; }
  std::size_t memory_bytes() const;

 private:
  struct Implementation;
  SparseMatrix matrix_;
  SolverOptions options_;
  std::unique_ptr<Implementation> implementation_;
  int solves_ = 0;
  int max_iterations_ = 0;
  double max_residual_ = 0.0;
};

}  // namespace riley::recovery

// GCC 12 with -march=native (AVX-512) reports -Wmaybe-uninitialized inside its own intrinsics
// headers when it inlines Eigen's conjugate_gradient (a known false positive of the
// _mm512_extractf64x4_pd pattern); it is silenced for this file only.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "recovery/sparse_cg.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.hpp"

namespace riley::recovery {

SparseMatrix csr_to_eigen(Index rows, std::span<const Index> offsets,
                          std::span<const Index> columns, std::span<const double> values) {
  SparseMatrix m(rows, rows);
  m.resizeNonZeros(static_cast<Eigen::Index>(columns.size()));
  std::copy(offsets.begin(), offsets.end(), m.outerIndexPtr());
  std::copy(columns.begin(), columns.end(), m.innerIndexPtr());
  std::copy(values.begin(), values.end(), m.valuePtr());
  return m;
}

struct CgSolver::Implementation {
  using Jacobi = Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                                          Eigen::DiagonalPreconditioner<double>>;
  using Cholesky = Eigen::ConjugateGradient<
      SparseMatrix, Eigen::Lower | Eigen::Upper,
      Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>;
  Preconditioner kind;
  Jacobi jacobi;
  Cholesky cholesky;

  template <typename Function>
  auto visit(Function&& f) {
    return kind == Preconditioner::jacobi ? f(jacobi) : f(cholesky);
  }
};

CgSolver::CgSolver(SparseMatrix matrix, const SolverOptions& options, Preconditioner preconditioner)
    : matrix_(std::move(matrix)),
      options_(options),
      implementation_(std::make_unique<Implementation>()) {
  implementation_->kind = preconditioner;
  implementation_->visit([&](auto& cg) {
    cg.setTolerance(options.tolerance);
    cg.setMaxIterations(options.max_iterations);
    cg.compute(matrix_);
    if (cg.info() != Eigen::Success) {
      throw core::SolverError("recovery: the preconditioner of the CG solver could not be built");
    }
    return 0;
  });
}

CgSolver::~CgSolver() = default;

void CgSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (b.squaredNorm() == 0.0) {
    x.setZero(b.size());
    ++solves_;
    return;
  }
  implementation_->visit([&](auto& cg) {
    x = cg.solve(b);
    ++solves_;
    max_iterations_ = std::max(max_iterations_, static_cast<int>(cg.iterations()));
    max_residual_ = std::max(max_residual_, static_cast<double>(cg.error()));
    if (cg.info() != Eigen::Success) {
      throw core::SolverError(
          fmt::format("recovery: CG did not converge in {} iterations (relative residual "
                      "{:.3e}, tolerance {:.1e})",
                      cg.iterations(), cg.error(), options_.tolerance));
    }
    return 0;
  });
}

std::size_t CgSolver::memory_bytes() const {
  return static_cast<std::size_t>(matrix_.nonZeros()) * (sizeof(double) + sizeof(int)) +
         static_cast<std::size_t>(matrix_.outerSize() + 1) * sizeof(int) +
         static_cast<std::size_t>(matrix_.rows()) * sizeof(double);  // Jacobi diagonal
}

}  // namespace riley::recovery

// GCC 12 with -march=native (AVX-512) reports -Wmaybe-uninitialized inside its own intrinsics
// headers when it inlines Eigen's fixed-size LDLT (a known false positive of the masked
// extract/insert patterns); it is silenced for this file only.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "recovery/ppr_fit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace riley::recovery {
namespace {

template <int Dimension>
using Monomials = Eigen::Matrix<double, ppr_monomial_count(Dimension), 1>;

// [1, ξ_1..ξ_d, ξ_1²..ξ_d², ξ_iξ_j (i < j)].
template <int Dimension>
Monomials<Dimension> monomials(const Vec3& xi) {
  Monomials<Dimension> m;
  m[0] = 1.0;
  int k = 1;
  for (int i = 0; i < Dimension; ++i) m[k++] = xi[i];
  for (int i = 0; i < Dimension; ++i) m[k++] = xi[i] * xi[i];
  for (int i = 0; i < Dimension; ++i) {
    for (int j = i + 1; j < Dimension; ++j) m[k++] = xi[i] * xi[j];
  }
  return m;
}

}  // namespace

template <int Dimension>
PprFitResult ppr_fit(std::span<const Vec3> offsets, double max_condition, double test_tolerance,
                     std::vector<double>* weights) {
  constexpr int M = ppr_monomial_count(Dimension);
  using Matrix = Eigen::Matrix<double, M, M>;
  PprFitResult result;
  if (static_cast<int>(offsets.size()) < M) return result;

  // h_a: half the largest distance between two cloud nodes (Eq. 4.83).
  double diameter2 = 0.0;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    for (std::size_t j = i + 1; j < offsets.size(); ++j) {
      diameter2 = std::max(diameter2, (offsets[i] - offsets[j]).squaredNorm());
    }
  }
  const double h = 0.5 * std::sqrt(diameter2);
  result.scale = h;

  Matrix normal = Matrix::Zero();
  Monomials<Dimension> test_rhs = Monomials<Dimension>::Zero();
  for (const Vec3& x : offsets) {
    const Monomials<Dimension> m = monomials<Dimension>(x / h);
    normal.noalias() += m * m.transpose();
    test_rhs += m * m.sum();  // test quadratic: every coefficient 1, q(ξ) = Σ m(ξ)
  }

  // Conditioning of Â: κ(Â)² = κ₂(ÂᵀÂ), estimated by the LAPACK-style 1-norm estimate of the
  // reciprocal condition number of the factorized ÂᵀÂ (Eigen's LDLT::rcond, Hager–Higham),
  // which is within a factor M of κ₂ and costs a few triangular solves instead of an eigen-
  // decomposition (one of these tests runs per added cloud node).
  const Eigen::LDLT<Matrix> factor(normal);
  const double rcond =
      factor.info() == Eigen::Success && factor.isPositive() ? factor.rcond() : 0.0;
  if (!(rcond > 0.0)) return result;
  result.condition = std::sqrt(1.0 / rcond);
  if (result.condition > max_condition) return result;

  // Exact reproduction of the test quadratic: gradient coefficients 1, Laplacian 2·d.
  const Monomials<Dimension> a = factor.solve(test_rhs);
  double error = 0.0;
  for (int i = 1; i <= Dimension; ++i) error = std::max(error, std::abs(a[i] - 1.0));
  double laplacian = 0.0;
  for (int i = 0; i < Dimension; ++i) laplacian += 2.0 * a[1 + Dimension + i];
  error = std::max(error, std::abs(laplacian - 2.0 * Dimension) / (2.0 * Dimension));
  if (!(error <= test_tolerance)) return result;
  result.accepted = true;
  if (weights == nullptr) return result;

  // Weight of node b in coefficient k: (N⁻¹ m(ξ_b))_k, N = ÂᵀÂ symmetric. Rows needed: the
  // gradient coefficients and 2 Σ a_ii.
  Eigen::Matrix<double, M, 4> selectors = Eigen::Matrix<double, M, 4>::Zero();
  for (int i = 0; i < Dimension; ++i) selectors(1 + i, i) = 1.0;
  for (int i = 0; i < Dimension; ++i) selectors(1 + Dimension + i, 3) = 2.0;
  const Eigen::Matrix<double, M, 4> rows = factor.solve(selectors);
  weights->assign(4 * offsets.size(), 0.0);
  for (std::size_t b = 0; b < offsets.size(); ++b) {
    const Monomials<Dimension> m = monomials<Dimension>(offsets[b] / h);
    const Eigen::Matrix<double, 4, 1> w = rows.transpose() * m;
    for (int i = 0; i < Dimension; ++i) (*weights)[4 * b + i] = w[i] / h;
    (*weights)[4 * b + 3] = w[3] / (h * h);
  }
  return result;
}

template PprFitResult ppr_fit<2>(std::span<const Vec3>, double, double, std::vector<double>*);
template PprFitResult ppr_fit<3>(std::span<const Vec3>, double, double, std::vector<double>*);

}  // namespace riley::recovery

// The thesis' observation on FFC (§4.4.2): its Laplacian stagnates on regular conformal meshes,
// "the problem is related to the connectivity of the matrix". Checked here: (1) the unstabilized
// FFC matrix Σ_ab [l;l][l;l]ᵀ is singular on both regular families (Pouliot et al.: "singular for
// regular meshes") but with a larger null space on the conformal (Kuhn) connectivity, and regular
// on irregular meshes; (2) the stagnation itself, conformal against non-conformal.
// GCC 12 with -march=native (AVX-512) reports -Wmaybe-uninitialized inside its own intrinsics
// headers when it inlines Eigen's dense eigensolver (a known false positive); silenced here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"  // the same at -O1 (sanitizer build)

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "recovery/convergence_study.hpp"
#include "recovery/ffc_recovery.hpp"
#include "recovery_test_support.hpp"

using namespace riley;
using namespace riley::recovery;

namespace {

// Eigenvalues of the unstabilized FFC matrix below 1e-10 λ_max (dense: small meshes only).
int null_space_dimension(const mesh::Mesh& m) {
  const Eigen::MatrixXd K = Eigen::MatrixXd(ffc_matrix(m, 0.0));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(K, Eigen::EigenvaluesOnly);
  const double largest = eigen.eigenvalues().maxCoeff();
  int count = 0;
  for (Eigen::Index i = 0; i < eigen.eigenvalues().size(); ++i)
    count += eigen.eigenvalues()[i] < 1e-10 * largest;
  return count;
}

}  // namespace

// Measured for n = 3…6: 6 null modes (Kuhn cut), 3 (uniform five-tetrahedra cut), none on gmsh
// meshes (smallest eigenvalue ≈ 1e-2 λ_max); the gap to the next eigenvalue is > 1e4.
TEST(FfcRegularMeshes, NullSpaceOfTheEdgeSystemDependsOnTheConnectivity) {
  for (const int n : {3, 4}) {
    EXPECT_EQ(null_space_dimension(support::study_mesh(MeshFamily::regular_conformal, n)), 6) << n;
    EXPECT_EQ(null_space_dimension(support::study_mesh(MeshFamily::regular_nonconformal, n)), 3)
        << n;
    EXPECT_EQ(null_space_dimension(support::study_mesh(MeshFamily::irregular, n)), 0) << n;
  }
}

// Sines field, levels 12 → 24. Measured: conformal Laplacian E₂ 0.303 → 0.229 (order 0.40; the
// full study gives 0.22 for 16 → 32), non-conformal 0.149 → 0.036 (order 2.05); the convective
// term converges on both (2.08 conformal).
TEST(FfcRegularMeshes, LaplacianStagnatesOnConformalNotOnNonConformalMeshes) {
  const std::vector<Method> ffc{Method::ffc};
  auto level = [&](MeshFamily family, int n) {
    return run_study_level(support::study_mesh(family, n), n, TestField::sines, ffc);
  };
  const LevelResult c1 = level(MeshFamily::regular_conformal, 12),
                    c2 = level(MeshFamily::regular_conformal, 24);
  const LevelResult n1 = level(MeshFamily::regular_nonconformal, 12),
                    n2 = level(MeshFamily::regular_nonconformal, 24);
  const double conformal_laplacian =
      observed_order(c1.methods[0].laplacian.e2, c2.methods[0].laplacian.e2, c1.h, c2.h);
  const double nonconformal_laplacian =
      observed_order(n1.methods[0].laplacian.e2, n2.methods[0].laplacian.e2, n1.h, n2.h);
  const double conformal_convective =
      observed_order(c1.methods[0].convective.e2, c2.methods[0].convective.e2, c1.h, c2.h);
  EXPECT_LT(conformal_laplacian, 0.6);
  EXPECT_GT(c2.methods[0].laplacian.e2, 0.15);  // stuck at ~20 % error
  EXPECT_GT(nonconformal_laplacian, 1.5);
  EXPECT_GT(conformal_convective, 1.8);
}

// Verification of the recovery study of thesis §4.4.2 on the coarser levels (the full study,
// with finer levels, is bench/recovery/run_study.sh; numbers in docs/verification/recovery.md).
// Orders come from the two finest levels of each test, h = edge of the regular tetrahedron with
// the mean element volume. Thresholds are the thesis' claims, with the measured values noted.
#include <gtest/gtest.h>

#include <array>

#include "recovery/convergence_study.hpp"
#include "recovery_test_support.hpp"

using namespace riley;
using namespace riley::recovery;

namespace {

struct Orders {
  double convective = 0.0;
  double laplacian = 0.0;
  double convective_fine = 0.0;  // E₂ on the finest level
  double laplacian_fine = 0.0;
};

// Runs `methods` on two levels of a family and returns the orders per method.
std::vector<Orders> orders(MeshFamily family, TestField field, int coarse, int fine,
                           std::vector<Method> methods) {
  const mesh::Mesh m1 = support::study_mesh(family, coarse);
  const LevelResult l1 = run_study_level(m1, coarse, field, methods);
  const mesh::Mesh m2 = support::study_mesh(family, fine);
  const LevelResult l2 = run_study_level(m2, fine, field, methods);
  std::vector<Orders> result;
  for (std::size_t k = 0; k < methods.size(); ++k) {
    const MethodResult& a = l1.methods[k];
    const MethodResult& b = l2.methods[k];
    result.push_back({observed_order(a.convective.e2, b.convective.e2, l1.h, l2.h),
                      observed_order(a.laplacian.e2, b.laplacian.e2, l1.h, l2.h), b.convective.e2,
                      b.laplacian.e2});
    EXPECT_EQ(b.report.fallback_nodes, 0) << to_string(methods[k]);
  }
  return result;
}

}  // namespace

// Thesis Fig. 4.5, irregular meshes: PPR and FFC ≈ 2 for u·∇u (2.07 FFC, 1.93 PPR), Laplacian > 1
// for both; the standard method better than first order. Measured 12 → 24: standard 1.45,
// ppr 2.12, ffc 2.21 (convective); ppr 1.25, ffc 1.83 (Laplacian).
TEST(RecoveryConvergence, IrregularMeshesSines) {
  const auto o = orders(MeshFamily::irregular, TestField::sines, 12, 24,
                        {Method::standard, Method::ppr, Method::ffc});
  EXPECT_GE(o[0].convective, 0.9);
  EXPECT_GE(o[1].convective, 1.8);
  EXPECT_GE(o[2].convective, 1.8);
  EXPECT_GT(o[1].laplacian, 1.0);
  EXPECT_GT(o[2].laplacian, 1.0);
}

// Thesis Fig. 4.6 (Ethier field): the same picture on irregular meshes.
TEST(RecoveryConvergence, IrregularMeshesEthier) {
  const auto o = orders(MeshFamily::irregular, TestField::ethier_steinman, 12, 24,
                        {Method::standard, Method::ppr, Method::ffc});
  EXPECT_GE(o[0].convective, 0.9);
  EXPECT_GE(o[1].convective, 1.8);
  EXPECT_GE(o[2].convective, 1.8);
  EXPECT_GT(o[1].laplacian, 1.0);
}

// Thesis: on regular meshes the consistent L² projection superconverges for the sines field
// ("much better accuracy for the regular meshes ... surpasses PPR and FFC"), but only first order
// on irregular meshes. Measured: l2 2.87 (regular conformal 8 → 16), 1.12 (irregular 12 → 24).
TEST(RecoveryConvergence, ConsistentL2SuperconvergesOnRegularMeshes) {
  const auto regular =
      orders(MeshFamily::regular_conformal, TestField::sines, 8, 16, {Method::l2, Method::ppr});
  EXPECT_GE(regular[0].convective, 2.5);
  EXPECT_LT(regular[0].convective_fine, regular[1].convective_fine);  // more accurate than PPR
  const auto irregular = orders(MeshFamily::irregular, TestField::sines, 12, 24, {Method::l2});
  EXPECT_LT(irregular[0].convective, 1.5);
}

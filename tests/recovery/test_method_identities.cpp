// Each method solves the equations it is defined by, checked by an independent element or edge
// loop in the test: standard = lumped L² projection (thesis Eq. 4.72–4.75), l2 satisfies the
// Galerkin equations M G = ∫ N_a ∇u_h (Eq. 4.70), ffc satisfies the stabilized edge equations
// (Eq. 4.88–4.90) — for a non-polynomial field, where the methods differ.
#include <gtest/gtest.h>

#include <cmath>

#include "recovery/recovery.hpp"
#include "recovery/test_fields.hpp"
#include "recovery/velocity_derivatives.hpp"
#include "recovery_test_support.hpp"

using namespace riley;
using namespace riley::recovery;

namespace {

const mesh::Mesh& irregular_mesh() {
  static const mesh::Mesh m = support::study_mesh(MeshFamily::irregular, 6);
  return m;
}

std::vector<double> ethier_velocity(const mesh::Mesh& m) {
  return evaluate_at_nodes(TestField::ethier_steinman, m.coordinates).velocity;
}

Vec3 element_gradient(const mesh::Mesh& m, mesh::Index e, const std::vector<double>& u,
                      int component) {
  Vec3 g = Vec3::Zero();
  for (int k = 0; k < 4; ++k)
    g += u[3 * m.element_nodes(e)[k] + component] * m.shape_gradient(e, k);
  return g;
}

}  // namespace

TEST(RecoveryIdentities, StandardIsTheLumpedL2Projection) {
  const mesh::Mesh& m = irregular_mesh();
  const std::vector<double> u = ethier_velocity(m);
  std::vector<double> gradient(9 * static_cast<std::size_t>(m.node_count()));
  make_recovery(Method::standard, m)->gradient(u, 3, gradient);
  // Lumped projection: (Σ_e ∫N_a) G_a = Σ_e ∫ N_a ∇u_h, with ∫_e N_a = |Ω_e|/4.
  std::vector<double> lumped(m.node_count(), 0.0),
      rhs(9 * static_cast<std::size_t>(m.node_count()), 0.0);
  for (mesh::Index e = 0; e < m.element_count(); ++e) {
    for (const mesh::Index a : m.element_nodes(e)) {
      lumped[a] += m.element_volumes[e] / 4;
      for (int i = 0; i < 3; ++i) {
        const Vec3 g = element_gradient(m, e, u, i);
        for (int j = 0; j < 3; ++j) rhs[9 * a + 3 * i + j] += m.element_volumes[e] / 4 * g[j];
      }
    }
  }
  double error = 0.0, scale = 0.0;
  for (mesh::Index a = 0; a < m.node_count(); ++a) {
    for (int k = 0; k < 9; ++k) {
      error = std::max(error, std::abs(gradient[9 * a + k] - rhs[9 * a + k] / lumped[a]));
      scale = std::max(scale, std::abs(gradient[9 * a + k]));
    }
  }
  EXPECT_LT(error, 1e-13 * scale);  // the same sums in another order: round-off only
}

TEST(RecoveryIdentities, ConsistentL2SolvesTheGalerkinEquations) {
  const mesh::Mesh& m = irregular_mesh();
  const std::vector<double> u = ethier_velocity(m);
  std::vector<double> gradient(9 * static_cast<std::size_t>(m.node_count()));
  make_recovery(Method::l2, m)->gradient(u, 3, gradient);
  // Residual r_a = Σ_e [Σ_b ∫_e N_a N_b G_b − ∫_e N_a ∇u_h], ∫_e N_a N_b = |Ω_e|(1 + δ_ab)/20.
  std::vector<double> residual(9 * static_cast<std::size_t>(m.node_count()), 0.0), rhs = residual;
  for (mesh::Index e = 0; e < m.element_count(); ++e) {
    const auto nodes = m.element_nodes(e);
    const double v = m.element_volumes[e];
    for (int i = 0; i < 3; ++i) {
      const Vec3 g = element_gradient(m, e, u, i);
      for (int p = 0; p < 4; ++p) {
        for (int j = 0; j < 3; ++j) {
          double mass_times_g = 0.0;
          for (int q = 0; q < 4; ++q)
            mass_times_g += v * (p == q ? 2.0 : 1.0) / 20 * gradient[9 * nodes[q] + 3 * i + j];
          residual[9 * nodes[p] + 3 * i + j] += mass_times_g - v / 4 * g[j];
          rhs[9 * nodes[p] + 3 * i + j] += v / 4 * g[j];
        }
      }
    }
  }
  double r2 = 0.0, b2 = 0.0;
  for (std::size_t k = 0; k < residual.size(); ++k)
    r2 += residual[k] * residual[k], b2 += rhs[k] * rhs[k];
  // CG stops at ‖r‖ ≤ 1e-10 ‖b‖ per solve (default tolerance).
  EXPECT_LT(std::sqrt(r2 / b2), 1e-9);
}

TEST(RecoveryIdentities, FfcSolvesTheStabilizedEdgeEquations) {
  const mesh::Mesh& m = irregular_mesh();
  const std::vector<double> u = ethier_velocity(m);
  RecoveryOptions options;
  std::vector<double> gradient(9 * static_cast<std::size_t>(m.node_count()));
  make_recovery(Method::ffc, m, options)->gradient(u, 3, gradient);
  const double epsilon = options.ffc.epsilon;
  double r2 = 0.0, f2 = 0.0;
  for (int c = 0; c < 3; ++c) {
    std::vector<Vec3> residual(m.node_count(), Vec3::Zero()), rhs(m.node_count(), Vec3::Zero());
    for (mesh::Index k = 0; k < m.edge_count(); ++k) {
      const mesh::Index a = m.edges[2 * k], b = m.edges[2 * k + 1];
      const Vec3 edge = m.node(b) - m.node(a);
      const double length = edge.norm();
      const Vec3 l = edge / length;
      const Vec3 Ga(gradient[9 * a + 3 * c], gradient[9 * a + 3 * c + 1],
                    gradient[9 * a + 3 * c + 2]);
      const Vec3 Gb(gradient[9 * b + 3 * c], gradient[9 * b + 3 * c + 1],
                    gradient[9 * b + 3 * c + 2]);
      // Eq. (4.88): l lᵀ (G_a + G_b) = 2 (u_b − u_a)/L l, to both nodes; Eq. (4.89): + ε L S_ab.
      const Vec3 f = 2.0 * (u[3 * b + c] - u[3 * a + c]) / length * l;
      const Vec3 lhs = l * l.dot(Ga + Gb);
      residual[a] += lhs + epsilon * length * (Ga - Gb) - f;
      residual[b] += lhs + epsilon * length * (Gb - Ga) - f;
      rhs[a] += f;
      rhs[b] += f;
    }
    for (mesh::Index a = 0; a < m.node_count(); ++a)
      r2 += residual[a].squaredNorm(), f2 += rhs[a].squaredNorm();
  }
  EXPECT_LT(std::sqrt(r2 / f2), 1e-9);  // CG tolerance 1e-10 per component
}

TEST(RecoveryIdentities, VorticityAndMaterialDerivative) {
  // Solid-body rotation u = Ω × x: ∇u is the skew matrix of Ω (exact for every method), ∇×u = 2Ω,
  // u·∇u = Ω × (Ω × x) (centripetal), and with u^n = 0.5 u^{n+1}, Du/Dt = 0.5 u/Δt + u·∇u.
  const mesh::Mesh& m = irregular_mesh();
  const Vec3 omega(0.3, -0.2, 0.5);
  const std::vector<double> u =
      support::nodal_field(m, [&](const Vec3& x) { return Vec3(omega.cross(x)); });
  std::vector<double> previous(u.size());
  for (std::size_t k = 0; k < u.size(); ++k) previous[k] = 0.5 * u[k];
  auto recovery = make_recovery(Method::standard, m);
  const VelocityDerivatives d =
      recover_velocity_derivatives(*recovery, u, false, PreviousVelocity{previous, 0.1});
  EXPECT_TRUE(d.laplacian.empty());
  for (mesh::Index a = 0; a < m.node_count(); ++a) {
    const Vec3 x = m.node(a);
    const Vec3 w(d.vorticity[3 * a], d.vorticity[3 * a + 1], d.vorticity[3 * a + 2]);
    const Vec3 conv(d.convective[3 * a], d.convective[3 * a + 1], d.convective[3 * a + 2]);
    const Vec3 material(d.material[3 * a], d.material[3 * a + 1], d.material[3 * a + 2]);
    const Vec3 ua = omega.cross(x);
    ASSERT_LT((w - 2 * omega).norm(), 1e-12);
    ASSERT_LT((conv - omega.cross(ua)).norm(), 1e-12);
    ASSERT_LT((material - (0.5 * ua / 0.1 + omega.cross(ua))).norm(), 1e-11);
  }
}

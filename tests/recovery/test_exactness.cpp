// Polynomial exactness (the consistency of every method): all methods reproduce the gradient of a
// linear field (and a zero Laplacian) at every node, boundary nodes included; ppr reproduces the
// gradient and the Laplacian of a quadratic. Meshes: irregular (gmsh), jittered Kuhn cubes,
// non-conforming five-tetrahedra cubes, and a jittered 2D mesh.
#include <gtest/gtest.h>

#include <random>

#include "recovery/recovery.hpp"
#include "recovery_test_support.hpp"

using namespace riley;
using namespace riley::recovery;
using riley::recovery::support::nodal_field;

namespace {

struct NamedMesh {
  std::string name;
  mesh::Mesh mesh;
};

std::vector<NamedMesh> exactness_meshes() {
  std::vector<NamedMesh> meshes;
  meshes.push_back({"irregular", support::study_mesh(MeshFamily::irregular, 6)});
  mesh::BoxSpec kuhn;
  kuhn.cells = {6, 5, 4};
  kuhn.upper = Vec3(4, 4, 4);
  kuhn.jitter = 0.2;
  meshes.push_back({"jittered kuhn", mesh::make_box_mesh(kuhn)});
  meshes.push_back(
      {"regular non-conformal", support::study_mesh(MeshFamily::regular_nonconformal, 5)});
  mesh::BoxSpec square;
  square.cells = {12, 10, 0};
  square.split = mesh::BoxSplit::alternating_diagonal;
  square.jitter = 0.2;
  meshes.push_back({"2D jittered", mesh::make_box_mesh(square)});
  return meshes;
}

const std::vector<NamedMesh>& meshes() {
  static const std::vector<NamedMesh> all = exactness_meshes();
  return all;
}

// A random affine velocity u = u0 + A x (A with a zero third column and row in 2D).
struct AffineField {
  Vec3 u0;
  Mat3 A;
};
AffineField random_affine(int dimension, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  AffineField f;
  for (int i = 0; i < 3; ++i) {
    f.u0[i] = u(random);
    for (int j = 0; j < 3; ++j) f.A(i, j) = u(random);
  }
  if (dimension == 2) {
    f.A.row(2).setZero();
    f.A.col(2).setZero();
    f.u0[2] = 0.0;
  }
  return f;
}

RecoveryOptions tight_options() {
  RecoveryOptions options;
  // Exactness is checked to ~1e-9: solve the global systems to a relative residual of 1e-13
  // (the FFC matrix of a regular mesh has a condition number ~1/ε = 1e6, the mass matrix ~10).
  options.solver.tolerance = 1e-13;
  return options;
}

}  // namespace

TEST(RecoveryExactness, EveryMethodReproducesLinearFields) {
  for (const NamedMesh& named : meshes()) {
    const mesh::Mesh& m = named.mesh;
    const AffineField f = random_affine(m.dimension, 17);
    const std::vector<double> u =
        nodal_field(m, [&](const Vec3& x) { return Vec3(f.u0 + f.A * x); });
    const double h = m.element_sizes[0];
    for (const MethodInfo& info : recovery_methods()) {
      auto recovery = make_recovery(info.method, m, tight_options());
      std::vector<double> gradient(9 * static_cast<std::size_t>(m.node_count()));
      std::vector<double> laplacian(3 * static_cast<std::size_t>(m.node_count()));
      recovery->gradient(u, 3, gradient);
      recovery->laplacian(u, gradient, 3, laplacian);
      double gradient_error = 0.0, laplacian_error = 0.0;
      for (mesh::Index a = 0; a < m.node_count(); ++a) {
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j)
            gradient_error =
                std::max(gradient_error, std::abs(gradient[9 * a + 3 * i + j] - f.A(i, j)));
          laplacian_error = std::max(laplacian_error, std::abs(laplacian[3 * a + i]));
        }
      }
      // Stencils (standard, ppr): round-off ~ ε · (L/h) · |A| · (terms), measured ≤ 2e-13 · |A|,
      // allowed 1e-11. CG (l2, ffc; tolerance 1e-13) leaves an error ≲ κ · 1e-13; measured
      // ≤ 4e-12 · |A| (ffc), allowed 1e-9. The Laplacian is a derivative of that error: / h
      // (measured ≤ 2e-10 · |A| / h, allowed 10 × the gradient tolerance / h).
      const double tolerance =
          info.method == Method::standard || info.method == Method::ppr ? 1e-11 : 1e-9;
      EXPECT_LT(gradient_error, tolerance * f.A.norm()) << named.name << " / " << info.name;
      EXPECT_LT(laplacian_error, 10 * tolerance * f.A.norm() / h)
          << named.name << " / " << info.name;
      if (info.method == Method::ppr) {
        EXPECT_EQ(recovery->report().fallback_nodes, 0) << named.name;
      }
    }
  }
}

TEST(RecoveryExactness, PprReproducesQuadratics) {
  for (const NamedMesh& named : meshes()) {
    const mesh::Mesh& m = named.mesh;
    const int d = m.dimension;
    std::mt19937_64 random(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // u_i(x) = c_i + b_i·x + xᵀ Q_i x, Q_i symmetric: ∇u_i = b_i + 2 Q_i x, Δu_i = 2 tr Q_i.
    std::array<Mat3, 3> Q;
    Mat3 B;
    Vec3 c;
    for (int i = 0; i < 3; ++i) {
      Mat3 q;
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) q(r, s) = u(random);
      Q[i] = 0.5 * (q + q.transpose());
      c[i] = u(random);
      for (int j = 0; j < 3; ++j) B(i, j) = u(random);
      if (d == 2) {
        Q[i].row(2).setZero();
        Q[i].col(2).setZero();
        B(i, 2) = 0.0;
      }
    }
    const std::vector<double> values = nodal_field(m, [&](const Vec3& x) {
      Vec3 v;
      for (int i = 0; i < 3; ++i) v[i] = c[i] + B.row(i).dot(x) + x.dot(Q[i] * x);
      return v;
    });
    auto recovery = make_recovery(Method::ppr, m);
    ASSERT_EQ(recovery->report().fallback_nodes, 0) << named.name;
    std::vector<double> gradient(9 * static_cast<std::size_t>(m.node_count()));
    std::vector<double> laplacian(3 * static_cast<std::size_t>(m.node_count()));
    recovery->gradient(values, 3, gradient);
    recovery->laplacian(values, gradient, 3, laplacian);
    double gradient_error = 0.0, laplacian_error = 0.0, scale = 0.0;
    for (mesh::Index a = 0; a < m.node_count(); ++a) {
      const Vec3 x = m.node(a);
      for (int i = 0; i < 3; ++i) {
        const Vec3 exact = B.row(i).transpose() + 2.0 * Q[i] * x;
        scale = std::max(scale, exact.norm());
        for (int j = 0; j < 3; ++j)
          gradient_error =
              std::max(gradient_error, std::abs(gradient[9 * a + 3 * i + j] - exact[j]));
        laplacian_error =
            std::max(laplacian_error, std::abs(laplacian[3 * a + i] - 2.0 * Q[i].trace()));
      }
    }
    // Fits with κ(Â) ≤ 50 amplify the round-off of values ~|Q| L² ≈ 16: ~50 · 1e-16 · 16 / h for
    // gradients and / h² for Laplacians; measured ≤ 8e-13 and 4e-12: 1e-10 and 1e-9 allowed.
    EXPECT_LT(gradient_error, 1e-10 * scale) << named.name;
    EXPECT_LT(laplacian_error, 1e-9) << named.name;
  }
}

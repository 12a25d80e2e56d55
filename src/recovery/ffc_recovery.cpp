// GCC 12 with -march=native (AVX-512) at -O1 (the sanitizer build) reports -Wuninitialized for
// the deliberately undefined pass-through operand of _mm512_unpack{lo,hi}_pd when it inlines
// Eigen's packet transpose (a known false positive); it is silenced for this file only.
#pragma GCC diagnostic ignored "-Wuninitialized"

#include "recovery/ffc_recovery.hpp"

#include <vector>

namespace riley::recovery {

SparseMatrix ffc_matrix(const mesh::Mesh& mesh, double epsilon) {
  const int d = mesh.dimension;
  const auto& graph = mesh.node_neighbours;
  const Index n = mesh.node_count();
  // Row (a, i) holds the d entries (b, j) of every node b in a's graph row, in order.
  std::vector<Index> offsets(static_cast<std::size_t>(d) * n + 1, 0);
  for (Index a = 0; a < n; ++a) {
    const Index row_length = d * static_cast<Index>(graph.row(a).size());
    for (int i = 0; i < d; ++i) offsets[d * a + i + 1] = row_length;
  }
  for (std::size_t r = 0; r + 1 < offsets.size(); ++r) offsets[r + 1] += offsets[r];
  std::vector<Index> columns(static_cast<std::size_t>(offsets.back()));
  std::vector<double> values(columns.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < n; ++a) {
    const auto row = graph.row(a);
    const Vec3 xa = mesh.node(a);
    std::size_t self = 0;
    for (std::size_t k = 0; k < row.size(); ++k) {
      if (row[k] == a) self = k;
    }
    for (std::size_t k = 0; k < row.size(); ++k) {
      const Index b = row[k];
      for (int i = 0; i < d; ++i) {
        for (int j = 0; j < d; ++j) columns[offsets[d * a + i] + d * k + j] = d * b + j;
      }
      if (b == a) continue;
      const Vec3 edge = mesh.node(b) - xa;
      const double length = edge.norm();
      const double l[3] = {edge[0] / length, edge[1] / length, edge[2] / length};  // unit l_ab
      const double stabilization = epsilon * length;  // ε h with h = L_ab
      for (int i = 0; i < d; ++i) {
        for (int j = 0; j < d; ++j) {
          const double llt = l[i] * l[j];
          const double identity = i == j ? stabilization : 0.0;
          values[offsets[d * a + i] + d * k + j] += llt - identity;     // block (a, b)
          values[offsets[d * a + i] + d * self + j] += llt + identity;  // block (a, a)
        }
      }
    }
  }
  return csr_to_eigen(d * n, offsets, columns, values);
}

namespace {

NodalStencil ffc_rhs_stencil(const mesh::Mesh& mesh) {
  NodalStencil s;
  s.rows_per_node = 3;
  s.offsets = mesh.node_neighbours.offsets;
  s.columns = mesh.node_neighbours.items;
  s.weights.assign(3 * s.columns.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < mesh.node_count(); ++a) {
    Index self = -1;
    Vec3 sum = Vec3::Zero();
    for (Index k = s.offsets[a]; k < s.offsets[a + 1]; ++k) {
      const Index b = s.columns[k];
      if (b == a) {
        self = k;
        continue;
      }
      const Vec3 edge = mesh.node(b) - mesh.node(a);
      const double length2 = edge.squaredNorm();
      const Vec3 w = 2.0 * edge / length2;  // 2 l_ab / L_ab
      for (int j = 0; j < 3; ++j) s.weights[3 * static_cast<std::size_t>(k) + j] = w[j];
      sum += w;
    }
    for (int j = 0; j < 3; ++j) s.weights[3 * static_cast<std::size_t>(self) + j] = -sum[j];
  }
  return s;
}

}  // namespace

FfcRecovery::FfcRecovery(const mesh::Mesh& mesh, const FfcOptions& options,
                         const SolverOptions& solver)
    : Recovery(mesh),
      rhs_(ffc_rhs_stencil(mesh)),
      solver_(ffc_matrix(mesh, options.epsilon), solver, options.preconditioner) {}

void FfcRecovery::gradient(std::span<const double> values, int components, std::span<double> out) {
  const Index n = mesh().node_count();
  const int d = mesh().dimension;
  std::vector<double> rhs(3 * static_cast<std::size_t>(components) * n);
  rhs_.apply(values, components, rhs, 0, 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(d) * n);
  Eigen::VectorXd x(static_cast<Eigen::Index>(d) * n);
  for (int c = 0; c < components; ++c) {
    for (Index a = 0; a < n; ++a) {
      for (int i = 0; i < d; ++i)
        b[d * a + i] = rhs[3 * (static_cast<std::size_t>(components) * a + c) + i];
    }
    solver_.solve(b, x);
    for (Index a = 0; a < n; ++a) {
      double* g = out.data() + 3 * (static_cast<std::size_t>(components) * a + c);
      for (int i = 0; i < 3; ++i) g[i] = i < d ? x[d * a + i] : 0.0;
    }
  }
}

RecoveryReport FfcRecovery::report() const {
  RecoveryReport r;
  r.method = Method::ffc;
  r.nodes = mesh().node_count();
  r.solves = solver_.solves();
  r.max_iterations = solver_.max_iterations();
  r.max_relative_residual = solver_.max_residual();
  r.memory_bytes = rhs_.memory_bytes() + solver_.memory_bytes();
  return r;
}

}  // namespace riley::recovery

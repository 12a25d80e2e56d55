#include "recovery/l2_recovery.hpp"

#include <algorithm>

#include "recovery/standard_recovery.hpp"

namespace riley::recovery {

SparseMatrix consistent_mass_matrix(const mesh::Mesh& mesh) {
  const auto& pattern = mesh.node_neighbours;
  std::vector<double> values(pattern.items.size(), 0.0);
  const int per_element = mesh.nodes_per_element();
  const double d = mesh.dimension;
  const double scale = 1.0 / ((d + 1) * (d + 2));
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < mesh.node_count(); ++a) {
    const auto row = pattern.row(a);
    for (const Index e : mesh.node_elements.row(a)) {
      const auto nodes = mesh.element_nodes(e);
      for (int k = 0; k < per_element; ++k) {
        const auto position = std::lower_bound(row.begin(), row.end(), nodes[k]) - row.begin();
        values[pattern.offsets[a] + position] +=
            mesh.element_volumes[e] * scale * (nodes[k] == a ? 2.0 : 1.0);
      }
    }
  }
  return csr_to_eigen(mesh.node_count(), pattern.offsets, pattern.items, values);
}

L2Recovery::L2Recovery(const mesh::Mesh& mesh, const SolverOptions& options)
    : Recovery(mesh),
      standard_(standard_gradient_stencil(mesh)),
      lumped_mass_(mesh::nodal_volumes(mesh)),
      solver_(consistent_mass_matrix(mesh), options, Preconditioner::jacobi) {
  for (double& m : lumped_mass_) m /= mesh.dimension + 1;
}

void L2Recovery::solve_interleaved(std::span<const double> rhs, int count, std::span<double> out) {
  const Index n = mesh().node_count();
  Eigen::VectorXd b(n);
  Eigen::VectorXd x(n);
  for (int k = 0; k < count; ++k) {
    for (Index a = 0; a < n; ++a) b[a] = rhs[static_cast<std::size_t>(count) * a + k];
    solver_.solve(b, x);
    for (Index a = 0; a < n; ++a) out[static_cast<std::size_t>(count) * a + k] = x[a];
  }
}

void L2Recovery::gradient(std::span<const double> values, int components, std::span<double> out) {
  const int count = 3 * components;
  std::vector<double> rhs(out.size());
  standard_.apply(values, components, rhs, 0, 3);
  const Index n = mesh().node_count();
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < n; ++a) {
    for (int k = 0; k < count; ++k) rhs[static_cast<std::size_t>(count) * a + k] *= lumped_mass_[a];
  }
  // In 2D the z derivatives have a zero right-hand side: CgSolver returns zero without iterating.
  solve_interleaved(rhs, count, out);
}

void L2Recovery::laplacian(std::span<const double>, std::span<const double> gradient,
                           int components, std::span<double> out) {
  std::vector<double> rhs(out.size());
  standard_divergence(standard_, gradient, components, rhs);
  const Index n = mesh().node_count();
  for (Index a = 0; a < n; ++a) {
    for (int c = 0; c < components; ++c)
      rhs[static_cast<std::size_t>(components) * a + c] *= lumped_mass_[a];
  }
  solve_interleaved(rhs, components, out);
}

RecoveryReport L2Recovery::report() const {
  RecoveryReport r;
  r.method = Method::l2;
  r.nodes = mesh().node_count();
  r.solves = solver_.solves();
  r.max_iterations = solver_.max_iterations();
  r.max_relative_residual = solver_.max_residual();
  r.memory_bytes =
      standard_.memory_bytes() + lumped_mass_.capacity() * sizeof(double) + solver_.memory_bytes();
  return r;
}

}  // namespace riley::recovery

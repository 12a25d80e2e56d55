#include "fem/l2_projection.hpp"

#include <cmath>

#include "core/error.hpp"

namespace riley::fem {

L2Projection::L2Projection(const mesh::Mesh& mesh, ProjectionMass mass)
    : mass_(mass), pattern_(mesh.node_neighbours, 1), matrix_(pattern_) {
  const int n = mesh.nodes_per_element();
  const std::size_t nodes = static_cast<std::size_t>(mesh.node_count());
  lumped_.assign(nodes, 0.0);
  diagonal_.assign(nodes, 0.0);
  const ElementPositions positions(pattern_, mesh.elements, n);
  // M_ab = |K| (1 + δ_ab) / ((d + 1)(d + 2)) on a simplex of dimension d.
  const double denominator = static_cast<double>(n * (n + 1));
  std::vector<double> local(static_cast<std::size_t>(n * n));
  for (mesh::Index e = 0; e < mesh.element_count(); ++e) {
    const double v = mesh.element_volumes[e];
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) local[a * n + b] = v * (a == b ? 2.0 : 1.0) / denominator;
    }
    matrix_.add_element(mesh.element_nodes(e), positions.of(e), local.data());
    for (const auto node : mesh.element_nodes(e)) lumped_[node] += v / n;
  }
  for (std::size_t node = 0; node < nodes; ++node) {
    const auto columns = matrix_.row_columns(static_cast<Index>(node));
    const auto values = matrix_.row_values(static_cast<Index>(node));
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (columns[k] == static_cast<Index>(node)) diagonal_[node] = values[k];
    }
  }
}

int L2Projection::project(std::span<const double> load, std::span<double> values, int components,
                          double relative_tolerance) const {
  const std::size_t nodes = lumped_.size();
  if (mass_ == ProjectionMass::lumped) {
    for (std::size_t node = 0; node < nodes; ++node) {
      for (int c = 0; c < components; ++c) {
        values[node * components + c] = load[node * components + c] / lumped_[node];
      }
    }
    return 0;
  }
  // One preconditioned CG per component (they share the matrix).
  int total_iterations = 0;
  std::vector<double> x(nodes), b(nodes), r(nodes), z(nodes), p(nodes), q(nodes);
  for (int c = 0; c < components; ++c) {
    double b_norm = 0.0;
    for (std::size_t i = 0; i < nodes; ++i) {
      b[i] = load[i * components + c];
      x[i] = values[i * components + c];
      b_norm += b[i] * b[i];
    }
    b_norm = std::sqrt(b_norm);
    if (b_norm == 0.0) {
      for (std::size_t i = 0; i < nodes; ++i) values[i * components + c] = 0.0;
      continue;
    }
    matrix_.multiply(x, q);
    double rz = 0.0;
    for (std::size_t i = 0; i < nodes; ++i) {
      r[i] = b[i] - q[i];
      z[i] = r[i] / diagonal_[i];
      p[i] = z[i];
      rz += r[i] * z[i];
    }
    for (int it = 0; it < 500; ++it) {
      double r_norm = 0.0;
      for (std::size_t i = 0; i < nodes; ++i) r_norm += r[i] * r[i];
      if (std::sqrt(r_norm) <= relative_tolerance * b_norm) break;
      matrix_.multiply(p, q);
      double pq = 0.0;
      for (std::size_t i = 0; i < nodes; ++i) pq += p[i] * q[i];
      const double alpha = rz / pq;
      double rz_new = 0.0;
      for (std::size_t i = 0; i < nodes; ++i) {
        x[i] += alpha * p[i];
        r[i] -= alpha * q[i];
        z[i] = r[i] / diagonal_[i];
        rz_new += r[i] * z[i];
      }
      const double beta = rz_new / rz;
      rz = rz_new;
      for (std::size_t i = 0; i < nodes; ++i) p[i] = z[i] + beta * p[i];
      ++total_iterations;
    }
    for (std::size_t i = 0; i < nodes; ++i) values[i * components + c] = x[i];
  }
  return total_iterations;
}

}  // namespace riley::fem

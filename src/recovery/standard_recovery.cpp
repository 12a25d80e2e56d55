#include "recovery/standard_recovery.hpp"

#include <algorithm>

namespace riley::recovery {

NodalStencil standard_gradient_stencil(const mesh::Mesh& mesh) {
  NodalStencil s;
  s.rows_per_node = 3;
  s.offsets = mesh.node_neighbours.offsets;
  s.columns = mesh.node_neighbours.items;
  s.weights.assign(3 * s.columns.size(), 0.0);
  const int per_element = mesh.nodes_per_element();
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < mesh.node_count(); ++a) {
    const auto row = mesh.node_neighbours.row(a);
    double nodal_volume = 0.0;
    for (const Index e : mesh.node_elements.row(a)) {
      const double volume = mesh.element_volumes[e];
      nodal_volume += volume;
      const auto nodes = mesh.element_nodes(e);
      for (int k = 0; k < per_element; ++k) {
        const auto position = std::lower_bound(row.begin(), row.end(), nodes[k]) - row.begin();
        double* w = s.weights.data() + 3 * (static_cast<std::size_t>(s.offsets[a]) + position);
        const Vec3 g = mesh.shape_gradient(e, k);
        for (int j = 0; j < 3; ++j) w[j] += volume * g[j];
      }
    }
    for (Index k = s.offsets[a]; k < s.offsets[a + 1]; ++k) {
      for (int j = 0; j < 3; ++j) s.weights[3 * static_cast<std::size_t>(k) + j] /= nodal_volume;
    }
  }
  return s;
}

StandardRecovery::StandardRecovery(const mesh::Mesh& mesh)
    : Recovery(mesh), stencil_(standard_gradient_stencil(mesh)) {}

void StandardRecovery::gradient(std::span<const double> values, int components,
                                std::span<double> out) {
  stencil_.apply(values, components, out, 0, 3);
}

void StandardRecovery::laplacian(std::span<const double>, std::span<const double> gradient,
                                 int components, std::span<double> out) {
  standard_divergence(stencil_, gradient, components, out);
}

void standard_divergence_at(const NodalStencil& stencil, Index a, std::span<const double> gradient,
                            int components, std::span<double> out) {
  for (int c = 0; c < components; ++c) {
    double divergence = 0.0;
    for (Index k = stencil.offsets[a]; k < stencil.offsets[a + 1]; ++k) {
      const double* w =
          stencil.weights.data() + static_cast<std::size_t>(stencil.rows_per_node) * k;
      const double* g =
          gradient.data() + 3 * (static_cast<std::size_t>(components) * stencil.columns[k] + c);
      divergence += w[0] * g[0] + w[1] * g[1] + w[2] * g[2];
    }
    out[static_cast<std::size_t>(components) * a + c] = divergence;
  }
}

void standard_divergence(const NodalStencil& stencil, std::span<const double> gradient,
                         int components, std::span<double> out) {
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < stencil.node_count(); ++a)
    standard_divergence_at(stencil, a, gradient, components, out);
}

RecoveryReport StandardRecovery::report() const {
  RecoveryReport r;
  r.method = Method::standard;
  r.nodes = mesh().node_count();
  r.memory_bytes = stencil_.memory_bytes();
  return r;
}

}  // namespace riley::recovery

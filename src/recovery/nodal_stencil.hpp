#pragma once
// A linear nodal operator stored like a sparse matrix with small vector entries:
//   out[row r of node a] = Σ_k weights[R·k + r] · values[columns[k]]   for k in row a,
// R = rows_per_node (3 for a gradient, 4 for gradient + Laplacian). Applied to several fields at
// once (node-major layout), in parallel over nodes, without atomics.
#include <span>
#include <vector>

#include "mesh/mesh.hpp"

namespace riley::recovery {

using mesh::Index;

struct NodalStencil {
  int rows_per_node = 3;
  std::vector<Index> offsets;   // node count + 1
  std::vector<Index> columns;   // the nodes each row reads
  std::vector<double> weights;  // rows_per_node per column entry

  Index node_count() const { return static_cast<Index>(offsets.size()) - 1; }
  std::size_t memory_bytes() const {
    return offsets.capacity() * sizeof(Index) + columns.capacity() * sizeof(Index) +
           weights.capacity() * sizeof(double);
  }

  // out[n_r · (components · a + c) + r] = Σ_k w[R k + first_row + r] values[components · columns[k]
  // + c] for r < n_r = rows_used (first_row + rows_used ≤ rows_per_node).
  void apply(std::span<const double> values, int components, std::span<double> out, int first_row,
             int rows_used) const;
};

}  // namespace riley::recovery

#include "fem/sparse_matrix.hpp"
#include "fem/parallel.hpp"

#include <algorithm>
#include <stdexcept>

namespace riley::fem {

BlockPattern::BlockPattern(const mesh::CsrList& node_graph, int block)
    : block_(block),
      node_count_(node_graph.rows()),
      graph_offsets_(node_graph.offsets),
      graph_items_(node_graph.items) {
  const std::size_t b = static_cast<std::size_t>(block);
  const std::size_t total = b * b * graph_items_.size();
  if (total > static_cast<std::size_t>(INT32_MAX)) {
    throw std::length_error("BlockPattern: more than 2^31 nonzeros (32-bit CSR indices)");
  }
  row_offsets_.resize(static_cast<std::size_t>(node_count_) * b + 1);
  columns_.resize(total);
  row_offsets_[0] = 0;
  for (Index r = 0; r < node_count_; ++r) {
    const Index begin = graph_offsets_[r], end = graph_offsets_[r + 1];
    const Index deg = end - begin;
    for (int i = 0; i < block; ++i) {
      const std::size_t row = static_cast<std::size_t>(r) * b + i;
      const std::size_t start = b * b * static_cast<std::size_t>(begin) + i * b * deg;
      row_offsets_[row + 1] = static_cast<Index>(start + b * deg);
      for (Index k = 0; k < deg; ++k) {
        const Index c = graph_items_[begin + k];
        for (int j = 0; j < block; ++j) {
          columns_[start + b * k + j] = static_cast<Index>(static_cast<std::size_t>(c) * b + j);
        }
      }
    }
  }
}

Index BlockPattern::neighbour_index(Index r, Index c) const {
  const auto first = graph_items_.begin() + graph_offsets_[r];
  const auto last = graph_items_.begin() + graph_offsets_[r + 1];
  const auto it = std::lower_bound(first, last, c);
  if (it == last || *it != c) return -1;
  return static_cast<Index>(it - first);
}

ElementPositions::ElementPositions(const BlockPattern& pattern, std::span<const Index> elements,
                                   int nodes_per_element)
    : nodes_per_element_(nodes_per_element) {
  const std::size_t n = static_cast<std::size_t>(nodes_per_element);
  const std::size_t count = elements.size() / n;
  positions_.resize(count * n * n);
  bool missing = false;
#pragma omp parallel for schedule(static) reduction(|| : missing) if (count >= kParallelElements)
  for (std::size_t e = 0; e < count; ++e) {
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = 0; b < n; ++b) {
        const Index k = pattern.neighbour_index(elements[e * n + a], elements[e * n + b]);
        missing = missing || k < 0;
        positions_[(e * n + a) * n + b] = k;
      }
    }
  }
  if (missing)
    throw std::logic_error("ElementPositions: an element's node pair is not in the graph");
}

void BlockCsrMatrix::set_zero() {
  const std::size_t size = values_.size();
  double* v = values_.data();
#pragma omp parallel for schedule(static) if (size >= kParallelEntries)
  for (std::size_t k = 0; k < size; ++k) v[k] = 0.0;
}

void BlockCsrMatrix::add_element(std::span<const Index> nodes, std::span<const Index> positions,
                                 const double* element_matrix) {
  add_element_rows(nodes, positions, element_matrix, 0, pattern_->node_count());
}

void BlockCsrMatrix::add_element_rows(std::span<const Index> nodes,
                                      std::span<const Index> positions,
                                      const double* element_matrix, Index first_node,
                                      Index last_node) {
  const int n = static_cast<int>(nodes.size());
  const int b = pattern_->block();
  const int local_size = n * b;
  double* values = values_.data();
  for (int a = 0; a < n; ++a) {
    const Index r = nodes[a];
    if (r < first_node || r >= last_node) continue;
    for (int i = 0; i < b; ++i) {
      const double* local_row = element_matrix + (a * b + i) * local_size;
      for (int c = 0; c < n; ++c) {
        double* target = values + pattern_->entry(r, positions[a * n + c], i, 0);
        const double* source = local_row + c * b;
        for (int j = 0; j < b; ++j) target[j] += source[j];
      }
    }
  }
}

void BlockCsrMatrix::multiply(std::span<const double> x, std::span<double> y) const {
  const auto& offsets = pattern_->row_offsets();
  const auto& columns = pattern_->columns();
  const Index rows = pattern_->row_count();
  const double* v = values_.data();
#pragma omp parallel for schedule(static) if (values_.size() >= kParallelEntries)
  for (Index r = 0; r < rows; ++r) {
    double sum = 0.0;
    for (Index k = offsets[r]; k < offsets[r + 1]; ++k) sum += v[k] * x[columns[k]];
    y[r] = sum;
  }
}

std::span<const Index> BlockCsrMatrix::row_columns(Index dof) const {
  const auto& offsets = pattern_->row_offsets();
  return {pattern_->columns().data() + offsets[dof],
          static_cast<std::size_t>(offsets[dof + 1] - offsets[dof])};
}

std::span<double> BlockCsrMatrix::row_values(Index dof) {
  const auto& offsets = pattern_->row_offsets();
  return {values_.data() + offsets[dof], static_cast<std::size_t>(offsets[dof + 1] - offsets[dof])};
}

std::span<const double> BlockCsrMatrix::row_values(Index dof) const {
  const auto& offsets = pattern_->row_offsets();
  return {values_.data() + offsets[dof], static_cast<std::size_t>(offsets[dof + 1] - offsets[dof])};
}

void BlockCsrMatrix::set_identity_row(Index dof) {
  const auto cols = row_columns(dof);
  auto vals = row_values(dof);
  for (std::size_t k = 0; k < cols.size(); ++k) vals[k] = cols[k] == dof ? 1.0 : 0.0;
}

void BlockCsrMatrix::zero_constrained_columns(std::span<const std::uint8_t> constrained) {
  const auto& offsets = pattern_->row_offsets();
  const auto& columns = pattern_->columns();
  const Index rows = pattern_->row_count();
  double* v = values_.data();
#pragma omp parallel for schedule(static) if (values_.size() >= kParallelEntries)
  for (Index r = 0; r < rows; ++r) {
    for (Index k = offsets[r]; k < offsets[r + 1]; ++k) {
      if (columns[k] != r && constrained[columns[k]]) v[k] = 0.0;
    }
  }
}

}  // namespace riley::fem

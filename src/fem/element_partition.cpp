#include "fem/element_partition.hpp"

#include <omp.h>

#include <algorithm>

namespace riley::fem {

using mesh::Index;

ElementPartition::ElementPartition(const mesh::Mesh& mesh, int threads)
    : element_count_(mesh.element_count()) {
  threads = std::max(threads, 1);
  const Index nodes = mesh.node_count();
  const auto& node_elements = mesh.node_elements;
  // Split the nodes so that each range touches about the same number of (node, element) pairs.
  const double total = static_cast<double>(node_elements.items.size());
  node_begin_.assign(static_cast<std::size_t>(threads) + 1, nodes);
  node_begin_[0] = 0;
  int t = 1;
  for (Index node = 0; node < nodes && t < threads; ++node) {
    if (static_cast<double>(node_elements.offsets[node]) >= total * t / threads) {
      node_begin_[t++] = node;
    }
  }
  for (; t < threads; ++t) node_begin_[t] = nodes;
  element_offsets_.assign(static_cast<std::size_t>(threads) + 1, 0);
  std::vector<Index> last_owner(static_cast<std::size_t>(element_count_), -1);
  for (int owner = 0; owner < threads; ++owner) {
    std::vector<Index> mine;
    for (Index node = node_begin_[owner]; node < node_begin_[owner + 1]; ++node) {
      for (const Index e : node_elements.row(node)) {
        if (last_owner[e] != owner) {
          last_owner[e] = owner;
          mine.push_back(e);
        }
      }
    }
    std::sort(mine.begin(), mine.end());
    elements_.insert(elements_.end(), mine.begin(), mine.end());
    element_offsets_[owner + 1] = static_cast<Index>(elements_.size());
  }
}

double ElementPartition::duplication() const {
  return element_count_ == 0
             ? 1.0
             : static_cast<double>(elements_.size()) / static_cast<double>(element_count_);
}

int assembly_threads(Index elements) {
  // Below ~4000 elements an assembly takes well under a millisecond: not worth a thread team.
  return elements < 4000 ? 1 : omp_get_max_threads();
}

}  // namespace riley::fem

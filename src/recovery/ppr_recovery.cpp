#include "recovery/ppr_recovery.hpp"

#include <algorithm>
#include <cmath>

#include "recovery/ppr_fit.hpp"
#include "recovery/standard_recovery.hpp"

namespace riley::recovery {
namespace {

enum class CloudOutcome { fitted, fallback };

// Algorithm 4 for one node. `mark` is a per-thread scratch array of the mesh's size (all zero on
// entry and on exit). Returns the cloud and, when fitted, 4 weights per cloud node.
template <int Dimension>
CloudOutcome grow_cloud(const mesh::Mesh& mesh, Index a, const PprOptions& options,
                        std::vector<char>& mark, std::vector<Index>& cloud,
                        std::vector<double>& weights) {
  const Vec3 origin = mesh.node(a);
  struct Candidate {
    double distance2;
    Index node;
  };
  std::vector<Candidate> pending;  // candidates not yet in the cloud, closest last
  std::vector<Index> layer{a};     // the newest layer of nodes (the graph frontier)
  std::vector<Index> touched{a};
  std::vector<Vec3> offsets;
  mark[a] = 1;
  cloud.assign(1, a);
  offsets.assign(1, Vec3::Zero());

  // Adds the graph neighbours of the current layer as candidates (Eq. 4.80); false if none.
  auto expand = [&]() {
    std::vector<Index> next;
    for (const Index n : layer) {
      for (const Index m : mesh.node_neighbours.row(n)) {
        if (mark[m]) continue;
        mark[m] = 1;
        touched.push_back(m);
        next.push_back(m);
        pending.push_back({(mesh.node(m) - origin).squaredNorm(), m});
      }
    }
    layer = std::move(next);
    std::sort(pending.begin(), pending.end(), [](const Candidate& x, const Candidate& y) {
      return x.distance2 > y.distance2 || (x.distance2 == y.distance2 && x.node > y.node);
    });
    return !layer.empty();
  };

  constexpr int minimum = ppr_monomial_count(Dimension);
  CloudOutcome outcome = CloudOutcome::fallback;
  while (true) {
    if (static_cast<int>(cloud.size()) >= minimum &&
        ppr_fit<Dimension>(offsets, options.max_condition, options.test_tolerance, &weights)
            .accepted) {
      outcome = CloudOutcome::fitted;
      break;
    }
    if (static_cast<int>(cloud.size()) >= options.max_cloud) break;
    if (pending.empty() && !expand()) break;  // the whole (connected) mesh is in the cloud
    cloud.push_back(pending.back().node);
    offsets.push_back(mesh.node(pending.back().node) - origin);
    pending.pop_back();
  }
  for (const Index n : touched) mark[n] = 0;
  return outcome;
}

template <int Dimension>
PprClouds build_clouds(const mesh::Mesh& mesh, const PprOptions& options) {
  const Index n = mesh.node_count();
  const NodalStencil standard = standard_gradient_stencil(mesh);
  // Pass 1: clouds and weights per node, kept per node; pass 2: pack into one stencil.
  std::vector<std::vector<Index>> clouds(static_cast<std::size_t>(n));
  std::vector<std::vector<double>> weights(static_cast<std::size_t>(n));
  std::vector<char> fitted(static_cast<std::size_t>(n), 0);
#pragma omp parallel
  {
    std::vector<char> mark(static_cast<std::size_t>(n), 0);
#pragma omp for schedule(dynamic, 256)
    for (Index a = 0; a < n; ++a) {
      fitted[a] = grow_cloud<Dimension>(mesh, a, options, mark, clouds[a], weights[a]) ==
                  CloudOutcome::fitted;
      if (!fitted[a]) {
        // Standard weights for the gradient, none for the Laplacian (computed afterwards).
        const auto row = mesh.node_neighbours.row(a);
        clouds[a].assign(row.begin(), row.end());
        weights[a].assign(4 * row.size(), 0.0);
        for (std::size_t k = 0; k < row.size(); ++k) {
          for (int j = 0; j < 3; ++j)
            weights[a][4 * k + j] = standard.weights[3 * (standard.offsets[a] + k) + j];
        }
      }
    }
  }
  PprClouds result;
  result.stencil.rows_per_node = 4;
  result.stencil.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  std::size_t fitted_sizes = 0;
  Index fitted_count = 0;
  for (Index a = 0; a < n; ++a) {
    result.stencil.offsets[a + 1] =
        result.stencil.offsets[a] + static_cast<Index>(clouds[a].size());
    if (fitted[a]) {
      fitted_sizes += clouds[a].size();
      ++fitted_count;
      result.max_cloud_size = std::max(result.max_cloud_size, static_cast<int>(clouds[a].size()));
    } else {
      result.fallback.push_back(a);
    }
  }
  result.mean_cloud_size =
      fitted_count > 0 ? static_cast<double>(fitted_sizes) / fitted_count : 0.0;
  result.stencil.columns.resize(static_cast<std::size_t>(result.stencil.offsets.back()));
  result.stencil.weights.resize(4 * result.stencil.columns.size());
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < n; ++a) {
    std::copy(clouds[a].begin(), clouds[a].end(),
              result.stencil.columns.begin() + result.stencil.offsets[a]);
    std::copy(
        weights[a].begin(), weights[a].end(),
        result.stencil.weights.begin() + 4 * static_cast<std::size_t>(result.stencil.offsets[a]));
    std::vector<Index>().swap(clouds[a]);
    std::vector<double>().swap(weights[a]);
  }
  return result;
}

}  // namespace

PprClouds build_ppr_clouds(const mesh::Mesh& mesh, const PprOptions& options) {
  return mesh.dimension == 2 ? build_clouds<2>(mesh, options) : build_clouds<3>(mesh, options);
}

PprRecovery::PprRecovery(const mesh::Mesh& mesh, const PprOptions& options)
    : Recovery(mesh), clouds_(build_ppr_clouds(mesh, options)) {}

void PprRecovery::gradient(std::span<const double> values, int components, std::span<double> out) {
  clouds_.stencil.apply(values, components, out, 0, 3);
}

void PprRecovery::laplacian(std::span<const double> values, std::span<const double> gradient,
                            int components, std::span<double> out) {
  clouds_.stencil.apply(values, components, out, 3, 1);
  // Fallback nodes hold standard gradient weights in rows 0-2: the standard divergence of the
  // recovered gradient there (thesis Eq. 4.79).
  const auto& fallback = clouds_.fallback;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < fallback.size(); ++i) {
    standard_divergence_at(clouds_.stencil, fallback[i], gradient, components, out);
  }
}

RecoveryReport PprRecovery::report() const {
  RecoveryReport r;
  r.method = Method::ppr;
  r.nodes = mesh().node_count();
  r.fallback_nodes = static_cast<Index>(clouds_.fallback.size());
  r.mean_cloud_size = clouds_.mean_cloud_size;
  r.max_cloud_size = clouds_.max_cloud_size;
  r.memory_bytes = clouds_.stencil.memory_bytes() + clouds_.fallback.capacity() * sizeof(Index);
  return r;
}

}  // namespace riley::recovery

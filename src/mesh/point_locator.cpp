#include "mesh/point_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace riley::mesh {

PointLocator::PointLocator(const Mesh& mesh, const PointLocatorOptions& options)
    : mesh_(mesh), options_(options) {
  const Index node_count = mesh.node_count();
  lower_ = Vec3::Constant(std::numeric_limits<double>::infinity());
  upper_ = -lower_;
  for (Index n = 0; n < node_count; ++n) {
    lower_ = lower_.cwiseMin(mesh.node(n));
    upper_ = upper_.cwiseMax(mesh.node(n));
  }
  // Pad the box slightly so that points on its faces fall inside a bin.
  const double extent = (upper_ - lower_).maxCoeff();
  const Vec3 pad = Vec3::Constant(1e-9 * std::max(extent, 1e-300));
  lower_ -= pad;
  upper_ += pad;
  if (mesh.dimension == 2) {
    lower_.z() = -1.0;
    upper_.z() = 1.0;
  }

  // Bin counts proportional to the box sides, about element_count / elements_per_bin bins
  // (each element overlaps a few bins, so a bin lists a few elements).
  const Vec3 size = upper_ - lower_;
  const int d = mesh.dimension;
  const double target = std::max(1.0, mesh.element_count() / options.elements_per_bin);
  double measure = size.x() * size.y() * (d == 3 ? size.z() : 1.0);
  const double side = std::pow(measure / target, 1.0 / d);
  for (int c = 0; c < d; ++c) {
    bins_[c] = static_cast<int>(std::clamp(std::floor(size[c] / side), 1.0, 2048.0));
  }
  if (d == 2) bins_[2] = 1;
  for (int c = 0; c < 3; ++c) inverse_bin_size_[c] = bins_[c] / size[c];

  // Elements per bin (CSR), from each element's bounding box, counted then filled.
  const std::size_t bin_total = static_cast<std::size_t>(bins_[0]) * bins_[1] * bins_[2];
  auto element_bins = [&](Index e, std::array<int, 3>& lo, std::array<int, 3>& hi) {
    Vec3 emin = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 emax = -emin;
    for (const Index n : mesh.element_nodes(e)) {
      emin = emin.cwiseMin(mesh.node(n));
      emax = emax.cwiseMax(mesh.node(n));
    }
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::clamp(static_cast<int>(std::floor((emin[c] - lower_[c]) * inverse_bin_size_[c])),
                         0, bins_[c] - 1);
      hi[c] = std::clamp(static_cast<int>(std::floor((emax[c] - lower_[c]) * inverse_bin_size_[c])),
                         0, bins_[c] - 1);
    }
    if (d == 2) lo[2] = hi[2] = 0;
  };
  bin_elements_.offsets.assign(bin_total + 1, 0);
  std::array<int, 3> lo{};
  std::array<int, 3> hi{};
  for (Index e = 0; e < mesh.element_count(); ++e) {
    element_bins(e, lo, hi);
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          ++bin_elements_.offsets[(static_cast<std::size_t>(k) * bins_[1] + j) * bins_[0] + i + 1];
  }
  for (std::size_t b = 0; b < bin_total; ++b)
    bin_elements_.offsets[b + 1] += bin_elements_.offsets[b];
  bin_elements_.items.resize(static_cast<std::size_t>(bin_elements_.offsets.back()));
  std::vector<Index> fill(bin_elements_.offsets.begin(), bin_elements_.offsets.end() - 1);
  for (Index e = 0; e < mesh.element_count(); ++e) {
    element_bins(e, lo, hi);
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          bin_elements_.items[fill[(static_cast<std::size_t>(k) * bins_[1] + j) * bins_[0] + i]++] =
              e;
  }

  // Seeds: per bin, the listed element whose centroid is closest to the bin's centre.
  bin_seeds_.assign(bin_total, -1);
  const Vec3 bin_size = size.cwiseQuotient(Vec3(bins_[0], bins_[1], bins_[2]));
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t b = 0; b < static_cast<std::ptrdiff_t>(bin_total); ++b) {
    const auto i = static_cast<int>(b % bins_[0]);
    const auto j = static_cast<int>((b / bins_[0]) % bins_[1]);
    const auto k = static_cast<int>(b / (static_cast<std::ptrdiff_t>(bins_[0]) * bins_[1]));
    const Vec3 centre = lower_ + Vec3(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(bin_size);
    double best = std::numeric_limits<double>::infinity();
    for (Index q = bin_elements_.offsets[b]; q < bin_elements_.offsets[b + 1]; ++q) {
      const Index e = bin_elements_.items[q];
      Vec3 centroid = Vec3::Zero();
      for (const Index n : mesh.element_nodes(e)) centroid += mesh.node(n);
      centroid /= mesh.nodes_per_element();
      if (mesh.dimension == 2) centroid.z() = centre.z();
      const double distance2 = (centroid - centre).squaredNorm();
      if (distance2 < best) {
        best = distance2;
        bin_seeds_[b] = e;
      }
    }
  }
}

std::array<double, 4> PointLocator::barycentric(Index e, const Vec3& point) const {
  // λ_k(x) = 1_{k=0} + ∇N_k · (x - x_0) for k ≥ 1 and λ_0 = 1 - Σ λ_k (P1: N_k affine).
  const auto nodes = mesh_.element_nodes(e);
  const Vec3 offset = point - mesh_.node(nodes[0]);
  std::array<double, 4> lambda{};
  double sum = 0.0;
  for (int k = 1; k <= mesh_.dimension; ++k) {
    lambda[k] = mesh_.shape_gradient(e, k).dot(offset);
    sum += lambda[k];
  }
  lambda[0] = 1.0 - sum;
  return lambda;
}

bool PointLocator::bin_of(const Vec3& point, std::array<int, 3>& cell) const {
  for (int c = 0; c < mesh_.dimension; ++c) {
    if (!(point[c] >= lower_[c] && point[c] <= upper_[c])) return false;  // also rejects NaN
    cell[c] =
        std::min(static_cast<int>((point[c] - lower_[c]) * inverse_bin_size_[c]), bins_[c] - 1);
  }
  if (mesh_.dimension == 2) cell[2] = 0;
  return true;
}

PointLocation PointLocator::search_bin(const Vec3& point) const {
  PointLocation best;
  std::array<int, 3> cell{};
  if (!bin_of(point, cell)) return best;
  const std::size_t b = bin_index(cell);
  double best_min = -std::numeric_limits<double>::infinity();
  const int per_element = mesh_.nodes_per_element();
  for (Index i = bin_elements_.offsets[b]; i < bin_elements_.offsets[b + 1]; ++i) {
    const Index e = bin_elements_.items[i];
    const auto lambda = barycentric(e, point);
    const double lambda_min = *std::min_element(lambda.begin(), lambda.begin() + per_element);
    if (lambda_min > best_min) {
      best_min = lambda_min;
      best.element = e;
      best.barycentric = lambda;
      if (lambda_min >= 0.0) break;  // strictly inside or exactly on the boundary of e
    }
  }
  if (best_min < -options_.tolerance) best.element = -1;
  return best;
}

PointLocation PointLocator::walk(const Vec3& point, Index start, bool& failed) const {
  const int per_element = mesh_.nodes_per_element();
  Index current = start;
  for (int step = 0; step < options_.max_walk_steps; ++step) {
    const auto lambda = barycentric(current, point);
    int exit_face = 0;
    for (int k = 1; k < per_element; ++k) {
      if (lambda[k] < lambda[exit_face]) exit_face = k;
    }
    if (lambda[exit_face] >= -options_.tolerance) {
      failed = false;
      return {current, lambda};
    }
    const Index next =
        mesh_.element_neighbours[static_cast<std::size_t>(current) * per_element + exit_face];
    if (next < 0) break;  // left the mesh through a boundary face: maybe outside, maybe not
    current = next;
  }
  failed = true;
  return {};
}

PointLocation PointLocator::locate(const Vec3& point, Index hint) const {
  Index start = hint >= 0 && hint < mesh_.element_count() ? hint : -1;
  if (start < 0) {
    std::array<int, 3> cell{};
    if (!bin_of(point, cell)) return {};  // outside the bounding box
    start = bin_seeds_[bin_index(cell)];
    if (start < 0) return {};  // no element overlaps this bin
  }
  bool failed = true;
  PointLocation location = walk(point, start, failed);
  if (!failed) return location;
  fallbacks_.fetch_add(1, std::memory_order_relaxed);
  return search_bin(point);
}

void PointLocator::locate_all(std::span<const double> points, std::span<const Index> hints,
                              std::vector<PointLocation>& locations) const {
  const auto count = static_cast<std::ptrdiff_t>(points.size() / 3);
  locations.resize(static_cast<std::size_t>(count));
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const Vec3 p(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    locations[i] = locate(p, hints.empty() ? -1 : hints[i]);
  }
}

std::size_t PointLocator::memory_bytes() const {
  return sizeof(*this) + bin_elements_.offsets.capacity() * sizeof(Index) +
         bin_elements_.items.capacity() * sizeof(Index) + bin_seeds_.capacity() * sizeof(Index);
}

}  // namespace riley::mesh

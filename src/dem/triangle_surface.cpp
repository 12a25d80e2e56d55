#include "dem/triangle_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "mesh/gmsh_reader.hpp"

namespace riley::dem {

ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, SurfaceFeature::vertex, 0, {1, 0, 0}};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, SurfaceFeature::vertex, 1, {0, 1, 0}};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, SurfaceFeature::edge, 0, {1 - v, v, 0}};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, SurfaceFeature::vertex, 2, {0, 0, 1}};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, SurfaceFeature::edge, 2, {1 - w, 0, w}};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), SurfaceFeature::edge, 1, {0, 1 - w, w}};
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double v = vb * denominator, w = vc * denominator;
  return {a + v * ab + w * ac, SurfaceFeature::face, 0, {1 - v - w, v, w}};
}

TriangleSurface::TriangleSurface(std::vector<Vec3> vertices,
                                 std::vector<std::array<int, 3>> triangles, std::string source)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)), source_(std::move(source)) {
  if (triangles_.empty()) throw core::InputError(source_, "the wall surface has no triangles");
  const int n = static_cast<int>(vertices_.size());
  std::vector<std::string> degenerate;
  std::size_t degenerate_count = 0;
  std::map<std::pair<int, int>, int> edge_ids;
  areas_.resize(triangles_.size());
  triangle_edges_.resize(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const auto& tri = triangles_[t];
    for (int v : tri) {
      if (v < 0 || v >= n) {
        throw core::InputError(source_,
                               fmt::format("triangle {} refers to vertex {} of {}", t, v, n));
      }
    }
    const Vec3 &a = vertices_[tri[0]], &b = vertices_[tri[1]], &c = vertices_[tri[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    longest_edge_ = std::max(longest_edge_, longest);
    areas_[t] = 0.5 * (b - a).cross(c - a).norm();
    if (!(areas_[t] > 1e-10 * longest * longest)) {
      if (++degenerate_count <= 5) {
        degenerate.push_back(fmt::format("triangle {} (area {:.3g} m², longest edge {:.3g} m)", t,
                                         areas_[t], longest));
      }
    }
    for (int k = 0; k < 3; ++k) {
      const int u = tri[k], w = tri[(k + 1) % 3];
      const auto key = std::minmax(u, w);
      auto [it, inserted] =
          edge_ids.try_emplace({key.first, key.second}, static_cast<int>(edges_.size()));
      if (inserted) edges_.push_back({key.first, key.second});
      triangle_edges_[t][k] = it->second;
    }
  }
  if (degenerate_count > 0) {
    throw core::InputError(
        source_, fmt::format("{} degenerate wall triangle{} (area ≤ 1e-10 × longest edge²): {}{}",
                             degenerate_count, degenerate_count == 1 ? "" : "s",
                             fmt::join(degenerate, "; "), degenerate_count > 5 ? "; ..." : ""));
  }
}

TriangleSurface TriangleSurface::from_gmsh(const std::filesystem::path& file,
                                           std::string_view boundary) {
  const mesh::MeshInput input = mesh::read_gmsh_input(file);
  std::vector<int> triangle_nodes;
  auto take_group = [&](const std::vector<mesh::RawGroup>& groups, bool faces) {
    for (const mesh::RawGroup& g : groups) {
      if (g.name != boundary) continue;
      if (faces) {
        triangle_nodes.assign(g.faces.begin(), g.faces.end());
      } else {
        for (mesh::Index e : g.elements) {
          for (int k = 0; k < 3; ++k) triangle_nodes.push_back(input.elements[3 * e + k]);
        }
      }
      return true;
    }
    return false;
  };
  std::vector<std::string> names;
  if (input.dimension == 3) {
    if (!take_group(input.boundaries, true)) {
      for (const auto& g : input.boundaries) names.push_back(g.name);
      throw core::InputError(file.string(), fmt::format("no boundary '{}' (boundaries: {})",
                                                        boundary, fmt::join(names, ", ")));
    }
  } else if (boundary.empty()) {
    triangle_nodes.assign(input.elements.begin(), input.elements.end());
  } else if (!take_group(input.regions, false)) {
    for (const auto& g : input.regions) names.push_back(g.name);
    throw core::InputError(file.string(), fmt::format("no surface group '{}' (groups: {})",
                                                      boundary, fmt::join(names, ", ")));
  }
  // Compact the vertices to those used.
  std::vector<int> new_index(input.coordinates.size() / 3, -1);
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles(triangle_nodes.size() / 3);
  for (std::size_t i = 0; i < triangle_nodes.size(); ++i) {
    const int node = triangle_nodes[i];
    if (new_index[node] < 0) {
      new_index[node] = static_cast<int>(vertices.size());
      vertices.emplace_back(input.coordinates[3 * node], input.coordinates[3 * node + 1],
                            input.coordinates[3 * node + 2]);
    }
    triangles[i / 3][i % 3] = new_index[node];
  }
  std::string source = file.string();
  if (!boundary.empty()) source += fmt::format(" (boundary '{}')", boundary);
  return TriangleSurface(std::move(vertices), std::move(triangles), source);
}

int TriangleSurface::feature_id(std::size_t t, SurfaceFeature feature, int local) const {
  switch (feature) {
    case SurfaceFeature::face:
      return static_cast<int>(t);
    case SurfaceFeature::edge:
      return triangle_edges_[t][local];
    case SurfaceFeature::vertex:
      return triangles_[t][local];
  }
  return -1;
}

std::uint64_t TriangleSurface::cell_key(long long i, long long j, long long k) const {
  constexpr long long bias = 1LL << 20;
  const auto u = static_cast<std::uint64_t>(i + bias) & 0x1FFFFF;
  const auto v = static_cast<std::uint64_t>(j + bias) & 0x1FFFFF;
  const auto w = static_cast<std::uint64_t>(k + bias) & 0x1FFFFF;
  return (u << 42) | (v << 21) | w;
}

void TriangleSurface::build_grid(double reach) {
  reach_ = reach;
  cell_size_ = 2.0 * reach;
  Vec3 lo = vertices_.front(), hi = vertices_.front();
  for (const Vec3& v : vertices_) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // Keep the grid within 2^20 cells per direction.
  const double extent = (hi - lo).maxCoeff() + 2 * reach;
  cell_size_ = std::max(cell_size_, extent / double(1 << 19));
  origin_ = lo - Vec3::Constant(reach);
  const double half_diagonal = 0.5 * std::sqrt(3.0) * cell_size_;
  std::vector<std::pair<std::uint64_t, std::int32_t>> entries;
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const Vec3 &a = vertices_[triangles_[t][0]], &b = vertices_[triangles_[t][1]],
               &c = vertices_[triangles_[t][2]];
    const Vec3 tlo = a.cwiseMin(b).cwiseMin(c) - Vec3::Constant(reach);
    const Vec3 thi = a.cwiseMax(b).cwiseMax(c) + Vec3::Constant(reach);
    long long first[3], last[3];
    for (int d = 0; d < 3; ++d) {
      first[d] = static_cast<long long>(std::floor((tlo[d] - origin_[d]) / cell_size_));
      last[d] = static_cast<long long>(std::floor((thi[d] - origin_[d]) / cell_size_));
    }
    for (long long i = first[0]; i <= last[0]; ++i) {
      for (long long j = first[1]; j <= last[1]; ++j) {
        for (long long k = first[2]; k <= last[2]; ++k) {
          const Vec3 centre =
              origin_ + cell_size_ * Vec3(double(i) + 0.5, double(j) + 0.5, double(k) + 0.5);
          const Vec3 q = closest_point_on_triangle(centre, a, b, c).point;
          if ((q - centre).norm() <= reach + half_diagonal) {
            entries.emplace_back(cell_key(i, j, k), static_cast<std::int32_t>(t));
          }
        }
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  cell_index_.clear();
  cell_offsets_.clear();
  cell_items_.clear();
  cell_items_.reserve(entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (i == 0 || entries[i].first != entries[i - 1].first) {
      cell_index_.emplace(entries[i].first, static_cast<std::uint32_t>(cell_offsets_.size()));
      cell_offsets_.push_back(static_cast<std::uint32_t>(cell_items_.size()));
    }
    cell_items_.push_back(entries[i].second);
  }
  cell_offsets_.push_back(static_cast<std::uint32_t>(cell_items_.size()));
}

TriangleSurface::Range TriangleSurface::triangles_near(const Vec3& p) const {
  const Vec3 q = (p - origin_) / cell_size_;
  const auto key =
      cell_key(static_cast<long long>(std::floor(q.x())), static_cast<long long>(std::floor(q.y())),
               static_cast<long long>(std::floor(q.z())));
  const auto it = cell_index_.find(key);
  if (it == cell_index_.end()) return {nullptr, nullptr};
  return {cell_items_.data() + cell_offsets_[it->second],
          cell_items_.data() + cell_offsets_[it->second + 1]};
}

}  // namespace riley::dem

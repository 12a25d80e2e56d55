#include "mesh/boundary.hpp"

#include <algorithm>
#include <array>

#include "mesh/topology.hpp"

namespace riley::mesh {

void build_boundary_faces(Mesh& mesh) {
  const int d = mesh.dimension;
  const int per_element = mesh.nodes_per_element();
  mesh.boundary_faces.clear();
  mesh.boundary_face_element.clear();
  mesh.boundary_face_local.clear();
  mesh.boundary_face_normals.clear();
  mesh.boundary_face_areas.clear();
  for (Index e = 0; e < mesh.element_count(); ++e) {
    const std::span<const Index> nodes = mesh.element_nodes(e);
    for (int k = 0; k < per_element; ++k) {
      if (mesh.element_neighbours[static_cast<std::size_t>(e) * per_element + k] >= 0) continue;
      for (const int local : local_face_nodes(d, k)) mesh.boundary_faces.push_back(nodes[local]);
      mesh.boundary_face_element.push_back(e);
      mesh.boundary_face_local.push_back(static_cast<std::int8_t>(k));
      const Vec3 gradient = mesh.shape_gradient(e, k);
      const double gradient_norm = gradient.norm();
      const Vec3 normal = -gradient / gradient_norm;
      mesh.boundary_face_normals.insert(mesh.boundary_face_normals.end(),
                                        {normal.x(), normal.y(), normal.z()});
      mesh.boundary_face_areas.push_back(d * mesh.element_volumes[e] * gradient_norm);
    }
  }
}

namespace {

using FaceKey = std::array<Index, 3>;  // sorted node indices; the third is -1 in 2D

FaceKey make_key(std::span<const Index> nodes) {
  FaceKey key{nodes[0], nodes[1], nodes.size() == 3 ? nodes[2] : -1};
  // Sorting network for 2 or 3 items.
  if (key[0] > key[1]) std::swap(key[0], key[1]);
  if (nodes.size() == 3) {
    if (key[1] > key[2]) std::swap(key[1], key[2]);
    if (key[0] > key[1]) std::swap(key[0], key[1]);
  }
  return key;
}

}  // namespace

std::vector<Index> match_exterior_faces(const Mesh& mesh, std::span<const Index> faces,
                                        Index& not_exterior) {
  const int d = mesh.nodes_per_face();
  std::vector<std::pair<FaceKey, Index>> exterior;
  exterior.reserve(static_cast<std::size_t>(mesh.boundary_face_count()));
  for (Index f = 0; f < mesh.boundary_face_count(); ++f) {
    exterior.emplace_back(make_key(mesh.face_nodes(f)), f);
  }
  std::sort(exterior.begin(), exterior.end());

  std::vector<Index> matched;
  not_exterior = 0;
  const std::size_t count = faces.size() / static_cast<std::size_t>(d);
  for (std::size_t i = 0; i < count; ++i) {
    const FaceKey key = make_key(faces.subspan(i * d, static_cast<std::size_t>(d)));
    const auto it =
        std::lower_bound(exterior.begin(), exterior.end(), std::make_pair(key, Index{-1}));
    if (it != exterior.end() && it->first == key) {
      matched.push_back(it->second);
    } else {
      ++not_exterior;
    }
  }
  std::sort(matched.begin(), matched.end());
  matched.erase(std::unique(matched.begin(), matched.end()), matched.end());
  return matched;
}

}  // namespace riley::mesh

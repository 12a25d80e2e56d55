#include "coupling/mesh_walls.hpp"

#include <fmt/format.h>

#include <unordered_map>

#include "core/error.hpp"

namespace riley::coupling {

std::shared_ptr<dem::TriangleSurface> boundary_surface(const mesh::Mesh& mesh,
                                                       std::string_view boundary) {
  if (mesh.dimension != 3) {
    throw core::InputError(std::string(boundary), "DEM walls from mesh boundaries need a 3D mesh");
  }
  const mesh::NamedGroup* group = mesh.find_boundary(boundary);
  if (group == nullptr) {
    throw core::InputError(std::string(boundary),
                           fmt::format("the mesh has no boundary named '{}'", boundary));
  }
  std::unordered_map<mesh::Index, int> vertex_of_node;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  for (const mesh::Index f : group->members) {
    std::array<int, 3> t{};
    const auto nodes = mesh.face_nodes(f);
    for (int k = 0; k < 3; ++k) {
      const auto [it, added] =
          vertex_of_node.try_emplace(nodes[k], static_cast<int>(vertices.size()));
      if (added) vertices.push_back(mesh.node(nodes[k]));
      t[k] = it->second;
    }
    triangles.push_back(t);
  }
  return std::make_shared<dem::TriangleSurface>(std::move(vertices), std::move(triangles),
                                                fmt::format("mesh boundary '{}'", boundary));
}

std::vector<int> add_contact_walls(const MeshBoundaries& boundaries, dem::ContactModel& contacts,
                                   int wall_material) {
  std::vector<int> wall_of_boundary(boundaries.size(), -1);
  for (std::size_t b = 0; b < boundaries.size(); ++b) {
    const BoundarySpec& spec = boundaries.specs()[b];
    if (spec.role != BoundaryRole::wall || spec.interaction != WallInteraction::contact) continue;
    dem::Wall wall =
        dem::Wall::triangles(boundary_surface(boundaries.mesh(), spec.name), wall_material);
    wall.name = spec.name;
    wall_of_boundary[b] = contacts.add_wall(std::move(wall));
  }
  return wall_of_boundary;
}

}  // namespace riley::coupling

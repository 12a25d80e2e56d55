#include "mesh/mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "core/error.hpp"
#include "mesh/simplex_geometry.hpp"

namespace riley::mesh {
namespace {

const NamedGroup* find_group(const std::vector<NamedGroup>& groups, std::string_view name) {
  for (const NamedGroup& g : groups) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

}  // namespace

const NamedGroup* Mesh::find_boundary(std::string_view name) const {
  return find_group(boundaries, name);
}

const NamedGroup* Mesh::find_region(std::string_view name) const {
  return find_group(regions, name);
}

std::vector<Index> Mesh::boundary_nodes(std::string_view name) const {
  const NamedGroup* group = find_boundary(name);
  if (group == nullptr) {
    std::string known;
    for (const NamedGroup& g : boundaries) known += (known.empty() ? "'" : ", '") + g.name + "'";
    throw core::InputError(std::string(name),
                           fmt::format("no boundary of this name in the mesh (known: {})",
                                       known.empty() ? "none" : known));
  }
  std::vector<Index> nodes;
  for (const Index f : group->members) {
    const auto face = face_nodes(f);
    nodes.insert(nodes.end(), face.begin(), face.end());
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

std::vector<Index> Mesh::all_boundary_nodes() const {
  std::vector<Index> nodes(boundary_faces.begin(), boundary_faces.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

std::vector<double> nodal_volumes(const Mesh& mesh) {
  std::vector<double> volumes(static_cast<std::size_t>(mesh.node_count()), 0.0);
#pragma omp parallel for schedule(static)
  for (Index n = 0; n < mesh.node_count(); ++n) {
    double sum = 0.0;
    for (const Index e : mesh.node_elements.row(n)) sum += mesh.element_volumes[e];
    volumes[n] = sum;
  }
  return volumes;
}

void set_element_size_definition(Mesh& mesh, ElementSizeDefinition definition) {
  mesh.element_size_definition = definition;
  const int per_element = mesh.nodes_per_element();
#pragma omp parallel for schedule(static)
  for (Index e = 0; e < mesh.element_count(); ++e) {
    const auto nodes = mesh.element_nodes(e);
    if (mesh.dimension == 2) {
      const std::array<Vec3, 3> x{mesh.node(nodes[0]), mesh.node(nodes[1]), mesh.node(nodes[2])};
      mesh.element_sizes[e] = definition == ElementSizeDefinition::longest_edge
                                  ? longest_edge<2>(x)
                                  : equal_volume_edge<2>(mesh.element_volumes[e]);
    } else {
      std::array<Vec3, 4> x;
      for (int k = 0; k < per_element; ++k) x[k] = mesh.node(nodes[k]);
      mesh.element_sizes[e] = definition == ElementSizeDefinition::longest_edge
                                  ? longest_edge<3>(x)
                                  : equal_volume_edge<3>(mesh.element_volumes[e]);
    }
  }
}

std::string_view to_string(ElementSizeDefinition definition) {
  switch (definition) {
    case ElementSizeDefinition::longest_edge:
      return "longest_edge";
    case ElementSizeDefinition::equal_volume_regular_simplex:
      return "equal_volume_regular_simplex";
  }
  return "unknown";
}

}  // namespace riley::mesh

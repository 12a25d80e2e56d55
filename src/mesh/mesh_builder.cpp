#include "mesh/mesh_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "mesh/boundary.hpp"
#include "mesh/simplex_geometry.hpp"
#include "mesh/topology.hpp"

namespace riley::mesh {
namespace {

using core::InputError;

std::string element_name(const MeshInput& input, Index e) {
  if (!input.element_tags.empty())
    return fmt::format("element {} (gmsh tag)", input.element_tags[e]);
  return fmt::format("element {}", e);
}

std::string node_name(const MeshInput& input, Index n) {
  if (!input.node_tags.empty()) return fmt::format("node {} (gmsh tag)", input.node_tags[n]);
  return fmt::format("node {}", n);
}

void check_sizes_and_indices(const MeshInput& input) {
  if (input.dimension != 2 && input.dimension != 3) {
    throw InputError(input.source,
                     fmt::format("a mesh has dimension 2 or 3, not {}", input.dimension));
  }
  const auto per_element = static_cast<std::size_t>(input.dimension + 1);
  if (input.coordinates.size() % 3 != 0) {
    throw InputError(input.source, "coordinates must have 3 components per node");
  }
  if (input.elements.empty()) {
    throw InputError(input.source, input.dimension == 3 ? "the mesh has no tetrahedra"
                                                        : "the mesh has no triangles");
  }
  if (input.elements.size() % per_element != 0) {
    throw InputError(input.source, fmt::format("elements must have {} nodes each", per_element));
  }
  const auto node_count = static_cast<Index>(input.coordinates.size() / 3);
  for (std::size_t i = 0; i < input.elements.size(); ++i) {
    if (input.elements[i] < 0 || input.elements[i] >= node_count) {
      throw InputError(input.source,
                       fmt::format("{} refers to node index {}, but the mesh has {} nodes",
                                   element_name(input, static_cast<Index>(i / per_element)),
                                   input.elements[i], node_count));
    }
  }
}

void check_no_isolated_nodes(const MeshInput& input) {
  const auto node_count = static_cast<Index>(input.coordinates.size() / 3);
  std::vector<char> used(static_cast<std::size_t>(node_count), 0);
  for (const Index n : input.elements) used[n] = 1;
  const auto isolated = std::count(used.begin(), used.end(), 0);
  if (isolated == 0) return;
  const auto first = static_cast<Index>(std::find(used.begin(), used.end(), 0) - used.begin());
  throw InputError(
      input.source,
      fmt::format("{} isolated node(s) belong to no {}; the first is {} at ({}, {}, {})", isolated,
                  input.dimension == 3 ? "tetrahedron" : "triangle", node_name(input, first),
                  input.coordinates[3 * first], input.coordinates[3 * first + 1],
                  input.coordinates[3 * first + 2]));
}

void check_planar(const MeshInput& input) {
  double extent = 0.0;
  double max_z = 0.0;
  for (std::size_t n = 0; n < input.coordinates.size() / 3; ++n) {
    extent = std::max(
        {extent, std::abs(input.coordinates[3 * n]), std::abs(input.coordinates[3 * n + 1])});
    max_z = std::max(max_z, std::abs(input.coordinates[3 * n + 2]));
  }
  if (max_z > 1e-12 * std::max(extent, 1.0)) {
    throw InputError(input.source,
                     fmt::format("a 2D mesh must lie in the plane z = 0 (found |z| = {})", max_z));
  }
}

template <int Dimension>
std::array<Vec3, Dimension + 1> element_vertices(const MeshInput& input, Index e) {
  std::array<Vec3, Dimension + 1> x;
  for (int k = 0; k <= Dimension; ++k) {
    const Index n = input.elements[static_cast<std::size_t>(e) * (Dimension + 1) + k];
    x[k] =
        Vec3(input.coordinates[3 * n], input.coordinates[3 * n + 1], input.coordinates[3 * n + 2]);
  }
  return x;
}

template <int Dimension>
double signed_volume(const std::array<Vec3, Dimension + 1>& x) {
  if constexpr (Dimension == 2) return signed_triangle_area(x[0], x[1], x[2]);
  return signed_tetrahedron_volume(x[0], x[1], x[2], x[3]);
}

// Orients the elements positively (2D policy) and rejects inverted and degenerate ones.
template <int Dimension>
void check_and_orient(MeshInput& input, const BuildOptions& options) {
  const auto element_count = static_cast<Index>(input.elements.size() / (Dimension + 1));
  std::vector<double> volumes(static_cast<std::size_t>(element_count));
  Index degenerate = -1;
  Index negative_count = 0;
#pragma omp parallel for schedule(static) reduction(+ : negative_count)
  for (Index e = 0; e < element_count; ++e) {
    const auto x = element_vertices<Dimension>(input, e);
    volumes[e] = signed_volume<Dimension>(x);
    const double scale = std::pow(longest_edge<Dimension>(x), Dimension);
    if (std::abs(volumes[e]) <= options.degenerate_tolerance * scale) {
#pragma omp critical(riley_mesh_degenerate)
      if (degenerate < 0 || e < degenerate) degenerate = e;
    } else if (volumes[e] < 0.0) {
      ++negative_count;
    }
  }
  if (degenerate >= 0) {
    const auto x = element_vertices<Dimension>(input, degenerate);
    throw InputError(input.source,
                     fmt::format("{} is degenerate: volume {:.3e} with longest edge {:.3e}",
                                 element_name(input, degenerate), volumes[degenerate],
                                 longest_edge<Dimension>(x)));
  }
  if (negative_count == 0) return;
  const bool flip_all = Dimension == 2 && negative_count == element_count &&
                        options.planar_orientation == PlanarOrientation::reorient_if_uniform;
  if (flip_all) {
    for (Index e = 0; e < element_count; ++e) {
      std::swap(input.elements[3 * static_cast<std::size_t>(e) + 1],
                input.elements[3 * static_cast<std::size_t>(e) + 2]);
    }
    return;
  }
  // Report the first inverted element (in 2D with mixed orientation: one of the minority).
  const bool negative_is_minority =
      2 * negative_count <= element_count || Dimension == 3 ||
      options.planar_orientation == PlanarOrientation::require_positive;
  for (Index e = 0; e < element_count; ++e) {
    if ((volumes[e] < 0.0) == negative_is_minority) {
      throw InputError(
          input.source,
          fmt::format("{} is inverted: signed volume {:.6e} ({} of {} elements have "
                      "the opposite orientation of the rest)",
                      element_name(input, e), volumes[e],
                      negative_is_minority ? negative_count : element_count - negative_count,
                      element_count));
    }
  }
}

template <int Dimension>
void compute_geometry(Mesh& mesh) {
  const Index element_count = mesh.element_count();
  mesh.element_volumes.resize(static_cast<std::size_t>(element_count));
  mesh.shape_gradients.resize(static_cast<std::size_t>(element_count) * (Dimension + 1) * 3);
  mesh.element_sizes.resize(static_cast<std::size_t>(element_count));
#pragma omp parallel for schedule(static)
  for (Index e = 0; e < element_count; ++e) {
    std::array<Vec3, Dimension + 1> x;
    for (int k = 0; k <= Dimension; ++k) x[k] = mesh.node(mesh.elements[e * (Dimension + 1) + k]);
    const double volume = signed_volume<Dimension>(x);
    mesh.element_volumes[e] = volume;
    const auto gradients = barycentric_gradients<Dimension>(x);
    for (int k = 0; k <= Dimension; ++k) {
      for (int c = 0; c < 3; ++c) {
        mesh.shape_gradients[3 * (static_cast<std::size_t>(e) * (Dimension + 1) + k) + c] =
            gradients[k][c];
      }
    }
  }
  set_element_size_definition(mesh, mesh.element_size_definition);
}

}  // namespace

Mesh build_mesh(MeshInput input, const BuildOptions& options) {
  check_sizes_and_indices(input);
  check_no_isolated_nodes(input);
  if (input.dimension == 2) {
    check_planar(input);
    check_and_orient<2>(input, options);
  } else {
    check_and_orient<3>(input, options);
  }

  Mesh mesh;
  mesh.dimension = input.dimension;
  mesh.coordinates = std::move(input.coordinates);
  mesh.elements = std::move(input.elements);
  mesh.element_size_definition = options.element_size;
  if (mesh.dimension == 2) {
    compute_geometry<2>(mesh);
  } else {
    compute_geometry<3>(mesh);
  }

  const int per_element = mesh.nodes_per_element();
  mesh.node_elements = build_node_elements(mesh.elements, per_element, mesh.node_count());
  Index nonmanifold = -1;
  mesh.element_neighbours =
      build_element_neighbours(mesh.elements, per_element, mesh.node_elements, nonmanifold);
  if (nonmanifold >= 0) {
    throw InputError(input.source,
                     fmt::format("{} has a face shared by more than two elements (overlapping or "
                                 "duplicated elements)",
                                 element_name(input, nonmanifold)));
  }
  mesh.node_neighbours = build_node_neighbours(mesh.elements, per_element, mesh.node_elements);
  mesh.edges = build_edges(mesh.node_neighbours);

  build_boundary_faces(mesh);
  for (RawGroup& group : input.boundaries) {
    Index not_exterior = 0;
    NamedGroup named{group.name, group.physical_tag,
                     match_exterior_faces(mesh, group.faces, not_exterior)};
    if (not_exterior > 0) {
      core::warn(
          "{}: {} face(s) of boundary '{}' are not exterior faces of the mesh and are ignored",
          input.source, not_exterior, group.name);
    }
    mesh.boundaries.push_back(std::move(named));
  }
  for (RawGroup& group : input.regions) {
    std::sort(group.elements.begin(), group.elements.end());
    mesh.regions.push_back({group.name, group.physical_tag, std::move(group.elements)});
  }
  return mesh;
}

}  // namespace riley::mesh

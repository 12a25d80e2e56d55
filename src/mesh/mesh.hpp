#pragma once
// The simplex mesh of Riley: P1 triangles (2D) or tetrahedra (3D), stored as a structure of arrays
// with int32 indices. Everything the finite-element solver, the derivative recovery and the
// particle coupling need is computed once, when the mesh is built (see mesh_builder.hpp):
//
//   geometry     coordinates, element volumes, P1 shape-function gradients, element sizes
//   topology     node -> elements (CSR), element neighbours across faces, node graph (CSR), edges
//   boundary     exterior faces with outward unit normals and areas, named boundaries (gmsh
//                physical groups of faces), named regions (physical groups of volumes)
//
// Conventions
//   - A mesh has `dimension` 2 or 3; an element has dimension + 1 nodes, a face has `dimension`
//     nodes. Coordinates always have 3 components (z = 0 in 2D), and so do gradients and normals.
//   - Elements are positively oriented: the signed volume of every element is > 0.
//   - Local face k of an element is the face opposite its local node k; element_neighbours holds,
//     for each element and local face, the element on the other side (-1: no neighbour).
//   - Element size h_e (see ElementSizeDefinition): the longest edge by default.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>  // cross products

#include "core/vec.hpp"

namespace riley::mesh {

using Index = std::int32_t;

// What "the element's size" h_e means (thesis §4.3: stabilization parameters use h = the
// element's size; the thesis does not define it further).
enum class ElementSizeDefinition {
  longest_edge,                 // max edge length (default: conservative, cheap, standard)
  equal_volume_regular_simplex  // edge of the regular simplex with the element's volume
};

// A compressed sparse row list: the items of row r are items[offsets[r] .. offsets[r+1]).
struct CsrList {
  std::vector<Index> offsets;  // rows + 1 entries, offsets[0] = 0
  std::vector<Index> items;

  Index rows() const { return offsets.empty() ? 0 : static_cast<Index>(offsets.size() - 1); }
  std::span<const Index> row(Index r) const {
    return {items.data() + offsets[r], static_cast<std::size_t>(offsets[r + 1] - offsets[r])};
  }
};

// A gmsh physical group of faces (a boundary) or of elements (a region).
struct NamedGroup {
  std::string name;
  int physical_tag = -1;       // gmsh physical tag (-1 when not from gmsh)
  std::vector<Index> members;  // boundary: indices into the exterior faces; region: elements
};

struct Mesh {
  int dimension = 3;

  // ---- geometry --------------------------------------------------------------------------
  std::vector<double> coordinates;      // x, y, z of each node
  std::vector<Index> elements;          // dimension + 1 node indices per element
  std::vector<double> element_volumes;  // area (2D) or volume (3D), > 0
  std::vector<double> shape_gradients;  // per element, per local node: ∇N (3 components)
  std::vector<double> element_sizes;    // h_e, see `element_size_definition`
  ElementSizeDefinition element_size_definition = ElementSizeDefinition::longest_edge;

  // ---- topology --------------------------------------------------------------------------
  CsrList node_elements;                  // elements containing each node (sorted)
  std::vector<Index> element_neighbours;  // per element, per local face: neighbour or -1
  CsrList node_neighbours;   // nodes sharing an element with each node, itself included
                             // (sorted): the sparsity pattern of P1 matrices
  std::vector<Index> edges;  // 2 node indices per edge (first < second), sorted

  // ---- boundary --------------------------------------------------------------------------
  std::vector<Index> boundary_faces;             // `dimension` nodes per exterior face
  std::vector<Index> boundary_face_element;      // the element that owns each exterior face
  std::vector<std::int8_t> boundary_face_local;  // its local face index (opposite local node)
  std::vector<double> boundary_face_normals;     // outward unit normal (3 components)
  std::vector<double> boundary_face_areas;       // length (2D) or area (3D)
  std::vector<NamedGroup> boundaries;            // physical groups of faces
  std::vector<NamedGroup> regions;               // physical groups of elements

  // ---- sizes and element access ----------------------------------------------------------
  int nodes_per_element() const { return dimension + 1; }
  int nodes_per_face() const { return dimension; }
  Index node_count() const { return static_cast<Index>(coordinates.size() / 3); }
  Index element_count() const {
    return static_cast<Index>(elements.size() / static_cast<std::size_t>(dimension + 1));
  }
  Index edge_count() const { return static_cast<Index>(edges.size() / 2); }
  Index boundary_face_count() const {
    return static_cast<Index>(boundary_faces.size() / static_cast<std::size_t>(dimension));
  }

  Vec3 node(Index n) const {
    return {coordinates[3 * n], coordinates[3 * n + 1], coordinates[3 * n + 2]};
  }
  std::span<const Index> element_nodes(Index e) const {
    const auto k = static_cast<std::size_t>(dimension + 1);
    return {elements.data() + k * static_cast<std::size_t>(e), k};
  }
  // ∇N of local node `local` in element `e` (constant per P1 element).
  Vec3 shape_gradient(Index e, int local) const {
    const std::size_t o = 3 * (static_cast<std::size_t>(e) * (dimension + 1) + local);
    return {shape_gradients[o], shape_gradients[o + 1], shape_gradients[o + 2]};
  }
  std::span<const Index> face_nodes(Index f) const {
    const auto k = static_cast<std::size_t>(dimension);
    return {boundary_faces.data() + k * static_cast<std::size_t>(f), k};
  }
  Vec3 face_normal(Index f) const {
    return {boundary_face_normals[3 * f], boundary_face_normals[3 * f + 1],
            boundary_face_normals[3 * f + 2]};
  }

  // The named boundary or region, or nullptr.
  const NamedGroup* find_boundary(std::string_view name) const;
  const NamedGroup* find_region(std::string_view name) const;
  // Sorted, unique nodes of a named boundary; throws core::InputError naming the known
  // boundaries when `name` is not one of them.
  std::vector<Index> boundary_nodes(std::string_view name) const;
  // Nodes on any exterior face (sorted, unique).
  std::vector<Index> all_boundary_nodes() const;
};

// Sum of the volumes of the elements containing each node, |Ω_b| in thesis Eq. (4.73).
std::vector<double> nodal_volumes(const Mesh& mesh);

// Recomputes mesh.element_sizes with another definition.
void set_element_size_definition(Mesh& mesh, ElementSizeDefinition definition);

std::string_view to_string(ElementSizeDefinition definition);

}  // namespace riley::mesh

// Structured box meshes: geometry, topology and boundary of the Mesh, checked against exact
// values (volumes, areas, counts, the Euler characteristic) and identities of P1 elements.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "mesh/box_mesh.hpp"
#include "mesh/quality.hpp"

using namespace riley;
using namespace riley::mesh;

namespace {

// χ = V − E + F − T (3D) or V − E + F (2D): 1 for a mesh of a ball or disc.
long long euler_characteristic(const Mesh& m) {
  const long long faces_per_element = m.nodes_per_element();
  const long long interior_and_exterior = faces_per_element * m.element_count();
  long long unmatched = 0;
  for (const Index nb : m.element_neighbours) unmatched += nb < 0 ? 1 : 0;
  const long long faces = (interior_and_exterior + unmatched) / 2;
  if (m.dimension == 2) return m.node_count() - m.edge_count() + m.element_count();
  return m.node_count() - m.edge_count() + faces - m.element_count();
}

// Σ_k ∇N_k = 0 and Σ_k x_k ⊗ ∇N_k = I: P1 shape functions sum to one and reproduce x.
void expect_p1_identities(const Mesh& m) {
  const int d = m.dimension;
  for (Index e = 0; e < m.element_count(); ++e) {
    Vec3 sum = Vec3::Zero();
    Mat3 reproduction = Mat3::Zero();
    for (int k = 0; k <= d; ++k) {
      sum += m.shape_gradient(e, k);
      reproduction += m.node(m.element_nodes(e)[k]) * m.shape_gradient(e, k).transpose();
    }
    Mat3 identity = Mat3::Identity();
    if (d == 2) identity(2, 2) = 0.0;
    // Round-off: gradients ~ 1/h, coordinates ~ L: errors ~ 1e-16 · L/h ≲ 1e-13 here.
    ASSERT_LT(sum.norm() * m.element_sizes[e], 1e-12) << "element " << e;
    ASSERT_LT((reproduction - identity).norm(), 1e-12) << "element " << e;
  }
}

void expect_neighbours_symmetric(const Mesh& m) {
  const int per = m.nodes_per_element();
  for (Index e = 0; e < m.element_count(); ++e) {
    for (int k = 0; k < per; ++k) {
      const Index f = m.element_neighbours[e * per + k];
      if (f < 0) continue;
      // f must list e, and the shared face is e's nodes without local node k.
      bool back = false;
      for (int j = 0; j < per; ++j) back = back || m.element_neighbours[f * per + j] == e;
      ASSERT_TRUE(back) << e << " → " << f;
      std::set<Index> face, other(m.element_nodes(f).begin(), m.element_nodes(f).end());
      for (int j = 0; j < per; ++j) {
        if (j != k) face.insert(m.element_nodes(e)[j]);
      }
      for (const Index n : face) ASSERT_TRUE(other.count(n)) << e << " / " << f;
    }
  }
}

double side_area(const Mesh& m, const std::string& name) {
  double area = 0.0;
  for (const Index f : m.find_boundary(name)->members) area += m.boundary_face_areas[f];
  return area;
}

}  // namespace

TEST(BoxMesh, KuhnCubeHasExactGeometryAndCounts) {
  const int n = 5;
  BoxSpec spec;
  spec.cells = {n, n, n};
  spec.upper = Vec3(4, 4, 4);
  const Mesh m = make_box_mesh(spec);
  EXPECT_EQ(m.dimension, 3);
  EXPECT_EQ(m.node_count(), (n + 1) * (n + 1) * (n + 1));
  EXPECT_EQ(m.element_count(), 6 * n * n * n);
  // Axis edges 3n(n+1)², one diagonal per square face 3n²(n+1), one body diagonal per cube.
  EXPECT_EQ(m.edge_count(), 3 * n * (n + 1) * (n + 1) + 3 * n * n * (n + 1) + n * n * n);
  EXPECT_EQ(m.boundary_face_count(), 6 * 2 * n * n);
  EXPECT_EQ(euler_characteristic(m), 1);
  const double cell = std::pow(4.0 / n, 3);
  double total = 0.0;
  for (const double v : m.element_volumes) {
    EXPECT_NEAR(v, cell / 6, 1e-14);
    total += v;
  }
  EXPECT_NEAR(total, 64.0, 1e-12);
  expect_p1_identities(m);
  expect_neighbours_symmetric(m);
  // Element size: longest edge of a Kuhn tetrahedron is the cube's body diagonal.
  for (const double h : m.element_sizes) EXPECT_NEAR(h, std::sqrt(3.0) * 4.0 / n, 1e-13);
}

TEST(BoxMesh, BoundaryFacesHaveOutwardNormalsAndNamedSides) {
  BoxSpec spec;
  spec.cells = {3, 4, 5};
  spec.upper = Vec3(1, 2, 3);
  spec.jitter = 0.2;
  const Mesh m = make_box_mesh(spec);
  const std::pair<std::string, Vec3> sides[] = {{"x_min", {-1, 0, 0}}, {"x_max", {1, 0, 0}},
                                                {"y_min", {0, -1, 0}}, {"y_max", {0, 1, 0}},
                                                {"z_min", {0, 0, -1}}, {"z_max", {0, 0, 1}}};
  std::size_t named_faces = 0;
  for (const auto& [name, normal] : sides) {
    const NamedGroup* side = m.find_boundary(name);
    ASSERT_NE(side, nullptr) << name;
    named_faces += side->members.size();
    for (const Index f : side->members)
      EXPECT_LT((m.face_normal(f) - normal).norm(), 1e-14) << name;
  }
  EXPECT_EQ(named_faces, static_cast<std::size_t>(m.boundary_face_count()));
  EXPECT_NEAR(side_area(m, "x_min"), 6.0, 1e-13);
  EXPECT_NEAR(side_area(m, "y_max"), 3.0, 1e-13);
  EXPECT_NEAR(side_area(m, "z_min"), 2.0, 1e-13);
  // The right-hand normal of the ordered face nodes agrees with the stored outward normal.
  for (Index f = 0; f < m.boundary_face_count(); ++f) {
    const auto nodes = m.face_nodes(f);
    const Vec3 n = (m.node(nodes[1]) - m.node(nodes[0])).cross(m.node(nodes[2]) - m.node(nodes[0]));
    EXPECT_GT(n.dot(m.face_normal(f)), 0.0);
  }
  EXPECT_EQ(m.boundary_nodes("x_min").size(), 5u * 6u);
  EXPECT_THROW(m.boundary_nodes("inlet"), core::InputError);
  expect_p1_identities(m);
  expect_neighbours_symmetric(m);
  EXPECT_EQ(euler_characteristic(m), 1);
}

TEST(BoxMesh, AdjacencyListsAreConsistent) {
  BoxSpec spec;
  spec.cells = {4, 3, 2};
  spec.split = BoxSplit::five_alternating;
  const Mesh m = make_box_mesh(spec);
  EXPECT_EQ(m.element_count(), 5 * 24);
  EXPECT_EQ(euler_characteristic(m), 1);  // conforming: every interior face is matched
  EXPECT_EQ(m.boundary_face_count(), 2 * (12 + 8 + 6) * 2);
  for (Index e = 0; e < m.element_count(); ++e) {
    for (const Index n : m.element_nodes(e)) {
      const auto row = m.node_elements.row(n);
      EXPECT_TRUE(std::binary_search(row.begin(), row.end(), e));
    }
  }
  EXPECT_EQ(m.node_elements.items.size(), 4u * m.element_count());
  for (Index a = 0; a < m.node_count(); ++a) {
    const auto row = m.node_neighbours.row(a);
    EXPECT_TRUE(std::binary_search(row.begin(), row.end(), a));
    for (const Index b : row) {
      const auto back = m.node_neighbours.row(b);
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), a));
    }
  }
  const std::vector<double> nodal = nodal_volumes(m);
  double sum = 0.0;
  for (const double v : nodal) sum += v;
  EXPECT_NEAR(sum, 4.0, 1e-13);  // every element counted by its 4 nodes, box volume 1
  expect_p1_identities(m);
  expect_neighbours_symmetric(m);
}

TEST(BoxMesh, NonConformingFiveSplitLeavesInteriorFacesUnmatched) {
  BoxSpec spec;
  spec.cells = {3, 3, 3};
  spec.split = BoxSplit::five_uniform;
  const Mesh m = make_box_mesh(spec);
  double total = 0.0;
  for (const double v : m.element_volumes) total += v;
  EXPECT_NEAR(total, 1.0, 1e-14);  // still a partition of the box
  std::size_t on_sides = 0;
  for (const NamedGroup& g : m.boundaries) on_sides += g.members.size();
  EXPECT_EQ(on_sides, 6u * 9u * 2u);
  // Every interior cube face has crossing diagonals: its 2 + 2 triangles have no neighbour.
  const std::size_t interior_cube_faces = 3 * 2 * 9;
  EXPECT_EQ(static_cast<std::size_t>(m.boundary_face_count()), on_sides + 4 * interior_cube_faces);
}

TEST(BoxMesh, SquareMeshesIn2D) {
  for (const BoxSplit split : {BoxSplit::right_diagonal, BoxSplit::alternating_diagonal}) {
    BoxSpec spec;
    spec.cells = {4, 6, 0};
    spec.upper = Vec3(2, 3, 0);
    spec.split = split;
    const Mesh m = make_box_mesh(spec);
    EXPECT_EQ(m.dimension, 2);
    EXPECT_EQ(m.element_count(), 48);
    EXPECT_EQ(m.node_count(), 35);
    EXPECT_EQ(euler_characteristic(m), 1);
    EXPECT_EQ(m.boundary_face_count(), 20);
    double total = 0.0;
    for (const double v : m.element_volumes) total += v;
    EXPECT_NEAR(total, 6.0, 1e-13);
    EXPECT_NEAR(side_area(m, "x_max"), 3.0, 1e-14);
    EXPECT_NEAR(side_area(m, "y_min"), 2.0, 1e-14);
    for (const Index f : m.find_boundary("y_min")->members) {
      EXPECT_LT((m.face_normal(f) - Vec3(0, -1, 0)).norm(), 1e-15);
    }
    expect_p1_identities(m);
    expect_neighbours_symmetric(m);
  }
}

TEST(MeshQuality, AspectRatioOfKnownSimplices) {
  BoxSpec spec;
  spec.cells = {2, 2, 2};
  const QualityReport q = quality_report(make_box_mesh(spec));
  // Kuhn tetrahedron (edges 1,1,1,√2,√2,√3; faces 1/2,1/2,√2/2,√2/2; volume 1/6):
  // inradius 3V/S = 1/(2(1+√2)), aspect = √3 / (2√6 · r) = (1 + √2)/√2.
  EXPECT_NEAR(q.max_aspect_ratio, (1 + std::sqrt(2.0)) / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(q.mean_aspect_ratio, (1 + std::sqrt(2.0)) / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(q.min_volume, 1.0 / 48, 1e-15);
  EXPECT_NEAR(q.total_volume, 1.0, 1e-14);
  BoxSpec square;
  square.split = BoxSplit::right_diagonal;
  square.cells = {3, 3, 0};
  // Right isosceles triangle, legs 1: inradius 2A/P = 1/(2+√2), aspect √2 / (2√3 r) = (1+√2)/√3.
  EXPECT_NEAR(quality_report(make_box_mesh(square)).max_aspect_ratio,
              (1 + std::sqrt(2.0)) / std::sqrt(3.0), 1e-12);
}

TEST(MeshGeometry, ElementSizeDefinitions) {
  BoxSpec spec;
  spec.cells = {1, 1, 1};
  Mesh m = make_box_mesh(spec);
  set_element_size_definition(m, ElementSizeDefinition::equal_volume_regular_simplex);
  // Volume 1/6: regular tetrahedron edge s with s³/(6√2) = 1/6 → s = 2^(1/6).
  for (const double h : m.element_sizes) EXPECT_NEAR(h, std::pow(2.0, 1.0 / 6.0), 1e-14);
}

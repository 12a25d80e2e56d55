// The gmsh MSH 4.1 reader, on a hand-written file (exact expected arrays) and on meshes made by
// gmsh from examples/recovery/*.geo (ASCII and binary of the same mesh must read identically;
// volumes, areas and the Euler characteristic are known exactly).
#include <gtest/gtest.h>

#include "mesh/gmsh_reader.hpp"
#include "mesh/quality.hpp"
#include "mesh_test_support.hpp"

using namespace riley;
using namespace riley::mesh;
using riley::mesh::testing::gmsh_mesh;
using riley::mesh::testing::write_text;

namespace {

// Two tetrahedra sharing the face (20, 30, 40), with sparse node tags, a physical surface on
// two faces of the first tetrahedron, a physical volume, a line and a point (ignored).
constexpr const char* two_tetrahedra = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
3
2 11 "bottom"
2 12 "side"
3 21 "fluid"
$EndPhysicalNames
$Entities
1 1 2 1
1 0 0 0 0
1 0 0 0 1 0 0 0 0
1 0 0 0 1 1 0 1 11 0
2 0 0 0 1 1 1 1 12 0
1 0 0 0 1 1 1 1 21 0
$EndEntities
$Nodes
2 5 10 50
0 1 0 1
10
0 0 0
3 1 0 4
20
30
40
50
1 0 0
0 1 0
0 0 1
1 1 1
$EndNodes
$Elements
5 6 1 6
0 1 15 1
1 10
1 1 1 1
2 10 20
2 1 2 1
3 10 30 20
2 2 2 1
4 10 20 40
3 1 4 2
5 10 20 30 40
6 20 50 30 40
$EndElements
)";

double total_volume(const Mesh& m) {
  double v = 0.0;
  for (const double x : m.element_volumes) v += x;
  return v;
}

double boundary_area(const Mesh& m, const std::string& name) {
  double a = 0.0;
  for (const Index f : m.find_boundary(name)->members) a += m.boundary_face_areas[f];
  return a;
}

}  // namespace

TEST(GmshReader, HandWrittenFileReadsExactly) {
  const Mesh m = read_gmsh(write_text("two.msh", two_tetrahedra));
  EXPECT_EQ(m.dimension, 3);
  ASSERT_EQ(m.node_count(), 5);
  EXPECT_EQ(m.node(4), Vec3(1, 1, 1));  // tag 50 → index 4 (file order)
  ASSERT_EQ(m.element_count(), 2);
  EXPECT_EQ(std::vector<Index>(m.elements.begin(), m.elements.end()),
            (std::vector<Index>{0, 1, 2, 3, 1, 4, 2, 3}));
  EXPECT_NEAR(m.element_volumes[0], 1.0 / 6, 1e-15);
  // (1,0,0),(1,1,1),(0,1,0),(0,0,1): volume |(0,1,1)·((-1,1,0)×(-1,0,1))| / 6 = 1/3.
  EXPECT_NEAR(m.element_volumes[1], 1.0 / 3, 1e-15);
  EXPECT_EQ(m.element_neighbours[0 * 4 + 0], 1);  // face opposite node 10 is shared
  EXPECT_EQ(m.element_neighbours[1 * 4 + 1], 0);  // face opposite node 50
  EXPECT_EQ(m.boundary_face_count(), 6);
  ASSERT_EQ(m.boundaries.size(), 2u);
  EXPECT_EQ(m.boundaries[0].name, "bottom");
  EXPECT_EQ(m.boundaries[0].physical_tag, 11);
  ASSERT_EQ(m.boundaries[0].members.size(), 1u);
  EXPECT_LT((m.face_normal(m.boundaries[0].members[0]) - Vec3(0, 0, -1)).norm(), 1e-15);
  EXPECT_EQ(m.boundaries[1].name, "side");
  EXPECT_LT((m.face_normal(m.boundaries[1].members[0]) - Vec3(0, -1, 0)).norm(), 1e-15);
  ASSERT_EQ(m.regions.size(), 1u);
  EXPECT_EQ(m.regions[0].name, "fluid");
  EXPECT_EQ(m.regions[0].members, (std::vector<Index>{0, 1}));
}

TEST(GmshReader, GmshCubeAsciiAndBinaryAgree) {
  const auto ascii = gmsh_mesh("cube.geo", {{"L", 4}, {"n", 5}});
  // The same mesh re-written in binary (gmsh -bin meshes differently, so convert instead).
  const auto binary = ascii.parent_path() / "cube_binary.msh";
  convert_msh(ascii, binary, MshEncoding::binary);
  const Mesh a = read_gmsh(ascii);
  const Mesh b = read_gmsh(binary);
  ASSERT_EQ(a.node_count(), b.node_count());
  ASSERT_EQ(a.element_count(), b.element_count());
  EXPECT_GT(a.element_count(), 500);
  // gmsh writes 16 significant digits in ASCII: coordinates agree to ~1e-16 relative.
  for (std::size_t i = 0; i < a.coordinates.size(); ++i)
    ASSERT_NEAR(a.coordinates[i], b.coordinates[i], 1e-14);
  EXPECT_EQ(a.elements, b.elements);
  for (const Mesh* m : {&a, &b}) {
    // A polyhedral box is meshed exactly: the volumes add up to 4³ up to round-off.
    EXPECT_NEAR(total_volume(*m), 64.0, 1e-11);
    ASSERT_EQ(m->boundaries.size(), 6u);
    std::size_t named = 0;
    for (const NamedGroup& g : m->boundaries) {
      EXPECT_NEAR(boundary_area(*m, g.name), 16.0, 1e-12) << g.name;
      named += g.members.size();
    }
    EXPECT_EQ(named, static_cast<std::size_t>(m->boundary_face_count()));
    for (const Index f : m->find_boundary("x_max")->members) {
      EXPECT_LT((m->face_normal(f) - Vec3(1, 0, 0)).norm(), 1e-12);
    }
    ASSERT_EQ(m->regions.size(), 1u);
    EXPECT_EQ(m->regions[0].members.size(), static_cast<std::size_t>(m->element_count()));
    // Euler characteristic of a ball: V − E + F − T = 1.
    const long long faces = (4LL * m->element_count() + m->boundary_face_count()) / 2;
    EXPECT_EQ(m->node_count() - m->edge_count() + faces - m->element_count(), 1);
  }
}

TEST(GmshReader, NonConvexDomainWithHole) {
  const Mesh m = read_gmsh(gmsh_mesh("cube_with_hole.geo", {{"n", 6}}));
  // The cube minus a 0.4 × 0.4 channel through it: volume 1 − 0.16; surface
  // 6 − 2·0.16 (channel openings) + 4·0.4 (channel walls).
  EXPECT_NEAR(total_volume(m), 0.84, 1e-12);
  EXPECT_NEAR(boundary_area(m, "walls"), 6.0 - 0.32 + 1.6, 1e-12);
  // A solid torus has Euler characteristic 0.
  const long long faces = (4LL * m.element_count() + m.boundary_face_count()) / 2;
  EXPECT_EQ(m.node_count() - m.edge_count() + faces - m.element_count(), 0);
  const QualityReport q = quality_report(m);
  EXPECT_GT(q.min_volume, 0.0);
  EXPECT_LT(q.max_aspect_ratio, 20.0);  // HXT meshes of simple solids are well shaped
}

TEST(GmshReader, SquareIn2D) {
  const Mesh m = read_gmsh(gmsh_mesh("square.geo", {{"L", 1}, {"n", 8}}, 2));
  EXPECT_EQ(m.dimension, 2);
  EXPECT_NEAR(total_volume(m), 1.0, 1e-13);
  for (const char* side : {"x_min", "x_max", "y_min", "y_max"})
    EXPECT_NEAR(boundary_area(m, side), 1.0, 1e-13);
  for (const Index f : m.find_boundary("y_max")->members) {
    EXPECT_LT((m.face_normal(f) - Vec3(0, 1, 0)).norm(), 1e-13);
  }
  for (const double z : m.shape_gradients) (void)z;
  for (Index n = 0; n < m.node_count(); ++n) EXPECT_EQ(m.node(n).z(), 0.0);
  EXPECT_EQ(m.node_count() - m.edge_count() + m.element_count(), 1);
}

// Bad meshes are rejected with an InputError that names the file and says what is wrong.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "mesh/box_mesh.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh_test_support.hpp"

using namespace riley;
using namespace riley::mesh;
using riley::mesh::testing::write_text;

namespace {

const std::string header = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";

std::string nodes_section(const std::string& coordinates_block, int count) {
  std::string tags;
  for (int i = 1; i <= count; ++i) tags += std::to_string(i) + "\n";
  return "$Nodes\n1 " + std::to_string(count) + " 1 " + std::to_string(count) + "\n3 1 0 " +
         std::to_string(count) + "\n" + tags + coordinates_block + "$EndNodes\n";
}

const std::string unit_tet_nodes = nodes_section("0 0 0\n1 0 0\n0 1 0\n0 0 1\n", 4);

std::string elements_section(const std::string& type_and_lines, int count) {
  return "$Elements\n1 " + std::to_string(count) + " 1 " + std::to_string(count) + "\n" +
         type_and_lines + "$EndElements\n";
}

// The message of the InputError thrown when reading `text`.
std::string read_error(const std::string& name, const std::string& text) {
  try {
    read_gmsh(write_text(name, text));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(MeshErrors, OldFormatVersionIsNamed) {
  const std::string msg = read_error("v22.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n");
  EXPECT_NE(msg.find("v22.msh:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2.2 is not supported"), std::string::npos) << msg;
  EXPECT_NE(msg.find("msh41"), std::string::npos) << msg;  // says how to convert
}

TEST(MeshErrors, NotAGmshFile) {
  EXPECT_NE(read_error("junk.msh", "hello\n").find("must start with $MeshFormat"),
            std::string::npos);
}

TEST(MeshErrors, MissingSections) {
  const std::string elements = elements_section("3 1 4 1\n1 1 2 3 4\n", 1);
  EXPECT_NE(read_error("no_nodes.msh", header + elements).find("missing $Nodes"),
            std::string::npos);
  EXPECT_NE(read_error("no_elements.msh", header + unit_tet_nodes).find("missing $Elements"),
            std::string::npos);
}

TEST(MeshErrors, NoVolumeElements) {
  const std::string lines = elements_section("1 1 1 2\n1 1 2\n2 2 3\n", 2);
  const std::string msg = read_error("lines.msh", header + unit_tet_nodes + lines);
  EXPECT_NE(msg.find("no volume elements"), std::string::npos) << msg;
}

TEST(MeshErrors, InvertedTetrahedronIsReportedWithItsTagAndVolume) {
  const std::string msg = read_error(
      "inverted.msh", header + unit_tet_nodes + elements_section("3 1 4 1\n7 1 3 2 4\n", 1));
  EXPECT_NE(msg.find("inverted.msh"), std::string::npos) << msg;
  EXPECT_NE(msg.find("element 7 (gmsh tag) is inverted"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-1.666667e-01"), std::string::npos) << msg;  // signed volume −1/6
}

TEST(MeshErrors, DegenerateTetrahedron) {
  const std::string flat = nodes_section("0 0 0\n1 0 0\n0 1 0\n1 1 0\n", 4);
  const std::string msg =
      read_error("flat.msh", header + flat + elements_section("3 1 4 1\n9 1 2 3 4\n", 1));
  EXPECT_NE(msg.find("element 9 (gmsh tag) is degenerate"), std::string::npos) << msg;
}

TEST(MeshErrors, IsolatedNode) {
  const std::string five = nodes_section("0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 5 5\n", 5);
  const std::string msg =
      read_error("isolated.msh", header + five + elements_section("3 1 4 1\n1 1 2 3 4\n", 1));
  EXPECT_NE(msg.find("1 isolated node(s)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("node 5 (gmsh tag) at (5, 5, 5)"), std::string::npos) << msg;
}

TEST(MeshErrors, UnknownNodeTag) {
  const std::string msg = read_error(
      "unknown.msh", header + unit_tet_nodes + elements_section("3 1 4 1\n1 1 2 3 99\n", 1));
  EXPECT_NE(msg.find("node tag 99"), std::string::npos) << msg;
}

TEST(MeshErrors, BadNumberGivesTheLine) {
  const std::string bad = nodes_section("0 0 0\n1 0 0\n0 x 0\n0 0 1\n", 4);
  const std::string msg = read_error("bad.msh", header + bad);
  EXPECT_NE(msg.find("bad.msh:13"), std::string::npos) << msg;
  EXPECT_NE(msg.find("found 'x'"), std::string::npos) << msg;
}

TEST(MeshErrors, TruncatedFile) {
  const std::string msg = read_error("cut.msh", header + "$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n");
  EXPECT_NE(msg.find("unexpected end of file"), std::string::npos) << msg;
}

TEST(MeshErrors, WrongCountsAreCaughtAtTheSectionEnd) {
  const std::string msg =
      read_error("count.msh",
                 header + unit_tet_nodes + elements_section("3 1 4 1\n1 1 2 3 4\n2 1 2 3 4\n", 1));
  EXPECT_NE(msg.find("expected $EndElements"), std::string::npos) << msg;
}

TEST(MeshErrors, MixedOrientationIn2DIsAnInvertedElement) {
  MeshInput input;
  input.dimension = 2;
  input.source = "mixed";
  input.coordinates = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  input.elements = {0, 1, 2, 0, 3,
                    2, 0, 1, 3};  // 2 counter-clockwise (one overlapping), 1 clockwise
  EXPECT_THROW(build_mesh(input), core::InputError);
  // All clockwise: reoriented.
  MeshInput clockwise;
  clockwise.dimension = 2;
  clockwise.coordinates = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  clockwise.elements = {0, 2, 1, 0, 3, 2};
  const Mesh m = build_mesh(clockwise);
  EXPECT_NEAR(m.element_volumes[0] + m.element_volumes[1], 1.0, 1e-15);
  clockwise.elements = {0, 2, 1, 0, 3, 2};
  BuildOptions strict;
  strict.planar_orientation = PlanarOrientation::require_positive;
  EXPECT_THROW(build_mesh(clockwise, strict), core::InputError);
}

TEST(MeshErrors, OverlappingElementsShareAFaceThreeTimes) {
  MeshInput input;
  input.source = "overlap";
  input.coordinates = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1};
  input.elements = {0, 1, 2, 3, 0, 1, 2, 3, 0, 2, 1, 4};
  const std::string msg = [&] {
    try {
      build_mesh(input);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }();
  EXPECT_NE(msg.find("shared by more than two elements"), std::string::npos) << msg;
}

TEST(MeshErrors, TwoDimensionalMeshOutOfPlane) {
  MeshInput input;
  input.dimension = 2;
  input.coordinates = {0, 0, 0, 1, 0, 0, 0, 1, 0.5};
  input.elements = {0, 1, 2};
  EXPECT_THROW(build_mesh(input), core::InputError);
}

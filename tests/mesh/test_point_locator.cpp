// The point locator must never lose or mislocate a point: checked against brute force over all
// elements on small meshes (10^6 random points, plus points exactly on vertices, edges and
// faces), and along random walks with hints on large meshes (the answer is verified by its own
// barycentric coordinates, and inside/outside against the analytic domain).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mesh/box_mesh.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh/point_locator.hpp"
#include "mesh_test_support.hpp"

using namespace riley;
using namespace riley::mesh;

namespace {

constexpr double tolerance = 1e-12;  // PointLocatorOptions default

double min_barycentric(const PointLocator& locator, const Mesh& m, Index e, const Vec3& x) {
  const auto lambda = locator.barycentric(e, x);
  return *std::min_element(lambda.begin(), lambda.begin() + m.nodes_per_element());
}

// Brute force: the largest λ_min over all elements.
double best_min_barycentric(const PointLocator& locator, const Mesh& m, const Vec3& x) {
  double best = -1e300;
  for (Index e = 0; e < m.element_count(); ++e)
    best = std::max(best, min_barycentric(locator, m, e, x));
  return best;
}

// Compares one answer with the brute-force truth; returns false on a lost or wrong point.
bool location_is_right(const PointLocator& locator, const Mesh& m, const Vec3& x,
                       const PointLocation& found) {
  const double truth = best_min_barycentric(locator, m, x);
  if (found.found()) {
    // The element must contain the point, and the returned coordinates must be its own.
    const double own = min_barycentric(locator, m, found.element, x);
    return own >= -tolerance &&
           std::abs(own - *std::min_element(found.barycentric.begin(),
                                            found.barycentric.begin() + m.nodes_per_element())) <
               1e-15;
  }
  return truth < -tolerance;  // "outside" only if no element contains it
}

std::vector<Vec3> points_on_simplices(const Mesh& m, std::mt19937_64& random) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> points;
  for (Index e = 0; e < m.element_count(); ++e) {
    const auto nodes = m.element_nodes(e);
    const int d = m.dimension;
    for (int a = 0; a <= d; ++a) {
      points.push_back(m.node(nodes[a]));  // vertex
      for (int b = a + 1; b <= d; ++b) {
        const double t = u(random);
        points.push_back((1 - t) * m.node(nodes[a]) + t * m.node(nodes[b]));  // on an edge
        points.push_back(0.5 * (m.node(nodes[a]) + m.node(nodes[b])));        // edge midpoint
        for (int c = b + 1; c <= d && d == 3; ++c) {
          double s = u(random), r = u(random);
          if (s + r > 1) s = 1 - s, r = 1 - r;
          points.push_back((1 - s - r) * m.node(nodes[a]) + s * m.node(nodes[b]) +
                           r * m.node(nodes[c]));
        }
      }
    }
  }
  return points;
}

}  // namespace

TEST(PointLocator, MillionRandomPointsAgreeWithBruteForce) {
  BoxSpec spec;
  spec.cells = {2, 2, 2};
  spec.jitter = 0.3;
  const Mesh m = make_box_mesh(spec);
  const PointLocator locator(m);
  std::mt19937_64 random(42);
  // Points in a box 10% larger than the mesh: about 1 − 1/1.331 = 25% of them are outside.
  std::uniform_real_distribution<double> coordinate(-0.05, 1.05);
  const int count = 1'000'000;
  std::vector<double> xyz(3 * static_cast<std::size_t>(count));
  for (double& c : xyz) c = coordinate(random);
  std::vector<PointLocation> found;
  locator.locate_all(xyz, {}, found);
  int wrong = 0;
  int outside = 0;
  for (int i = 0; i < count; ++i) {
    const Vec3 x(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    wrong += location_is_right(locator, m, x, found[i]) ? 0 : 1;
    outside += found[i].found() ? 0 : 1;
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_NEAR(outside / static_cast<double>(count), 1.0 - 1.0 / (1.1 * 1.1 * 1.1), 0.005);
}

TEST(PointLocator, PointsOnVerticesEdgesAndFacesAreNeverLost) {
  for (const BoxSplit split :
       {BoxSplit::kuhn_six, BoxSplit::five_uniform, BoxSplit::right_diagonal}) {
    BoxSpec spec;
    spec.cells = {3, 3, 3};
    spec.split = split;
    spec.jitter = split == BoxSplit::five_uniform ? 0.0 : 0.25;
    const Mesh m = make_box_mesh(spec);
    const PointLocator locator(m);
    std::mt19937_64 random(7);
    const std::vector<Vec3> points = points_on_simplices(m, random);
    Index hint = 0;
    for (const Vec3& x : points) {
      // Without a hint (bin search) and with a walk from the previous answer.
      const PointLocation a = locator.locate(x);
      const PointLocation b = locator.locate(x, hint);
      ASSERT_TRUE(a.found() && b.found()) << x.transpose();
      ASSERT_GE(min_barycentric(locator, m, a.element, x), -tolerance);
      ASSERT_GE(min_barycentric(locator, m, b.element, x), -tolerance);
      hint = b.element;
    }
  }
}

TEST(PointLocator, NonConvexDomainAgainstBruteForce) {
  const Mesh m = read_gmsh(riley::mesh::testing::gmsh_mesh("cube_with_hole.geo", {{"n", 4}}));
  const PointLocator locator(m);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> coordinate(-0.1, 1.1);
  Index hint = 0;
  int wrong = 0;
  for (int i = 0; i < 20'000; ++i) {
    const Vec3 x(coordinate(random), coordinate(random), coordinate(random));
    const PointLocation walked = locator.locate(x, hint);  // walks often cross the channel
    wrong += location_is_right(locator, m, x, walked) ? 0 : 1;
    wrong += location_is_right(locator, m, x, locator.locate(x)) ? 0 : 1;
    if (walked.found()) hint = walked.element;
  }
  EXPECT_EQ(wrong, 0);
}

namespace {

// Random trajectories of `count` steps of length ~step through [-0.02, 1.02]³, located with the
// previous answer as hint. Every answer is checked against `inside` (analytic domain) and its
// own barycentric coordinates; points within `margin` of the domain boundary are not judged.
template <typename Inside>
void walk_trajectories(const Mesh& m, Inside inside, int count, double step, double margin) {
  const PointLocator locator(m);
  std::mt19937_64 random(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec3 x(u(random), u(random), u(random));
  Index hint = -1;
  int lost = 0, mislocated = 0, judged = 0;
  for (int i = 0; i < count; ++i) {
    if (i % 1000 == 0) x = Vec3(u(random), u(random), u(random));  // a new trajectory
    x += step * Vec3(normal(random), normal(random), normal(random));
    x = x.cwiseMax(Vec3::Constant(-0.02)).cwiseMin(Vec3::Constant(1.02));
    const PointLocation p = locator.locate(x, hint);
    if (p.found()) {
      hint = p.element;
      mislocated += min_barycentric(locator, m, p.element, x) >= -tolerance ? 0 : 1;
    }
    const int truth = inside(x, margin);  // 1 inside, 0 outside, -1 too close to judge
    if (truth < 0) continue;
    ++judged;
    if ((truth == 1) != p.found()) ++lost;
  }
  EXPECT_EQ(lost, 0);
  EXPECT_EQ(mislocated, 0);
  EXPECT_GT(judged, count * 9 / 10);
}

int inside_unit_cube(const Vec3& x, double margin) {
  const double distance = std::min((x).minCoeff(), (Vec3::Ones() - x).minCoeff());  // > 0 inside
  if (std::abs(distance) < margin) return -1;
  return distance > 0 ? 1 : 0;
}

}  // namespace

TEST(PointLocator, WalkOnALargeJitteredBox) {
  BoxSpec spec;
  spec.cells = {30, 30, 30};  // 162,000 tetrahedra
  spec.jitter = 0.25;
  const Mesh m = make_box_mesh(spec);
  // Steps of ~1.5 cells: the walk crosses a few elements per query.
  walk_trajectories(m, inside_unit_cube, 1'000'000, 0.05, 1e-9);
}

TEST(PointLocator, WalkInANonConvexGmshMesh) {
  const Mesh m = read_gmsh(riley::mesh::testing::gmsh_mesh("cube_with_hole.geo", {{"n", 12}}));
  auto inside = [](const Vec3& x, double margin) {
    const int cube = inside_unit_cube(x, margin);
    // The channel [0.3, 0.7]² × R is removed.
    const double channel =
        std::min({x.x() - 0.3, 0.7 - x.x(), x.y() - 0.3, 0.7 - x.y()});  // > 0 inside it
    if (cube < 0 || std::abs(channel) < margin) return -1;
    return cube == 1 && channel < 0 ? 1 : 0;
  };
  // Faces of the gmsh mesh are planar to round-off: judge points at ≥ 1e-9 from them.
  walk_trajectories(m, inside, 300'000, 0.05, 1e-9);
}

TEST(PointLocator, TwoDimensional) {
  BoxSpec spec;
  spec.cells = {7, 5, 0};
  spec.split = BoxSplit::alternating_diagonal;
  spec.jitter = 0.2;
  const Mesh m = make_box_mesh(spec);
  const PointLocator locator(m);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> coordinate(-0.1, 1.1);
  int wrong = 0;
  Index hint = -1;
  for (int i = 0; i < 100'000; ++i) {
    const Vec3 x(coordinate(random), coordinate(random), 0.0);
    const PointLocation p = locator.locate(x, hint);
    wrong += location_is_right(locator, m, x, p) ? 0 : 1;
    if (p.found()) hint = p.element;
  }
  EXPECT_EQ(wrong, 0);
}

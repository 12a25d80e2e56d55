// Neighbour search and walls: the Verlet list finds exactly the pairs a brute-force search finds
// and carries contact states across rebuilds; triangle closest points report the right feature;
// a sphere on a triangulated plane feels exactly the force of an analytic plane wherever it
// touches (face, edge, vertex: no double counting); walls that move and rotate.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/error.hpp"
#include "dem/contact_model.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/triangle_surface.hpp"

namespace riley::dem {
namespace {

particles::ParticleStore random_cloud(std::size_t n, double side, double a_min, double a_max,
                                      unsigned seed) {
  particles::ParticleStore s;
  s.resize(n, true, true);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, side), r(a_min, a_max);
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = u(rng);
    s.y[i] = u(rng);
    s.z[i] = u(rng);
    s.radius[i] = r(rng);
    s.density[i] = 1000;
    s.id[i] = static_cast<std::int64_t>(i);
  }
  return s;
}

std::set<std::pair<int, int>> brute_force_pairs(const particles::ParticleStore& s, double skin) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double d = Vec3(s.x[j] - s.x[i], s.y[j] - s.y[i], s.z[j] - s.z[i]).norm();
      if (d < s.radius[i] + s.radius[j] + skin) pairs.insert({int(i), int(j)});
    }
  }
  return pairs;
}

TEST(NeighbourList, FindsExactlyTheBruteForcePairs) {
  // Polydisperse (radii 0.5–2 mm) cloud of 3000 particles: every pair within a_i + a_j + skin.
  const auto s = random_cloud(3000, 0.05, 0.5e-3, 2e-3, 3);
  const double skin = 0.3e-3;
  NeighbourList list;
#pragma omp parallel
  list.build(s, s.size(), skin);
  std::set<std::pair<int, int>> found;
  for (std::size_t i = 0; i < s.size(); ++i) {
    int previous = -1;
    for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k) {
      const int j = list.partner(k);
      EXPECT_GT(j, previous);             // rows sorted
      EXPECT_GT(j, static_cast<int>(i));  // half list
      previous = j;
      found.insert({static_cast<int>(i), j});
    }
  }
  EXPECT_EQ(found, brute_force_pairs(s, skin));
  EXPECT_GT(found.size(), 1000u);
}

TEST(NeighbourList, RebuildsOnlyAfterHalfTheSkinAndKeepsStates) {
  auto s = random_cloud(500, 0.02, 1e-3, 1e-3, 5);
  const double skin = 0.2e-3;
  NeighbourList list;
  list.build(s, s.size(), skin);
  ASSERT_GT(list.pair_count(), 0u);
  list.history(0).displacement = Vec3(1, 2, 3);
  list.touching(0) = 1;
  const int partner = list.partner(0);
  EXPECT_FALSE(list.needs_rebuild(s, s.size()));
  s.x[7] += 0.49 * skin;  // less than skin/2
  EXPECT_FALSE(list.needs_rebuild(s, s.size()));
  s.x[7] += 0.02 * skin;  // now beyond
  EXPECT_TRUE(list.needs_rebuild(s, s.size()));
  list.build(s, s.size(), skin);
  // Particle 0's row still holds the same partner first (it did not move), with its state.
  ASSERT_EQ(list.partner(list.row_begin(0)), partner);
  EXPECT_EQ(list.history(list.row_begin(0)).displacement, Vec3(1, 2, 3));
  EXPECT_EQ(list.touching(list.row_begin(0)), 1);
  EXPECT_EQ(list.build_count(), 2);
}

TEST(TriangleSurface, ClosestPointFeatures) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  auto cp = closest_point_on_triangle(Vec3(0.2, 0.2, 1), a, b, c);
  EXPECT_EQ(cp.feature, SurfaceFeature::face);
  EXPECT_NEAR((cp.point - Vec3(0.2, 0.2, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(cp.barycentric[0], 0.6, 1e-15);
  cp = closest_point_on_triangle(Vec3(0.5, -1, 0.3), a, b, c);
  EXPECT_EQ(cp.feature, SurfaceFeature::edge);
  EXPECT_EQ(cp.local, 0);
  EXPECT_NEAR((cp.point - Vec3(0.5, 0, 0)).norm(), 0, 1e-15);
  cp = closest_point_on_triangle(Vec3(1, 1, 0), a, b, c);
  EXPECT_EQ(cp.feature, SurfaceFeature::edge);
  EXPECT_EQ(cp.local, 1);
  EXPECT_NEAR((cp.point - Vec3(0.5, 0.5, 0)).norm(), 0, 1e-15);
  cp = closest_point_on_triangle(Vec3(-1, -1, 5), a, b, c);
  EXPECT_EQ(cp.feature, SurfaceFeature::vertex);
  EXPECT_EQ(cp.local, 0);
  cp = closest_point_on_triangle(Vec3(-0.5, 0.5, 0), a, b, c);
  EXPECT_EQ(cp.feature, SurfaceFeature::edge);
  EXPECT_EQ(cp.local, 2);
}

TEST(TriangleSurface, DegenerateTrianglesAreRefusedWithNumbers) {
  std::vector<Vec3> v{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  try {
    TriangleSurface bad(v, {{0, 1, 3}, {0, 1, 2}}, "bit.msh");
    FAIL() << "accepted a degenerate triangle";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("1 degenerate wall triangle"), std::string::npos) << what;
    EXPECT_NE(what.find("triangle 1 (area 0 m²"), std::string::npos) << what;
    EXPECT_NE(what.find("bit.msh"), std::string::npos) << what;
  }
}

// A square [−1, 1]² in z = 0 cut into a fan of triangles around the vertex (cx, cy).
std::shared_ptr<TriangleSurface> fan_square(double cx, double cy) {
  std::vector<Vec3> v{{cx, cy, 0}, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  return std::make_shared<TriangleSurface>(
      v, std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}});
}

Vec3 wall_force_on(const Wall& wall, const Vec3& x, const Vec3& v, double a) {
  MaterialTable materials;
  materials.add(Material{}, PairProperties{0.5, 0.3, 0.0});
  ContactModel model(materials, {});
  model.add_wall(wall);
  particles::ParticleStore s;
  s.resize(1, true, true);
  s.x[0] = x.x();
  s.y[0] = x.y();
  s.z[0] = x.z();
  s.vx[0] = v.x();
  s.vy[0] = v.y();
  s.vz[0] = v.z();
  s.radius[0] = a;
  s.density[0] = 1000;
  model.compute(s, 1, 0.0);
  EXPECT_LE(model.wall_contact_count(), 1u) << "double counted at " << x.transpose();
  return Vec3(s.ext_fx[0], s.ext_fy[0], s.ext_fz[0]);
}

TEST(TriangleWall, FaceEdgeAndVertexContactsCountOnce) {
  // On a flat triangulated square the force must equal the analytic plane's wherever the sphere
  // touches: inside a face, on an edge shared by two faces, on the vertex shared by four.
  const double a = 0.01;
  const Vec3 v(0.1, 0.0, -0.5);
  const Wall plane = Wall::plane(Vec3::Zero(), Vec3::UnitZ());
  const Wall mesh = Wall::triangles(fan_square(0.0, 0.0));
  for (const Vec3& x :
       {Vec3(0.3, 0.1, 0.99 * a), Vec3(0.3, 0.3, 0.99 * a), Vec3(0.0, 0.0, 0.99 * a),
        Vec3(0.001, -0.002, 0.98 * a), Vec3(0.5, 0.0, 0.995 * a)}) {
    const Vec3 expected = wall_force_on(plane, x, v, a);
    const Vec3 got = wall_force_on(mesh, x, v, a);
    EXPECT_GT(expected.z(), 0);
    EXPECT_NEAR((got - expected).norm(), 0.0, 1e-12 * expected.norm()) << x.transpose();
  }
}

TEST(TriangleWall, ConvexEdgeIsOneContact) {
  // Two faces meeting at a 90° ridge along the y axis (roof z = −|x|): a sphere above the ridge
  // touches the edge once, with the normal from the centre to the ridge.
  std::vector<Vec3> v{{0, -1, 0}, {0, 1, 0}, {-1, -1, -1}, {-1, 1, -1}, {1, -1, -1}, {1, 1, -1}};
  auto roof = std::make_shared<TriangleSurface>(
      v, std::vector<std::array<int, 3>>{{0, 2, 1}, {1, 2, 3}, {0, 1, 4}, {1, 5, 4}});
  const double a = 0.01;
  const Vec3 f = wall_force_on(Wall::triangles(roof), Vec3(0, 0, 0.99 * a), Vec3::Zero(), a);
  EXPECT_NEAR(f.x(), 0.0, 1e-12 * f.norm());
  EXPECT_GT(f.z(), 0.0);
}

TEST(MovingWalls, RotatingDrumDragsTheSphere) {
  // A sphere resting on the inside of a cylinder turning about its axis: the contact point of
  // the wall moves at Ω R_c, so friction pushes the sphere along the wall's motion.
  const double a = 0.01, radius = 0.2;
  Wall drum = Wall::cylinder(Vec3::Zero(), Vec3::UnitY(), radius, true);
  drum.motion.angular_velocity = Vec3(0, 2.0, 0);  // the bottom (z = −R) moves towards −x
  const Vec3 f = wall_force_on(drum, Vec3(0, 0, -radius + 0.99 * a), Vec3::Zero(), a);
  EXPECT_GT(f.z(), 0.0);
  EXPECT_LT(f.x(), 0.0);
  // A translating plane: a sphere at rest feels the damping of the approaching wall.
  Wall piston = Wall::plane(Vec3::Zero(), Vec3::UnitZ());
  piston.motion.velocity = Vec3(0, 0, 1.0);
  const Vec3 at_rest = wall_force_on(Wall::plane(Vec3::Zero(), Vec3::UnitZ()), Vec3(0, 0, 0.99 * a),
                                     Vec3::Zero(), a);
  const Vec3 pushed = wall_force_on(piston, Vec3(0, 0, 0.99 * a), Vec3::Zero(), a);
  EXPECT_GT(pushed.z(), at_rest.z());
  // ... and equals the force on a sphere moving towards a fixed wall at the same speed.
  const Vec3 moving = wall_force_on(Wall::plane(Vec3::Zero(), Vec3::UnitZ()), Vec3(0, 0, 0.99 * a),
                                    Vec3(0, 0, -1.0), a);
  EXPECT_NEAR((pushed - moving).norm(), 0.0, 1e-12 * moving.norm());
}

TEST(MovingWalls, RotatedSurfaceIsWhereTheMotionPutsIt) {
  // The fan square rotated by 90° about the x axis (Ω t = π/2) lies in the plane y = 0 with
  // normal −y... its material points rotate: z → y. A sphere at (0.3, 0.99 a, 0.1) touches it.
  Wall mesh = Wall::triangles(fan_square(0.0, 0.0));
  mesh.motion.angular_velocity = Vec3(std::numbers::pi / 2, 0, 0);
  MaterialTable materials;
  materials.add(Material{}, PairProperties{1.0, 0.0, 0.0});
  ContactModel model(materials, {});
  model.add_wall(mesh);
  particles::ParticleStore s;
  s.resize(1, true, true);
  const double a = 0.01;
  s.x[0] = 0.3;
  s.y[0] = -0.99 * a;
  s.z[0] = 0.1;
  s.radius[0] = a;
  s.density[0] = 1000;
  model.compute(s, 1, 1.0);  // t = 1 s: rotated by π/2, the plane z = 0 is now y = 0
  EXPECT_EQ(model.wall_contact_count(), 1u);
  EXPECT_LT(s.ext_fy[0], 0.0);
  EXPECT_NEAR(s.ext_fx[0], 0.0, 1e-9);
}

}  // namespace
}  // namespace riley::dem

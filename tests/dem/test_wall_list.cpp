// The wall neighbour list (dem/wall_neighbour_list.hpp) against the search of every particle
// against every wall: two identical systems — spheres falling in a rotating drum onto a floor,
// swept by a translating piston and a rotating triangulated plate, past a fixed post — must find
// exactly the same contacts at every step, so their forces agree to the last bit (same contacts
// in the same order, same arithmetic). A missed contact, a spurious one or a lost tangential
// history would break the equality at once. And the bound on a wall's motion that triggers
// rebuilds: a translating plane after skin/2, never a drum turning about its own axis.
#include <gtest/gtest.h>

#include <random>

#include "dem/contact_model.hpp"
#include "dem/hertz_theory.hpp"
#include "dem/velocity_verlet.hpp"
#include "dem/wall_neighbour_list.hpp"

namespace riley::dem {
namespace {

constexpr double kRadius = 1e-3;  // m
constexpr double kSide = 0.04;    // the drum's diameter (m)

// A square plate of side `side` in the plane z = height centred on (cx, cy), cut into n × n
// squares of two triangles each (shared edges and vertices everywhere).
std::shared_ptr<TriangleSurface> plate(double cx, double cy, double height, double side, int n) {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  const double h = side / n;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i)
      v.emplace_back(cx - side / 2 + i * h, cy - side / 2 + j * h, height);
  }
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return std::make_shared<TriangleSurface>(v, t);
}

std::vector<Wall> mixed_walls() {
  const Vec3 axis(kSide / 2, kSide / 2, 0);
  std::vector<Wall> walls;
  walls.push_back(Wall::plane(Vec3::Zero(), Vec3::UnitZ()));  // floor
  Wall piston = Wall::plane(Vec3::Zero(), Vec3::UnitX());     // sweeps towards +x
  piston.motion.velocity = Vec3(0.3, 0, 0);
  walls.push_back(piston);
  Wall drum = Wall::cylinder(axis, Vec3::UnitZ(), kSide / 2, true);  // turns about its axis
  drum.motion.angular_velocity = Vec3(0, 0, 5.0);
  drum.motion.center = axis;
  walls.push_back(drum);
  Wall post = Wall::cylinder(Vec3(kSide / 2, 0, 0.008), Vec3::UnitY(), 0.004, false);
  post.axial_min = 0;
  post.axial_max = kSide;
  walls.push_back(post);
  // A plate turning about the x axis through its centre: its edges sweep through the spheres.
  Wall flap = Wall::triangles(plate(kSide / 2, kSide / 2, 0.014, 0.02, 6));
  flap.motion.angular_velocity = Vec3(8.0, 0, 0);
  flap.motion.center = Vec3(kSide / 2, kSide / 2, 0.014);
  walls.push_back(flap);
  return walls;
}

// Random non-overlapping spheres at rest, none touching a wall at t = 0.
std::vector<Vec3> random_spheres(const std::vector<Wall>& walls, std::size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(kRadius, kSide - kRadius), h(kRadius, 0.03);
  std::vector<Vec3> points;
  for (Wall w : walls) {
    if (w.kind == WallKind::triangles) w.surface->build_grid(1.05 * 1.2 * kRadius);
  }
  while (points.size() < n) {
    const Vec3 x(u(rng), u(rng), h(rng));
    bool free = true;
    for (const Vec3& p : points) free = free && (p - x).norm() > 2.05 * kRadius;
    for (const Wall& w : walls) {
      const Placement place(w.motion, 0.0);
      free = free && !wall_within_reach(w, place, wall_frame(w, place), x, kRadius, 0.0);
    }
    if (free) points.push_back(x);
  }
  return points;
}

TEST(WallNeighbourList, FindsExactlyTheContactsOfTheSearchOverEveryWall) {
  const std::vector<Wall> walls = mixed_walls();
  const std::vector<Vec3> spheres = random_spheres(walls, 600);
  MaterialTable materials;
  materials.add(Material{"soft", 5e6, 0.3}, PairProperties{0.3, 0.5, 0.0});
  ContactModelSettings by_list, by_every_wall;
  by_every_wall.wall_search = WallSearch::every_wall;
  ContactModel listed(materials, by_list), reference(materials, by_every_wall);
  for (const Wall& w : walls) {
    listed.add_wall(w);
    reference.add_wall(w);
  }
  const double dt = 1.2e-5;  // ~ 1/20 of the Hertz contact at 0.5 m/s (bench_settling.cpp)
  VelocityVerlet a(listed, dt, Vec3(0, 0, -9.81)), b(reference, dt, Vec3(0, 0, -9.81));
  a.add_particles(spheres, kRadius, 2500);
  b.add_particles(spheres, kRadius, 2500);
  std::vector<long> steps_touching(walls.size(), 0);
  std::size_t most_pairs = 0;
  // 1500 steps (0.018 s): the piston moves 5.4 mm, the plate turns 0.14 rad, the spheres fall
  // up to 1.6 mm.
  for (int step = 0; step < 1500; ++step) {
    a.run(1);
    b.run(1);
    ASSERT_EQ(listed.wall_contact_count(), reference.wall_contact_count()) << "step " << step;
    ASSERT_EQ(listed.contact_count(), reference.contact_count()) << "step " << step;
    const auto& p = a.particles();
    const auto& q = b.particles();
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      ASSERT_TRUE(p.ext_fx[i] == q.ext_fx[i] && p.ext_fy[i] == q.ext_fy[i] &&
                  p.ext_fz[i] == q.ext_fz[i] && p.ext_tx[i] == q.ext_tx[i] &&
                  p.ext_ty[i] == q.ext_ty[i] && p.ext_tz[i] == q.ext_tz[i])
          << "sphere " << i << " at step " << step;
    }
    for (std::size_t w = 0; w < walls.size(); ++w) {
      if (listed.wall_force(static_cast<int>(w)).norm() > 0) ++steps_touching[w];
    }
    most_pairs = std::max(most_pairs, listed.wall_neighbours().pair_count());
  }
  // Not a trivial comparison: every wall was touched, the list was rebuilt, and it holds far
  // fewer pairs than every sphere against every wall.
  for (std::size_t w = 0; w < walls.size(); ++w) EXPECT_GT(steps_touching[w], 10) << "wall " << w;
  EXPECT_GT(listed.wall_neighbours().build_count(), 5);
  EXPECT_LT(most_pairs, spheres.size() * walls.size() / 3);
}

TEST(WallNeighbourList, RebuildsWhenAWallMayHaveMovedHalfTheSkin) {
  particles::ParticleStore s;
  s.resize(1, true, true);
  s.x[0] = s.y[0] = s.z[0] = 0.01;
  s.radius[0] = kRadius;
  const double skin = 0.2 * kRadius, speed = 0.3;
  Wall piston = Wall::plane(Vec3::Zero(), Vec3::UnitX());
  piston.motion.velocity = Vec3(speed, 0, 0);
  Wall drum = Wall::cylinder(Vec3(0.01, 0.01, 0), Vec3::UnitZ(), 0.02, true);
  drum.motion.angular_velocity = Vec3(0, 0, 50.0);
  drum.motion.center = Vec3(0.01, 0.01, 0.5);  // on the axis
  Wall tilted = drum;                          // turning about a parallel axis beside its own
  tilted.motion.center = Vec3(0.02, 0.01, 0);
  const std::vector<Wall> walls{piston};
  const std::vector<Placement> places{Placement(piston.motion, 1.0)};
  WallNeighbourList list;
  EXPECT_TRUE(list.walls_moved(walls, 1.0));  // nothing built
  list.build(s, 1, walls, places, {wall_frame(piston, places[0])}, skin, 1.0);
  EXPECT_FALSE(list.walls_moved(walls, 1.0));
  // |V| τ against skin/2 (exact: translation only).
  EXPECT_FALSE(list.walls_moved(walls, 1.0 + 0.49 * skin / speed));
  EXPECT_TRUE(list.walls_moved(walls, 1.0 + 0.51 * skin / speed));
  // The drum turning about its own axis keeps its list for ever; turned about another axis it
  // moves by ≈ Ω τ R_b, R_b ≥ 0.01 m here: more than skin/2 = 0.1 mm after τ = 0.2 ms.
  WallNeighbourList about_axis, about_other;
  const std::vector<Placement> drum_places{Placement(drum.motion, 0.0)};
  about_axis.build(s, 1, {drum}, drum_places, {wall_frame(drum, drum_places[0])}, skin, 0.0);
  EXPECT_FALSE(about_axis.walls_moved({drum}, 100.0));
  const std::vector<Placement> tilted_places{Placement(tilted.motion, 0.0)};
  about_other.build(s, 1, {tilted}, tilted_places, {wall_frame(tilted, tilted_places[0])}, skin,
                    0.0);
  EXPECT_TRUE(about_other.walls_moved({tilted}, 2e-4));
}

}  // namespace
}  // namespace riley::dem

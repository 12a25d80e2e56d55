// Particles at the boundaries of a mesh: boundary roles, crossings, fates and their conservation,
// injection from a named inlet, DEM walls from mesh boundaries.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "coupling/injection.hpp"
#include "coupling/mesh_boundaries.hpp"
#include "coupling/mesh_walls.hpp"
#include "coupling/particle_tracker.hpp"
#include "dem/contact_model.hpp"
#include "flows/uniform_flow.hpp"
#include "tracking_support.hpp"

namespace riley::coupling {
namespace {

using particles::ParticleStatus;
using testing::cube_mesh;

std::vector<BoundarySpec> box_roles(WallInteraction walls = WallInteraction::deposit) {
  return {{"x_min", BoundaryRole::inlet, walls, "x_min"},
          {"x_max", BoundaryRole::outlet, walls, "x_max"},
          {"y_min", BoundaryRole::wall, walls, "y_min"},
          {"y_max", BoundaryRole::wall, walls, "y_max"},
          {"z_min", BoundaryRole::wall, walls, "z_min"},
          {"z_max", BoundaryRole::wall, walls, "z_max"}};
}

TEST(MeshBoundaries, RejectsUnknownDuplicateAndMissingBoundaries) {
  const mesh::Mesh mesh = cube_mesh(2, 0, 1, 0.0);
  auto roles = box_roles();
  roles[1].name = "outlet";  // no such boundary
  roles[1].where = "case.toml:7:3";
  try {
    MeshBoundaries b(mesh, roles);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), "case.toml:7:3");
    EXPECT_NE(std::string(e.what()).find("no boundary named 'outlet'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("x_max"), std::string::npos)
        << e.what();  // the known ones
  }
  roles = box_roles();
  roles[1].name = "x_min";
  EXPECT_THROW(MeshBoundaries(mesh, roles), core::InputError);  // given twice
  roles = box_roles();
  roles.pop_back();
  try {
    MeshBoundaries b(mesh, roles);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("z_max"), std::string::npos) << e.what();
  }
}

TEST(MeshBoundaries, FindsWhereASegmentLeavesTheMesh) {
  const mesh::Mesh mesh = cube_mesh(5, 0, 1, 0.2);
  const MeshBoundaries boundaries(mesh, box_roles());
  const mesh::PointLocator locator(mesh);
  const Vec3 from(0.5, 0.45, 0.5);
  const mesh::Index start = locator.locate(from).element;
  // Through x_max at (1, 0.6, 0.5): along the segment, s = 0.5/0.7.
  const Vec3 to(1.2, 0.66, 0.5);
  const BoundaryCrossing c = boundaries.find_crossing(start, from, to);
  ASSERT_EQ(c.kind, BoundaryCrossing::Kind::crossed);
  EXPECT_EQ(boundaries.specs()[c.boundary].name, "x_max");
  EXPECT_NEAR(c.point.x(), 1.0, 1e-14);
  EXPECT_NEAR(c.point.y(), 0.45 + 0.21 * 0.5 / 0.7, 1e-14);
  // A point that is inside: found, with its element.
  const BoundaryCrossing in = boundaries.find_crossing(start, from, Vec3(0.9, 0.1, 0.2));
  ASSERT_EQ(in.kind, BoundaryCrossing::Kind::inside);
  EXPECT_EQ(in.element, locator.locate(Vec3(0.9, 0.1, 0.2), in.element).element);
}

TEST(Injection, GridPointsKeepTheWallGap) {
  const mesh::Mesh mesh = cube_mesh(4, 0, 1, 0.0);
  const MeshBoundaries boundaries(mesh, box_roles());
  InjectionSpec spec;
  spec.boundary = "x_min";
  spec.pattern = InjectionPattern::grid;
  spec.spacing = 0.1;
  spec.wall_gap = 0.05;
  spec.start_time = 0;
  spec.end_time = 0.35;
  spec.interval = 0.1;  // injections at 0, 0.1, 0.2, 0.3
  spec.size.radius = 0.01;
  const auto releases = make_injection(boundaries, spec);
  ASSERT_EQ(releases.size(), 4u);
  // Grid points 0.1, 0.2, …, 0.9 in y and z (0 and 1 are closer than the gap to the rim).
  EXPECT_EQ(releases[0].positions.size(), 81u);
  EXPECT_DOUBLE_EQ(releases[3].time, 0.3 + 0.0 * 1e-300);
  for (const Vec3& p : releases[0].positions) {
    EXPECT_NEAR(p.x(), 0.01, 1e-15);  // moved into the domain by the radius
    EXPECT_GE(std::min({p.y(), 1 - p.y(), p.z(), 1 - p.z()}), 0.1 - 1e-12);
  }
  // Not an inlet: an error naming the inlets.
  spec.boundary = "x_max";
  spec.where = "injection[0].boundary";
  try {
    make_injection(boundaries, spec);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inlets: x_min"), std::string::npos) << e.what();
  }
}

TEST(Injection, RandomPointsAtTheRateAndSizeDistribution) {
  const mesh::Mesh mesh = cube_mesh(4, 0, 1, 0.1);
  const MeshBoundaries boundaries(mesh, box_roles());
  InjectionSpec spec;
  spec.boundary = "x_min";
  spec.pattern = InjectionPattern::random;
  spec.rate = 1000;
  spec.wall_gap = 0.02;
  spec.end_time = 0.1;
  spec.interval = 0.0015;  // 67 injections of 1.5 particles on average
  spec.size.distribution = SizeDistribution::uniform;
  spec.size.min_radius = 0.001;
  spec.size.max_radius = 0.003;
  const auto releases = make_injection(boundaries, spec);
  std::size_t total = 0;
  for (const auto& r : releases) {
    total += r.positions.size();
    ASSERT_EQ(r.radii.size(), r.positions.size());
    for (std::size_t i = 0; i < r.radii.size(); ++i) {
      EXPECT_GE(r.radii[i], 0.001);
      EXPECT_LE(r.radii[i], 0.003);
      EXPECT_NEAR(r.positions[i].x(), r.radii[i], 1e-15);
      EXPECT_GE(std::min({r.positions[i].y(), 1 - r.positions[i].y()}), 0.02);
    }
  }
  // floor(rate × 67 × interval) = floor(100.5): the fractions are carried, not dropped.
  EXPECT_EQ(total, 100u);
}

TEST(Injection, PointsOutsideTheMeshAreRejectedBeforeTheRun) {
  const mesh::Mesh mesh = cube_mesh(3, 0, 1, 0.0);
  const MeshBoundaries boundaries(mesh, box_roles());
  MeshFlow flow(mesh);
  flows::UniformFlow uniform({Vec3(1, 0, 0)});
  flow.set_steady(sample_flow_state(uniform, mesh, 0, false));
  particles::MreModel model;
  ParticleTracker tracker(boundaries, flow, model, 1e-3);
  particles::Release r;
  r.positions = {Vec3(0.5, 0.5, 0.5), Vec3(0.5, 1.5, 0.5)};
  try {
    tracker.add_release(r, "particles.release[0].positions");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), "particles.release[0].positions");
    EXPECT_NE(std::string(e.what()).find("particle 1"), std::string::npos) << e.what();
  }
}

// Tracers in the uniform flow u = (1, 0.3, 0) through the unit cube, injected at x = a on a grid:
// straight lines. A tracer from (a, y0, z0) exits through x_max at y = y0 + 0.3 (1 − a) when that
// is below 1, otherwise it is deposited on y_max at x = a + (1 − y0)/0.3. Every count is known.
TEST(ParticleFates, EveryParticleIsAccountedForAtEveryStep) {
  const mesh::Mesh mesh = cube_mesh(6, 0, 1, 0.25);
  const MeshBoundaries boundaries(mesh, box_roles());
  MeshFlow flow(mesh);
  const Vec3 u(1.0, 0.3, 0.0);
  flow.set_steady(sample_flow_state(flows::UniformFlow({u}), mesh, 0, false));
  particles::MreModel model;
  model.fluid.density = 1000;
  // τ_p = a²/(3ν) = 0.33 s ≫ Δt: the explicit drag is stable (with Δt > τ_p round-off slips grow).
  model.fluid.kinematic_viscosity = 1e-6;
  model.forces.gravity = Vec3::Zero();
  model.history.method = history::Method::none;
  InjectionSpec spec;
  spec.boundary = "x_min";
  spec.spacing = 0.1;
  spec.wall_gap = 0.05;
  spec.end_time = 0.5;
  spec.interval = 0.1;
  spec.size.radius = 1e-3;
  spec.density = 1000;  // neutrally buoyant in a uniform flow: v = u exactly
  const double dt = 0.004;
  ParticleTracker tracker(boundaries, flow, model, dt);
  tracker.add_injection(spec);
  std::size_t checks = 0;
  tracker.run(2.0, [&](const ParticleTracker& t) {
    const FateCounts c = t.counts();
    EXPECT_EQ(c.injected, c.inside + c.total_exited() + c.total_deposited() + c.lost);
    ++checks;
    return true;
  });
  EXPECT_EQ(checks, 500u);
  const FateCounts c = tracker.counts();
  EXPECT_EQ(c.injected, 5u * 81u);
  EXPECT_EQ(c.inside, 0u);
  EXPECT_EQ(c.lost, 0u);
  // y0 ∈ {0.1, …, 0.9}: y0 + 0.3 (1 − a) < 1 for y0 ≤ 0.7 (7 rows of 9 points), deposited on
  // y_max for y0 = 0.8, 0.9.
  EXPECT_EQ(c.exited[boundaries.find("x_max")], 5u * 7u * 9u);
  EXPECT_EQ(c.deposited[boundaries.find("y_max")], 5u * 2u * 9u);
  EXPECT_EQ(c.total_exited() + c.total_deposited(), c.injected);
  for (const FateRecord& r : tracker.fates().records()) {
    const particles::ParticleStore& s = tracker.integrator().particles();
    ASSERT_EQ(static_cast<int>(s.status_of(r.index)), static_cast<int>(r.status));
    // Where it crossed: on the straight line through its injection point.
    const std::size_t k = r.index % 81;  // every injection has the same 81 grid points
    if (r.status == ParticleStatus::exited) {
      EXPECT_NEAR(r.position.x(), 1.0, 1e-12)
          << "particle " << r.index << " on boundary " << r.boundary << " at t = " << r.time
          << " at (" << r.position.transpose() << ") v = (" << r.velocity.transpose() << ")";
    } else {
      EXPECT_NEAR(r.position.y(), 1.0, 1e-12)
          << "particle " << r.index << " on boundary " << r.boundary << " at t = " << r.time
          << " at (" << r.position.transpose() << ")";
    }
    EXPECT_NEAR(r.position.y() - 0.3 * (r.position.x() - 1e-3),
                tracker.releases()[0].positions[k].y(), 1e-9);
  }
}

TEST(ParticleFates, ContactWallsHoldParticlesThatDepositWallsCapture) {
  // A heavy sphere falls onto the floor z_min of a still fluid. With the DEM wall model of the
  // mesh's floor it stays inside (rests on the wall); with deposit walls it is captured there.
  const mesh::Mesh mesh = cube_mesh(3, 0, 1, 0.0);
  particles::MreModel model;
  model.fluid.density = 1.0;
  model.fluid.kinematic_viscosity = 1e-5;
  model.forces.gravity = Vec3(0, 0, -9.81);
  model.history.method = history::Method::none;
  MeshFlow flow(mesh);
  flow.set_steady(sample_flow_state(flows::UniformFlow({Vec3::Zero()}), mesh, 0, false));
  particles::Release drop;
  drop.positions = {Vec3(0.5, 0.45, 0.05)};
  drop.radius = 0.02;
  drop.density = 2000;
  drop.velocity_of_fluid = false;
  for (WallInteraction interaction : {WallInteraction::contact, WallInteraction::deposit}) {
    const MeshBoundaries boundaries(mesh, box_roles(interaction));
    dem::MaterialTable materials;
    materials.add(dem::Material{"glass", 1e7, 0.25}, dem::PairProperties{0.5, 0.3, 0.0});
    dem::ContactModel contacts(materials, {});
    const std::vector<int> walls = add_contact_walls(boundaries, contacts, 0);
    // Hertz contact of ~0.02 s at the impact speed 0.77 m/s: Δt = 1e-4 s resolves it in ~200 steps.
    ParticleTracker tracker(boundaries, flow, model, 1e-4);
    if (interaction == WallInteraction::contact) {
      EXPECT_EQ(std::count_if(walls.begin(), walls.end(), [](int w) { return w >= 0; }), 4);
      tracker.set_contacts(&contacts, false);
    }
    tracker.add_release(drop, "drop");
    tracker.run(0.4);
    const FateCounts c = tracker.counts();
    const particles::ParticleStore& s = tracker.integrator().particles();
    if (interaction == WallInteraction::contact) {
      EXPECT_EQ(c.inside, 1u);
      EXPECT_EQ(c.penetrations, 0u);
      // At rest on the floor after bouncing (e = 0.5, settled by ~0.25 s): the centre a radius
      // above it less the Hertz static overlap δ = (3 W / (4 E* √a))^{2/3}, W the weight in the
      // fluid, E* = E / (2 (1 − ν²)) for equal materials. 10 % of δ for the residual oscillation.
      const double weight = (2000.0 - 1.0) * 4.0 / 3.0 * M_PI * std::pow(0.02, 3) * 9.81;
      const double modulus = 1e7 / (2 * (1 - 0.25 * 0.25));
      const double overlap = std::pow(3 * weight / (4 * modulus * std::sqrt(0.02)), 2.0 / 3.0);
      EXPECT_NEAR(0.02 - s.z[0], overlap, 0.1 * overlap);
    } else {
      EXPECT_EQ(c.deposited[boundaries.find("z_min")], 1u);
      EXPECT_NEAR(tracker.fates().records()[0].position.z(), 0.0, 1e-14);
    }
  }
}

}  // namespace
}  // namespace riley::coupling

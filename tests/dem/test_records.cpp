// Analytic particles, flux surfaces, impact wear and their files (thesis §A.3–A.4).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "dem/contact_model.hpp"
#include "dem/dem_output.hpp"
#include "dem/flux_surface.hpp"
#include "dem/velocity_verlet.hpp"
#include "io/vtk_xml.hpp"

namespace riley::dem {
namespace {

std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("riley_dem_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AnalyticParticles, RecordTheImpactVelocitiesOnce) {
  // Two spheres approach head-on at 1 m/s relative with 0.3 m/s sideways: one impact each, with
  // U_n = 1 m/s and U_t = 0.3 m/s (to the one step of approach the contact has had: ≤ 0.1 %),
  // the partner's id and the contact point half way. A third sphere (not analytic) hits a wall:
  // nothing recorded.
  MaterialTable materials;
  materials.add(Material{"glass", 1e7, 0.3}, PairProperties{0.8, 0.2, 0.0});
  ContactModel model(materials, {});
  model.add_wall(Wall::plane(Vec3(0, 0, -0.05), Vec3::UnitZ()));
  model.set_analytic_particles({1, 1, 0});
  const double a = 1e-3;
  VelocityVerlet vv(model, 2e-6, Vec3::Zero());
  vv.add_particles({Vec3(0, 0, 0)}, a, 2500, Vec3(0.15, 0, 0.5));
  vv.add_particles({Vec3(0, 0, 2 * a + 1e-6)}, a, 2500, Vec3(-0.15, 0, -0.5));
  vv.add_particles({Vec3(0.1, 0, -0.05 + a + 1e-6)}, a, 2500, Vec3(0, 0, -0.5));
  vv.run(400);
  const auto& records = model.impacts().records();
  ASSERT_EQ(records.size(), 2u);
  for (const ImpactRecord& r : records) {
    EXPECT_NEAR(r.normal_velocity, 1.0, 1e-3);
    EXPECT_NEAR(r.tangential_velocity, 0.3, 1e-3);
    EXPECT_EQ(r.partner_id, 1 - r.particle_id);
    EXPECT_NEAR(r.contact_point.z(), a, 2e-6);
  }
  EXPECT_EQ(model.impacts().lost_impacts(), 0);
  // The HDF5 file holds the same records.
  const auto file = scratch_dir("impacts") / "impacts.h5";
  write_impacts_hdf5(file, records, 2, 0, {"floor"});
  const auto back = read_impacts_hdf5(file);
  ASSERT_EQ(back.size(), records.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].particle_id, records[i].particle_id);
    EXPECT_EQ(back[i].partner_id, records[i].partner_id);
    EXPECT_EQ(back[i].normal_velocity, records[i].normal_velocity);
    EXPECT_EQ(back[i].contact_point, records[i].contact_point);
  }
}

TEST(AnalyticParticles, FourImpactsPerStepAtMost) {
  // Six spheres touch an analytic centre sphere in the same first step: four are recorded, two
  // counted as lost (thesis §A.4.1: "only four").
  MaterialTable materials;
  materials.add(Material{"glass", 1e7, 0.3}, PairProperties{0.8, 0.0, 0.0});
  ContactModel model(materials, {});
  std::vector<std::uint8_t> analytic(7, 0);
  analytic[0] = 1;
  model.set_analytic_particles(analytic);
  particles::ParticleStore s;
  s.resize(7, true, true);
  const double a = 1e-3, d = 2 * a - 1e-7;
  const Vec3 offsets[7] = {{0, 0, 0},  {d, 0, 0}, {-d, 0, 0}, {0, d, 0},
                           {0, -d, 0}, {0, 0, d}, {0, 0, -d}};
  for (std::size_t i = 0; i < 7; ++i) {
    s.x[i] = offsets[i].x();
    s.y[i] = offsets[i].y();
    s.z[i] = offsets[i].z();
    s.radius[i] = a;
    s.density[i] = 2500;
    s.id[i] = static_cast<std::int64_t>(i);
  }
  model.compute(s, 7, 0.0);
  EXPECT_EQ(model.impacts().records().size(), 4u);
  EXPECT_EQ(model.impacts().lost_impacts(), 2);
}

TEST(FluxSurfaces, CountParticlesFallingThroughAPlane) {
  // 100 spheres fall freely through a horizontal square; 60 of them over the square, 40 beside
  // it: 60 crossings against the upward normal, none along it; the crossing points lie on the
  // square and the velocities are those of free fall.
  FluxCounter counter;
  counter.add_surface("outlet",
                      rectangle_surface(Vec3(0, 0, 0), Vec3(0.05, 0, 0), Vec3(0, 0.05, 0)));
  MaterialTable materials;
  materials.add(Material{}, PairProperties{});
  ContactModelSettings settings;
  settings.particle_contacts = false;
  ContactModel model(materials, settings);
  VelocityVerlet vv(model, 1e-4, Vec3(0, 0, -9.81));
  std::vector<Vec3> positions;
  for (int i = 0; i < 100; ++i) {
    const double x = i < 60 ? -0.045 + 0.0015 * i : 0.06 + 0.001 * i;
    positions.emplace_back(x, 0.01 * std::sin(i), 0.02 + 0.0001 * i);
  }
  vv.add_particles(positions, 1e-3, 2500);
  vv.prepare();
  counter.observe(vv.particles(), vv.count(), vv.time());
  vv.run(1500, [&](const VelocityVerlet& v) {
    counter.observe(v.particles(), v.count(), v.time());
    return true;
  });
  const FluxSurface& f = counter.surface(0);
  EXPECT_EQ(f.crossings_negative, 60);
  EXPECT_EQ(f.crossings_positive, 0);
  ASSERT_EQ(f.records.size(), 60u);
  for (const FluxRecord& r : f.records) {
    EXPECT_EQ(r.direction, -1);
    EXPECT_NEAR(r.point.z(), 0.0, 1e-15);
    const double z0 = 0.02 + 0.0001 * static_cast<double>(r.particle_id);
    // v = −√(2 g z0) at the plane, to the one step the record lags (g Δt = 1e-3 m/s).
    EXPECT_NEAR(r.velocity.z(), -std::sqrt(2 * 9.81 * z0), 2e-3);
  }
  const auto file = scratch_dir("fluxes") / "fluxes.h5";
  write_fluxes_hdf5(file, counter.surfaces());
  EXPECT_TRUE(std::filesystem::exists(file));
}

TEST(ImpactWear, IsSpreadByTheShapeFunctions) {
  // One sphere hits a single triangle at a known point: ΔW = ρ d U_n / A (thesis Eq. A.3) goes
  // to the three nodes with the barycentric weights of the contact point.
  auto surface =
      std::make_shared<TriangleSurface>(std::vector<Vec3>{{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}},
                                        std::vector<std::array<int, 3>>{{0, 1, 2}});
  MaterialTable materials;
  materials.add(Material{"steel", 2e8, 0.3}, PairProperties{0.5, 0.3, 0.0});
  ContactModel model(materials, {});
  Wall wall = Wall::triangles(surface);
  wall.record_wear = true;
  model.add_wall(wall);
  const double a = 1e-3, rho = 7800, un = 2.0;
  VelocityVerlet vv(model, 1e-7, Vec3::Zero());
  vv.add_particles({Vec3(0.02, 0.03, a + 1e-7)}, a, rho, Vec3(0, 0, -un));
  vv.run(2000);
  EXPECT_EQ(model.wall_impact_count(), 1);
  const std::vector<double>& w = model.wear(0);
  const double area = 0.005;
  const double total = rho * 2 * a * un / area;
  // U_n recorded one step after first touch: ≤ F Δt/m ≈ 1e-6 relative.
  EXPECT_NEAR(w[0] + w[1] + w[2], total, 1e-5 * total);
  EXPECT_NEAR(w[1], 0.2 * total, 1e-5 * total);  // barycentric: (0.5, 0.2, 0.3)
  EXPECT_NEAR(w[2], 0.3 * total, 1e-5 * total);
  const auto file = scratch_dir("wear") / "wear.vtu";
  write_wear_vtu(file, *surface, Placement(RigidMotion{}, 0.0), w);
  const io::VtkFileContents back = io::read_vtk_xml(file);
  EXPECT_EQ(back.point_count, 3u);
  ASSERT_EQ(back.point_data.size(), 1u);
  EXPECT_EQ(back.point_data[0].name, "impact_wear");
}

}  // namespace
}  // namespace riley::dem

#pragma once
// Granular test systems: a box of six plane walls, particles on a lattice or at random, and the
// elastic gas of the energy check (tests/dem/test_granular.cpp, bench/dem/energy_gas.cpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/velocity_verlet.hpp"

namespace riley::dem::testing {

// Six inward-facing planes bounding [0, side]² × [0, height].
inline void add_box(ContactModel& model, double side, double height, int material = 0) {
  model.add_wall(Wall::plane(Vec3(0, 0, 0), Vec3::UnitZ(), material));
  model.add_wall(Wall::plane(Vec3(0, 0, height), -Vec3::UnitZ(), material));
  model.add_wall(Wall::plane(Vec3(0, 0, 0), Vec3::UnitX(), material));
  model.add_wall(Wall::plane(Vec3(side, 0, 0), -Vec3::UnitX(), material));
  model.add_wall(Wall::plane(Vec3(0, 0, 0), Vec3::UnitY(), material));
  model.add_wall(Wall::plane(Vec3(0, side, 0), -Vec3::UnitY(), material));
}

// A simple cubic lattice of `count` points with spacing `spacing`, `per_row` per row, starting
// at `origin` (layers fill x, then y, then z).
inline std::vector<Vec3> lattice(std::size_t count, double spacing, int per_row,
                                 const Vec3& origin) {
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < count; ++i) {
    const auto ix = static_cast<double>(i % static_cast<std::size_t>(per_row));
    const auto iy = static_cast<double>((i / static_cast<std::size_t>(per_row)) %
                                        static_cast<std::size_t>(per_row));
    const auto iz = static_cast<double>(i / static_cast<std::size_t>(per_row * per_row));
    points.push_back(origin + spacing * Vec3(ix, iy, iz));
  }
  return points;
}

// Random velocities of zero mean with components uniform in [−speed, speed].
inline std::vector<Vec3> random_velocities(std::size_t count, double speed, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-speed, speed);
  std::vector<Vec3> v(count);
  Vec3 mean = Vec3::Zero();
  for (Vec3& x : v) {
    x = Vec3(u(rng), u(rng), u(rng));
    mean += x;
  }
  mean /= static_cast<double>(count);
  for (Vec3& x : v) x -= mean;
  return v;
}

struct GasResult {
  double initial_energy = 0;
  double worst_relative_error = 0;
  long collisions_per_particle = 0;
  double time_step = 0, contact_duration = 0;
};

// A dilute gas (solid fraction ≈ 0.05) of `count` spheres, e = 1, μ = 0, 30 steps per contact
// at 3 × the largest initial speed component.
inline GasResult run_elastic_gas(std::size_t count, long steps) {
  const double a = 1e-3, rho = 2500;
  MaterialTable materials;
  materials.add(Material{"glass", 1e7, 0.3}, PairProperties{1.0, 0.0, 0.0});
  ContactModel model(materials, {});
  const int per_row = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(count))));
  const double spacing = 2 * a * std::cbrt(4.0 / 3.0 * std::numbers::pi / 8 / 0.05);
  const double side = spacing * per_row;
  add_box(model, side, side);
  const std::vector<Vec3> positions =
      lattice(count, spacing, per_row, Vec3::Constant(0.5 * spacing));
  const double speed = 1.0;
  particles::ParticleStore probe;
  probe.resize(1, true, true);
  probe.radius[0] = a;
  probe.density[0] = rho;
  const double tc = model.shortest_contact_duration(probe, 1, 3 * speed * std::sqrt(3.0));
  GasResult result;
  result.contact_duration = tc;
  result.time_step = dem_time_step(tc, {30, 1.0});
  VelocityVerlet vv(model, result.time_step, Vec3::Zero());
  vv.add_particles(positions, a, rho);
  vv.set_velocities(testing::random_velocities(count, speed, 7));
  vv.prepare();
  result.initial_energy = vv.kinetic_energy() + model.elastic_energy();
  long contacts_started = 0;
  vv.run(steps, [&](const VelocityVerlet& v) {
    const double energy = v.kinetic_energy() + model.elastic_energy();
    result.worst_relative_error =
        std::max(result.worst_relative_error, std::abs(energy / result.initial_energy - 1));
    contacts_started += static_cast<long>(model.contact_count());
    return true;
  });
  result.collisions_per_particle =
      static_cast<long>(static_cast<double>(contacts_started) / 30.0 / static_cast<double>(count));
  return result;
}

}  // namespace riley::dem::testing

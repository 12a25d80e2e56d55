// 10^5 spheres (47 × 47 × 45 = 99 405) in a box of six planes under gravity, Hertz–Mindlin contacts
// (damping from e = 0.3, Coulomb μ = 0.5 with tangential history), integrated by velocity Verlet on
// 2 OpenMP threads: wall time per step and contacts per second (docs/benchmarks/dem.md).
//   packed   a touching simple cubic stack (spacing 2a(1 − 1e-4)): 6 contacts per interior
//            sphere from the first step, the bed compressing under its weight — the dense
//            stage of settling that dominates its cost;
//   poured   a loose lattice (spacing 2.2a) falling into the box: neighbour search and list
//            rebuilds with few contacts.
// The same two cases run in LIGGGHTS (bench/dem/liggghts/). Set-up, the first force
// evaluation and 20 warm-up steps are outside the timing.
//   build-dem/bench/dem/bench_dem_settling --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "dem/contact_model.hpp"
#include "dem/velocity_verlet.hpp"

namespace {

using namespace riley;
using namespace riley::dem;

constexpr double kRadius = 1e-3;   // m
constexpr double kDensity = 2500;  // kg/m³
constexpr double kGravity = 9.81;  // m/s²
constexpr int kPerRow = 47;        // spheres per lattice row: 47² per layer

struct Box {
  double side, height;
};

// Six inward planes bounding [0, side]² × [0, height].
void add_box(ContactModel& model, const Box& box) {
  model.add_wall(Wall::plane(Vec3(0, 0, 0), Vec3::UnitZ()));
  model.add_wall(Wall::plane(Vec3(0, 0, box.height), -Vec3::UnitZ()));
  model.add_wall(Wall::plane(Vec3(0, 0, 0), Vec3::UnitX()));
  model.add_wall(Wall::plane(Vec3(box.side, 0, 0), -Vec3::UnitX()));
  model.add_wall(Wall::plane(Vec3(0, 0, 0), Vec3::UnitY()));
  model.add_wall(Wall::plane(Vec3(0, box.side, 0), -Vec3::UnitY()));
}

// kPerRow² × layers points (i + ½) spacing, as LIGGGHTS' `lattice sc` with origin ½.
std::vector<Vec3> lattice(std::size_t layers, double spacing) {
  const auto n = static_cast<std::size_t>(kPerRow);
  std::vector<Vec3> points;
  points.reserve(n * n * layers);
  for (std::size_t i = 0; i < n * n * layers; ++i) {
    const Vec3 index(static_cast<double>(i % n), static_cast<double>((i / n) % n),
                     static_cast<double>(i / (n * n)));
    points.push_back(spacing * (index + Vec3::Constant(0.5)));
  }
  return points;
}

void settling_box(benchmark::State& state, double spacing_over_diameter) {
  const auto layers = static_cast<std::size_t>(state.range(0));
  const std::size_t count = layers * kPerRow * kPerRow;
  MaterialTable materials;
  materials.add(Material{"glass_like", 5e6, 0.3}, PairProperties{0.3, 0.5, 0.0});
  ContactModel model(materials, {});
  const double spacing = 2 * kRadius * spacing_over_diameter;
  add_box(model, {kPerRow * spacing, static_cast<double>(layers) * spacing + 0.01});
  // Time step: Hertz contact at 0.5 m/s, 20 steps per contact, safety factor 0.8 (thesis §A.2).
  particles::ParticleStore probe;
  probe.resize(1, true, true);
  probe.radius[0] = kRadius;
  probe.density[0] = kDensity;
  const double dt = dem_time_step(model.shortest_contact_duration(probe, 1, 0.5), {20, 0.8});
  VelocityVerlet vv(model, dt, Vec3(0, 0, -kGravity));
  vv.add_particles(lattice(layers, spacing), kRadius, kDensity);
  double contacts = 0;
  auto count_contacts = [&](const VelocityVerlet&) {
    contacts += static_cast<double>(model.contact_count());
    return true;
  };
  vv.run(20);  // warm-up: first neighbour list, first touches
  const long builds_before = model.neighbours().build_count();
  long steps = 0;
  for (auto _ : state) {
    vv.run(1, count_contacts);
    ++steps;
  }
  state.counters["particles"] = static_cast<double>(count);
  state.counters["dt_s"] = dt;
  state.counters["contacts_per_particle"] =
      contacts / static_cast<double>(steps) / static_cast<double>(count);
  state.counters["contacts_per_s"] = benchmark::Counter(contacts, benchmark::Counter::kIsRate);
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(count) * static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["list_builds"] =
      static_cast<double>(model.neighbours().build_count() - builds_before);
}

void BM_SettlingPacked(benchmark::State& state) {
  settling_box(state, 1 - 1e-4);
}
void BM_SettlingPoured(benchmark::State& state) {
  settling_box(state, 1.1);
}

// Argument: layers of 47² spheres (5: 11 045 spheres, 45: 99 405).
BENCHMARK(BM_SettlingPacked)
    ->Arg(5)
    ->Arg(45)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200)
    ->UseRealTime();
BENCHMARK(BM_SettlingPoured)
    ->Arg(5)
    ->Arg(45)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

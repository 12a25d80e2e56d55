// Mesh benchmarks at real sizes: building a mesh of ~10^6 nodes (6·10^6 tetrahedra: geometry,
// adjacency, boundary) and locating 10^6 points (bin search without hints, walks with hints).
// Size: RILEY_BENCH_CELLS cubes per side of a jittered Kuhn box (default 100 → 1.03·10^6 nodes).
//   build/bin/bench_mesh --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>

#include "mesh/box_mesh.hpp"
#include "mesh/point_locator.hpp"

using namespace riley;
using namespace riley::mesh;

namespace {

int cells() {
  const char* text = std::getenv("RILEY_BENCH_CELLS");
  return text != nullptr ? std::atoi(text) : 100;
}

BoxSpec spec() {
  BoxSpec s;
  s.cells = {cells(), cells(), cells()};
  s.jitter = 0.25;
  return s;
}

const Mesh& shared_mesh() {
  static const Mesh m = make_box_mesh(spec());
  return m;
}

std::size_t mesh_bytes(const Mesh& m) {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(m.coordinates) + bytes(m.elements) + bytes(m.element_volumes) +
         bytes(m.shape_gradients) + bytes(m.element_sizes) + bytes(m.node_elements.offsets) +
         bytes(m.node_elements.items) + bytes(m.element_neighbours) +
         bytes(m.node_neighbours.offsets) + bytes(m.node_neighbours.items) + bytes(m.edges) +
         bytes(m.boundary_faces) + bytes(m.boundary_face_element) + bytes(m.boundary_face_normals) +
         bytes(m.boundary_face_areas);
}

void BM_BuildMesh(benchmark::State& state) {
  const MeshInput input = box_mesh_input(spec());
  for (auto _ : state) {
    Mesh m = build_mesh(input);
    benchmark::DoNotOptimize(m.element_volumes.data());
    state.counters["nodes"] = m.node_count();
    state.counters["elements"] = m.element_count();
    state.counters["bytes_per_node"] = static_cast<double>(mesh_bytes(m)) / m.node_count();
  }
}
BENCHMARK(BM_BuildMesh)->Unit(benchmark::kMillisecond)->Iterations(1);

std::vector<double> random_points(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> points(3 * count);
  for (double& x : points) x = u(random);
  return points;
}

void BM_LocateWithoutHints(benchmark::State& state) {
  const Mesh& m = shared_mesh();
  const PointLocator locator(m);
  const std::vector<double> points = random_points(1'000'000, 1);
  std::vector<PointLocation> found;
  for (auto _ : state) {
    locator.locate_all(points, {}, found);
    benchmark::DoNotOptimize(found.data());
  }
  state.SetItemsProcessed(state.iterations() * 1'000'000);
  state.counters["locator_bytes_per_element"] =
      static_cast<double>(locator.memory_bytes()) / m.element_count();
}
BENCHMARK(BM_LocateWithoutHints)->Unit(benchmark::kMillisecond);

// Particles that moved a fraction of an element since the last step: hints are their old hosts.
void BM_LocateWithHints(benchmark::State& state) {
  const Mesh& m = shared_mesh();
  const PointLocator locator(m);
  std::vector<double> points = random_points(1'000'000, 2);
  std::vector<PointLocation> found;
  locator.locate_all(points, {}, found);
  std::vector<Index> hints(found.size());
  for (std::size_t i = 0; i < found.size(); ++i) hints[i] = found[i].element;
  std::mt19937_64 random(3);
  std::normal_distribution<double> step(0.0, 0.3 / cells());
  for (double& x : points) x = std::clamp(x + step(random), 0.0, 1.0);
  for (auto _ : state) {
    locator.locate_all(points, hints, found);
    benchmark::DoNotOptimize(found.data());
  }
  state.SetItemsProcessed(state.iterations() * 1'000'000);
}
BENCHMARK(BM_LocateWithHints)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// Recovery benchmarks at 10^6 nodes: for each method, the setup (stencils, clouds and fits,
// matrices) and one pass = velocity gradient (9 components) + Laplacian (3 components), with the
// memory the method holds per node. Mesh: jittered Kuhn box of RILEY_BENCH_CELLS cubes per side
// (default 100 → 1.03·10^6 nodes, 6·10^6 tetrahedra); field: Ethier–Steinman on [0, 4]³.
//   build/bin/bench_recovery --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include "mesh/box_mesh.hpp"
#include "recovery/recovery.hpp"
#include "recovery/test_fields.hpp"

using namespace riley;
using namespace riley::recovery;

namespace {

int cells() {
  const char* text = std::getenv("RILEY_BENCH_CELLS");
  return text != nullptr ? std::atoi(text) : 100;
}

const mesh::Mesh& shared_mesh() {
  static const mesh::Mesh m = [] {
    mesh::BoxSpec spec;
    spec.cells = {cells(), cells(), cells()};
    spec.upper = Vec3(4, 4, 4);
    spec.jitter = 0.25;  // irregular enough for FFC's CG (regular meshes need O(n) iterations)
    return mesh::make_box_mesh(spec);
  }();
  return m;
}

const std::vector<double>& shared_velocity() {
  static const std::vector<double> u =
      evaluate_at_nodes(TestField::ethier_steinman, shared_mesh().coordinates).velocity;
  return u;
}

void BM_Setup(benchmark::State& state) {
  const auto method = static_cast<Method>(state.range(0));
  state.SetLabel(std::string(to_string(method)));
  const mesh::Mesh& m = shared_mesh();  // built before timing
  for (auto _ : state) {
    auto recovery = make_recovery(method, m);
    benchmark::DoNotOptimize(recovery.get());
    const RecoveryReport r = recovery->report();
    state.counters["bytes_per_node"] = static_cast<double>(r.memory_bytes) / r.nodes;
    state.counters["fallbacks"] = r.fallback_nodes;
    state.counters["mean_cloud"] = r.mean_cloud_size;
  }
}

void BM_Pass(benchmark::State& state) {
  const auto method = static_cast<Method>(state.range(0));
  state.SetLabel(std::string(to_string(method)));
  const mesh::Mesh& m = shared_mesh();
  auto recovery = make_recovery(method, m);
  const std::vector<double>& u = shared_velocity();
  std::vector<double> gradient(9 * static_cast<std::size_t>(m.node_count()));
  std::vector<double> laplacian(3 * static_cast<std::size_t>(m.node_count()));
  for (auto _ : state) {
    recovery->gradient(u, 3, gradient);
    recovery->laplacian(u, gradient, 3, laplacian);
    benchmark::DoNotOptimize(laplacian.data());
  }
  const RecoveryReport r = recovery->report();
  state.counters["nodes"] = r.nodes;
  state.counters["bytes_per_node"] = static_cast<double>(r.memory_bytes) / r.nodes;
  state.counters["cg_max_iterations"] = r.max_iterations;
  state.counters["s_per_node"] = benchmark::Counter(
      static_cast<double>(r.nodes),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void methods(benchmark::internal::Benchmark* b) {
  for (const MethodInfo& info : recovery_methods()) b->Arg(static_cast<int>(info.method));
}

BENCHMARK(BM_Setup)->Apply(methods)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Pass)->Apply(methods)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();

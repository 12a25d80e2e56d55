// Speed of the Maxey–Riley integrator (Google Benchmark).
//
// BM_CellularFlowStep: particles in the cellular flow of thesis §3.6.3 (Table 3.1), one time step
// of the full integrator (positions, flow sampling, history, velocity, forces), after the history
// window has filled. Counters:
//   particle_steps_per_s   particles × steps / wall time
//   bytes_per_particle     bytes of particle state read + written per step (counted below)
//   achieved_GBps          bytes_per_particle × particle_steps_per_s
//   stream_GBps            in-place a = a + s·b bandwidth, one pass after every step (same load)
//   fraction_best/mean     achieved / stream, from the best (mean) of 20 interleaved iterations
// Run: build/bin/bench_mre --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <vector>

#include "flows/cellular_flow.hpp"
#include "particles/mre_integrator.hpp"

namespace {

using namespace riley;

// In-place a = a + s·b over arrays much larger than the caches (24 bytes per element moved);
// one pass, timed. Interleaved with the integrator's steps so that both see the same machine load
// (the host is shared; its bandwidth varies ~2x over minutes).
class StreamReference {
 public:
  StreamReference() : a_(kCount, 1.0), b_(kCount, 2.0) {}
  double pass_seconds() {
    const auto start = std::chrono::steady_clock::now();
    double* a = a_.data();
    const double* b = b_.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < kCount; ++i) a[i] += 1e-9 * b[i];
    benchmark::DoNotOptimize(a_.data());
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  static double bytes() {
    return 24.0 * static_cast<double>(kCount);
  }

 private:
  static constexpr std::size_t kCount = 30'000'000;
  std::vector<double> a_, b_;
};

particles::MreModel cellular_model(history::Method method) {
  particles::MreModel m;
  m.fluid.density = 1000;
  m.fluid.kinematic_viscosity = 1e-6;
  m.forces.gravity = Vec3(0, -9.81, 0);
  m.history.method = method;
  m.history.order = 2;
  m.history.window = 0.03;  // 10 steps of 0.003 s
  m.history.kernel = history::kernel_table("I1", 10);
  return m;
}

// Bytes of particle state each step reads (r) and writes (w), from the integrator's loops:
// position r+w, velocity r+w, previous velocity r+w, F_NH and F_NH,old r+w, I_k r+w (3 doubles
// each), radius and density r; plus the history engine's own state (read) and its writes.
double bytes_per_particle_step(const particles::MreIntegrator& m) {
  double bytes = 2 * 8 * (3 + 3 + 3 + 6 + 3) + 8 * 2;
  const history::Settings& h = m.model().history;
  if (h.method != history::Method::none) {
    const double state = static_cast<double>(m.history_bytes_per_particle());
    const double tail_writes = h.method == history::Method::window_tail
                                   ? 24.0 * static_cast<double>(h.kernel.size())
                                   : 0.0;
    bytes += state + tail_writes + 24.0;  // read all, write the tail and the newest point
  }
  return bytes;
}

void BM_CellularFlowStep(benchmark::State& state) {
  const auto count = static_cast<std::size_t>(state.range(0));
  const auto method = static_cast<history::Method>(state.range(1));
  const flows::CellularFlow flow(flows::CellularFlowParameters{});
  particles::MreIntegrator integrator(flow, cellular_model(method), 0.003);
  particles::Release release;
  const double side = 2 * M_PI * 0.1;
  const auto n = static_cast<std::size_t>(std::sqrt(static_cast<double>(count)));
  const double per_side = static_cast<double>(n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      release.positions.emplace_back((static_cast<double>(i) + 0.5) * side / per_side,
                                     (static_cast<double>(j) + 0.5) * side / per_side, 0.0);
    }
  }
  release.radius = 3.9685e-4;
  release.density = 1500;
  integrator.add_release(release);
  // Fill the window (and reach the steady cost) before timing.
  long remaining = 20;
  integrator.run(1e9, [&](const particles::MreIntegrator&) { return --remaining > 0; });

  StreamReference stream;
  double step_best = 1e300, step_sum = 0, stream_best = 1e300, stream_sum = 0;
  long iterations = 0;
  for (auto _ : state) {
    long left = 1;
    const auto start = std::chrono::steady_clock::now();
    integrator.run(1e9, [&](const particles::MreIntegrator&) { return --left > 0; });
    const double step =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double pass = stream.pass_seconds();
    step_best = std::min(step_best, step);
    step_sum += step;
    stream_best = std::min(stream_best, pass);
    stream_sum += pass;
    ++iterations;
  }
  const double particles = static_cast<double>(release.positions.size());
  const double bytes = bytes_per_particle_step(integrator);
  const double iteration_count = static_cast<double>(iterations);
  state.counters["particle_steps_per_s_best"] = particles / step_best;
  state.counters["ns_per_particle_step_best"] = 1e9 * step_best / particles;
  state.counters["bytes_per_particle"] = bytes;
  state.counters["achieved_GBps_best"] = particles * bytes / step_best / 1e9;
  state.counters["stream_GBps_best"] = StreamReference::bytes() / stream_best / 1e9;
  state.counters["fraction_best"] =
      (particles * bytes / step_best) / (StreamReference::bytes() / stream_best);
  state.counters["fraction_mean"] = (particles * bytes / (step_sum / iteration_count)) /
                                    (StreamReference::bytes() / (stream_sum / iteration_count));
  state.counters["threads"] = omp_get_max_threads();
}

void method_arguments(benchmark::internal::Benchmark* b) {
  for (long count : {10'000L, 1'000'000L}) {
    for (auto method : {history::Method::none, history::Method::window_tail}) {
      b->Args({count, static_cast<long>(method)});
    }
  }
}

BENCHMARK(BM_CellularFlowStep)
    ->Apply(method_arguments)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(20);

}  // namespace

BENCHMARK_MAIN();

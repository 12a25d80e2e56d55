// Cost of the history force against simulated time (thesis Fig. 3.24): the cellular-flow example
// (Table 3.1, Δt = 0.003 s) with history "none", "window_tail" (m = 10, t_w = 0.1 s) and "full".
// For each simulated second, the wall time it took. Output CSV columns:
//   method,particles,t,wall_per_simulated_second,history_bytes_per_particle
// Usage: bench_mre_cost_vs_time PARTICLES END_TIME METHODS OUT.csv
//   e.g. bench_mre_cost_vs_time 10000 100 none,window_tail,full cost.csv
#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "flows/cellular_flow.hpp"
#include "particles/mre_integrator.hpp"

using namespace riley;

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: bench_mre_cost_vs_time PARTICLES END_TIME METHODS OUT.csv\n";
    return 1;
  }
  const long count = std::stol(argv[1]);
  const double end = std::stod(argv[2]);
  std::ofstream out(argv[4]);
  out << "method,particles,t,wall_per_simulated_second,history_bytes_per_particle\n";
  std::stringstream methods(argv[3]);
  std::string name;
  while (std::getline(methods, name, ',')) {
    particles::MreModel m;
    m.fluid.density = 1000;
    m.fluid.kinematic_viscosity = 1e-6;
    m.forces.gravity = Vec3(0, -9.81, 0);
    m.history.order = 2;
    m.history.window = 0.1;
    m.history.kernel = history::kernel_table("I1", 10);
    if (name == "none")
      m.history.method = history::Method::none;
    else if (name == "window_tail")
      m.history.method = history::Method::window_tail;
    else if (name == "full")
      m.history.method = history::Method::full;
    else if (name == "window")
      m.history.method = history::Method::window;
    else {
      std::cerr << "unknown method " << name << "\n";
      return 1;
    }
    const flows::CellularFlow flow(flows::CellularFlowParameters{});
    particles::MreIntegrator integrator(flow, m, 0.003);
    particles::Release release;
    const long n = std::lround(std::sqrt(static_cast<double>(count)));
    const double side = 2 * M_PI * 0.1;
    for (long j = 0; j < n; ++j) {
      for (long i = 0; i < n; ++i) {
        release.positions.emplace_back(
            (static_cast<double>(i) + 0.5) * side / static_cast<double>(n),
            (static_cast<double>(j) + 0.5) * side / static_cast<double>(n), 0.0);
      }
    }
    release.radius = 3.9685e-4;
    release.density = 1500;
    integrator.add_release(release);
    auto last = std::chrono::steady_clock::now();
    double next_report = 1.0;
    integrator.run(end, [&](const particles::MreIntegrator& it) {
      if (it.time() >= next_report - 1e-9) {
        const auto now = std::chrono::steady_clock::now();
        const double wall = std::chrono::duration<double>(now - last).count();
        out << fmt::format("{},{},{},{},{}\n", name, release.positions.size(), it.time(), wall,
                           it.history_bytes_per_particle());
        out.flush();
        std::cerr << fmt::format("\r{} t = {:.0f} s: {:.3g} s wall per simulated s   ", name,
                                 it.time(), wall);
        last = now;
        next_report += 1.0;
      }
      return true;
    });
    std::cerr << "\n";
  }
  return 0;
}

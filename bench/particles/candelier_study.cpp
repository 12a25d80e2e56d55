// The Candelier benchmark against the time step and the number of exponentials (thesis §3.6.2,
// Figs. 3.16–3.17): E(100) = (r − r_num)/r for history "none" (against the closed form without
// history), "full" (Daitche order 2) and "window_tail" with m = 1…10 (Table F.1, t_w = 0.1 s).
// Output CSV: method,exponentials,dt,error,history_bytes_per_particle
// Usage: bench_candelier_study OUT.csv [END_TIME]
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include "flows/solid_body_rotation.hpp"
#include "particles/mre_integrator.hpp"
#include "reference/candelier_vortex.hpp"

using namespace riley;

namespace {

struct Result {
  double error;
  std::size_t bytes;
};

Result run(history::Method method, int exponentials, double dt, double end) {
  particles::MreModel m;
  m.fluid.density = 1000.0;
  m.fluid.kinematic_viscosity = 2e-4;
  m.forces.gravity = Vec3::Zero();
  m.history.method = method;
  m.history.order = 2;
  m.history.window = 0.1;
  if (method == history::Method::window_tail)
    m.history.kernel = history::kernel_table("I1", exponentials);
  const flows::SolidBodyRotation flow(flows::SolidBodyRotationParameters{});
  particles::MreIntegrator integrator(flow, m, dt);
  particles::Release release;
  release.positions = {Vec3(1, 0, 0)};
  release.radius = 0.0134164;
  release.density = 1500.0;
  integrator.add_release(release);
  integrator.run(end, [](const particles::MreIntegrator&) { return true; });
  const auto& s = integrator.particles();
  const reference::CandelierSolution exact(reference::CandelierParameters{},
                                           method == history::Method::none
                                               ? reference::BassetHistory::neglected
                                               : reference::BassetHistory::included);
  const double r = exact.distance_from_axis(end);
  return {(r - std::hypot(s.x[0], s.y[0])) / r, integrator.history_bytes_per_particle()};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_candelier_study OUT.csv [END_TIME]\n";
    return 1;
  }
  const double end = argc > 2 ? std::stod(argv[2]) : 100.0;
  std::ofstream out(argv[1]);
  out << "method,exponentials,dt,error,history_bytes_per_particle\n";
  for (double dt : {0.04, 0.02, 0.01, 0.005, 0.0025}) {
    auto emit = [&](const char* name, int m, const Result& r) {
      out << fmt::format("{},{},{},{},{}\n", name, m, dt, r.error, r.bytes);
      out.flush();
      std::cerr << fmt::format("{:12s} m = {:2d} dt = {:7.4f}: E(100) = {:+.3e}\n", name, m, dt,
                               r.error);
    };
    emit("none", 0, run(history::Method::none, 0, dt, end));
    emit("full", 0, run(history::Method::full, 0, dt, end));
    for (int m = 1; m <= 10; ++m)
      emit("window_tail", m, run(history::Method::window_tail, m, dt, end));
  }
  return 0;
}

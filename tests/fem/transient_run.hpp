#pragma once
// Time-stepping an exact transient flow (separable_flow.hpp, volume_averaged_flow.hpp) from a
// test: velocity Dirichlet data on every box face, the exact initial state, Bossak steps; and
// the difference of two runs on one mesh (observed time orders from Δt, Δt/2, Δt/4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "fem/error_norms.hpp"
#include "fem/fluid_solver.hpp"
#include "fluid_test_support.hpp"

namespace riley::fem::testing {

struct TransientRun {
  std::vector<double> unknowns;
  SolutionErrors errors;             // at the final time, pressure mean removed
  int picard_iterations = 0;         // summed over the steps
  double last_first_residual = 0.0;  // ‖R_0‖ of the last step: the residual of its first iterate
};

// Called before each step with the time the step ends at (e.g. to set α_f(t^{n+1})).
using BeforeStep = std::function<void(FluidSolver&, double)>;

// `settings` gives the method (stabilization, subscales, linear solver); the physics (ν, f) are
// taken from `exact` (anything with nu, velocity(), pressure(), acceleration(), body_force()).
// With exact_acceleration the first step is Bossak, else backward Euler.
template <class ExactFlow>
TransientRun run_exact_flow(const mesh::Mesh& mesh, const ExactFlow& exact, FluidSettings settings,
                            double dt, int steps, bool exact_acceleration,
                            const BeforeStep& before_step = {}) {
  settings.rheology.viscosity = exact.nu;
  settings.rheology.density = 1.0;
  settings.body_force = exact.body_force();
  const auto u = exact.velocity();
  FluidSolver solver(mesh, settings, on_all_box_faces(mesh.dimension, BoundaryType::velocity, u));
  solver.set_initial_velocity(u);
  solver.set_initial_pressure(exact.pressure());
  if (exact_acceleration) solver.set_initial_acceleration(exact.acceleration());
  TransientRun r;
  for (int k = 0; k < steps; ++k) {
    if (before_step) before_step(solver, solver.time() + dt);
    const auto report = solver.advance(dt);
    EXPECT_TRUE(report.converged) << "step " << k;
    r.picard_iterations += report.iterations;
    r.last_first_residual = report.residuals.front();
  }
  r.unknowns.assign(solver.unknowns().begin(), solver.unknowns().end());
  r.errors = solution_errors(solver, u, exact.pressure(), solver.time(), true);
  return r;
}

// L² norm (lumped) of the velocity difference of two runs on one mesh.
inline double velocity_difference(const mesh::Mesh& mesh, const TransientRun& a,
                                  const TransientRun& b) {
  const int dim = mesh.dimension;
  const auto volumes = mesh::nodal_volumes(mesh);
  double sum = 0.0;
  for (mesh::Index node = 0; node < mesh.node_count(); ++node) {
    for (int i = 0; i < dim; ++i) {
      const std::size_t k = static_cast<std::size_t>(node) * (dim + 1) + i;
      const double d = a.unknowns[k] - b.unknowns[k];
      sum += volumes[node] / (dim + 1) * d * d;
    }
  }
  return std::sqrt(sum);
}

// The observed time order on one mesh: runs with Δt, Δt/2, Δt/4 (steps, 2 steps, 4 steps) and
// log₂ of the ratio of the differences of successive solutions; prints them after `label`.
template <class ExactFlow>
double observed_time_order(const std::string& label, const mesh::Mesh& mesh, const ExactFlow& exact,
                           const FluidSettings& settings, double dt, int steps,
                           bool exact_acceleration, const BeforeStep& before_step = {}) {
  TransientRun r[3];
  for (int k = 0; k < 3; ++k) {
    r[k] = run_exact_flow(mesh, exact, settings, dt / (1 << k), steps << k, exact_acceleration,
                          before_step);
  }
  const double d01 = velocity_difference(mesh, r[0], r[1]);
  const double d12 = velocity_difference(mesh, r[1], r[2]);
  const double order = std::log2(d01 / d12);
  std::printf("%s (%s start): |u(dt) - u(dt/2)| = %.3e, |u(dt/2) - u(dt/4)| = %.3e, order %.2f\n",
              label.c_str(), exact_acceleration ? "exact-acceleration" : "backward-Euler", d01, d12,
              order);
  return order;
}

}  // namespace riley::fem::testing

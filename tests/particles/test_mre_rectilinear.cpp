// Verification of the Maxey–Riley integrator on rectilinear motions with closed forms
// (Xu & Nadim 2015, reference module): settling from rest in a quiescent fluid, and a sphere in
// a uniform oscillating flow, each with and without the Boussinesq–Basset force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flows/oscillating_flow.hpp"
#include "flows/uniform_flow.hpp"
#include "mre_test_support.hpp"
#include "reference/oscillating_flow.hpp"
#include "reference/settling_from_rest.hpp"

namespace {

using namespace riley;
using testing_support::run_single;

// A glass bead (ρ_p = 2500) of radius 0.1 mm in water: τ_p = (ρ_p + ρ_f/2) 2a²/(9μ) = 6.67 ms,
// Stokes terminal velocity v_T = 2(ρ_p − ρ_f) g a²/(9μ) = 3.27 cm/s.
constexpr double kRadius = 1e-4, kParticleDensity = 2500, kFluidDensity = 1000, kNu = 1e-6;
constexpr double kTauP =
    (kParticleDensity + 0.5 * kFluidDensity) * 2 * kRadius * kRadius / (9 * kFluidDensity * kNu);

particles::MreModel model(history::Method method) {
  particles::MreModel m;
  m.fluid.density = kFluidDensity;
  m.fluid.kinematic_viscosity = kNu;
  m.forces.gravity = Vec3(0, 0, -9.81);
  m.history.method = method;
  m.history.order = 2;
  m.history.window = 10 * 0.003;  // overwritten per run below when the step differs
  m.history.kernel = history::kernel_table("I1", 10);
  return m;
}

particles::Release bead(bool at_rest) {
  particles::Release r;
  r.positions = {Vec3::Zero()};
  r.radius = kRadius;
  r.density = kParticleDensity;
  r.velocity_of_fluid = !at_rest;
  return r;
}

// Max over the samples of |v_num − v_exact| / v_scale.
template <typename Exact>
double max_velocity_error(const std::vector<testing_support::Sample>& samples, Exact exact,
                          double scale) {
  double worst = 0;
  for (const auto& s : samples) worst = std::max(worst, (s.velocity - exact(s.t)).norm() / scale);
  return worst;
}

double settling_error(history::Method method, double dt) {
  const flows::UniformFlow quiescent(flows::UniformFlowParameters{});
  const double end = 20 * kTauP;
  particles::MreModel m = model(method);
  m.history.window = 10 * dt;  // ten quadrature steps in the window (thesis §3.6.2)
  const auto samples = run_single(quiescent, m, bead(true), dt, end, std::lround(kTauP / dt));
  reference::SettlingParameters p;
  p.radius = kRadius;
  p.particle_density = kParticleDensity;
  p.fluid_density = kFluidDensity;
  p.kinematic_viscosity = kNu;
  const reference::SettlingSolution exact(p, method == history::Method::none
                                                 ? reference::BassetHistory::neglected
                                                 : reference::BassetHistory::included);
  return max_velocity_error(
      samples, [&](double t) { return exact.velocity(t); }, exact.terminal_velocity().norm());
}

}  // namespace

// Without history the motion is an ODE: AB2 is second order, error ≈ C (Δt/τ_p)². Measured
// C ≈ 0.045 (2.8e-5 at Δt = τ_p/40); the bound 1e-4 leaves a factor 3.5.
TEST(MreSettling, WithoutHistoryIsSecondOrder) {
  const double coarse = settling_error(history::Method::none, kTauP / 20);
  const double fine = settling_error(history::Method::none, kTauP / 40);
  std::printf("measured settling none: error(tau/20) = %.3e, error(tau/40) = %.3e, order %.2f\n",
              coarse, fine, testing_support::observed_order(coarse, fine));
  EXPECT_LT(fine, 1e-4);
  EXPECT_NEAR(testing_support::observed_order(coarse, fine), 2.0, 0.2) << coarse << " " << fine;
}

// With the full history (Xu & Nadim 2015: erfc closed form) the scheme stays second order (the
// order-2 Daitche quadrature is O(h^2.5), thesis Fig. 3.1). Measured 6.7e-6 at Δt = τ_p/40,
// order 2.03; the bound 3e-5 leaves a factor 4.5.
TEST(MreSettling, WithFullHistoryConverges) {
  const double coarse = settling_error(history::Method::full, kTauP / 20);
  const double fine = settling_error(history::Method::full, kTauP / 40);
  std::printf("measured settling full: error(tau/20) = %.3e, error(tau/40) = %.3e, order %.2f\n",
              coarse, fine, testing_support::observed_order(coarse, fine));
  EXPECT_LT(fine, 3e-5) << coarse << " " << fine;
  EXPECT_GE(testing_support::observed_order(coarse, fine), 1.8) << coarse << " " << fine;
}

// The bounded-memory history (window 10 quadrature steps + 10 exponentials) stays close to the
// exact solution: its kernel error is ~1e-3 of the history force (thesis Fig. 3.12).
TEST(MreSettling, WindowTailIsCloseToExact) {
  const double error = settling_error(history::Method::window_tail, kTauP / 40);
  std::printf("measured settling window_tail: error(tau/40) = %.3e\n", error);
  EXPECT_LT(error, 5e-3);
}

namespace {

double oscillation_error(history::Method method, double dt, double* amplitude_ratio = nullptr) {
  // u = U sin(ω t) along x, ω τ_p = 1, released with the fluid velocity (u(0) = 0).
  flows::OscillatingFlowParameters f;
  f.direction = Vec3(1, 0, 0);
  f.amplitude = 0.01;
  f.angular_frequency = 1.0 / kTauP;
  const flows::OscillatingFlow flow(f);
  particles::MreModel m = model(method);
  m.forces.gravity = Vec3::Zero();
  const double period = 2 * M_PI / f.angular_frequency;
  const auto samples = run_single(flow, m, bead(false), dt, 5 * period,
                                  std::max(1L, std::lround(0.05 * period / dt)));
  reference::OscillatingFlowParameters p;
  p.radius = kRadius;
  p.particle_density = kParticleDensity;
  p.fluid_density = kFluidDensity;
  p.kinematic_viscosity = kNu;
  p.amplitude = Vec3(f.amplitude, 0, 0);
  p.angular_frequency = f.angular_frequency;
  const reference::OscillatingFlowSolution exact(p, method == history::Method::none
                                                        ? reference::BassetHistory::neglected
                                                        : reference::BassetHistory::included);
  if (amplitude_ratio) *amplitude_ratio = std::abs(exact.response_factor());
  return max_velocity_error(
      samples, [&](double t) { return exact.velocity(t); }, f.amplitude);
}

}  // namespace

// AB2: measured 1.5e-4 of U at Δt = τ_p/40 (ωτ_p = 1), order 2.00; bound 4e-4.
TEST(MreOscillation, WithoutHistory) {
  const double coarse = oscillation_error(history::Method::none, kTauP / 20);
  const double fine = oscillation_error(history::Method::none, kTauP / 40);
  std::printf("measured oscillation none: error(tau/20) = %.3e, error(tau/40) = %.3e, order %.2f\n",
              coarse, fine, testing_support::observed_order(coarse, fine));
  EXPECT_LT(fine, 4e-4);
  EXPECT_NEAR(testing_support::observed_order(coarse, fine), 2.0, 0.2) << coarse << " " << fine;
}

// Full history: measured 6.6e-5 of U at Δt = τ_p/40, order 2.00; bound 2e-4.
TEST(MreOscillation, WithFullHistory) {
  const double coarse = oscillation_error(history::Method::full, kTauP / 20);
  const double fine = oscillation_error(history::Method::full, kTauP / 40);
  std::printf("measured oscillation full: error(tau/20) = %.3e, error(tau/40) = %.3e, order %.2f\n",
              coarse, fine, testing_support::observed_order(coarse, fine));
  EXPECT_LT(fine, 2e-4) << coarse << " " << fine;
  EXPECT_GE(testing_support::observed_order(coarse, fine), 1.8) << coarse << " " << fine;
}

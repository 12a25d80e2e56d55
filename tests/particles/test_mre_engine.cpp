// Properties of the Maxey–Riley integrator that have exact answers: terminal velocities of every
// drag law, relaxation of the particle spin, periodic wrapping, bounded history memory and
// results independent of the number of threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "flows/cellular_flow.hpp"
#include "flows/solid_body_rotation.hpp"
#include "flows/uniform_flow.hpp"
#include "mre_test_support.hpp"
#include "particles/forces/terminal_velocity.hpp"

namespace {

using namespace riley;
using testing_support::run_single;

particles::MreModel water(history::Method method = history::Method::none) {
  particles::MreModel m;
  m.fluid.density = 1000;
  m.fluid.kinematic_viscosity = 1e-6;
  m.history.method = method;
  m.history.kernel = history::kernel_table("I1", 10);
  return m;
}

}  // namespace

// A 0.2 mm sand grain (ρ_p = 2650) settles in still water until drag balances weight minus
// buoyancy; for every drag law the engine's velocity after 40 τ_p must equal the force balance
// solved independently (Brent's method, particles/forces/terminal_velocity.hpp). Without history
// the approach is exponential (e^-40 ~ 4e-18), so what remains is the AB2 fixed point, which
// is exact for a steady state: the tolerance 1e-9 is round-off over 10^4 steps.
TEST(MreEngine, TerminalVelocityOfEveryDragLaw) {
  const double radius = 2e-4, density = 2650;
  for (auto law : {particles::DragLaw::of<particles::StokesDrag>(),
                   particles::DragLaw::of<particles::SchillerNaumannDrag>(),
                   particles::DragLaw::of<particles::HaiderLevenspielDrag>(),
                   particles::DragLaw::of<particles::GanserDrag>(),
                   particles::DragLaw::of<particles::ChienDrag>()}) {
    particles::MreModel m = water();
    m.forces.drag = law;
    const flows::UniformFlow quiescent(flows::UniformFlowParameters{});
    particles::Release r;
    r.positions = {Vec3::Zero()};
    r.radius = radius;
    r.density = density;
    const double tau = particles::response_time(radius, density, m.fluid);
    const auto samples = run_single(quiescent, m, r, tau / 100, 40 * tau);
    particles::SettlingProblem problem;
    problem.drag.law = law;
    problem.particle_radius = radius;
    problem.particle_density = density;
    problem.fluid_density = 1000;
    problem.kinematic_viscosity = 1e-6;
    problem.gravity = 9.81;
    const double expected = particles::terminal_velocity(problem);
    EXPECT_NEAR(-samples.back().velocity.z() / expected, 1.0, 1e-9)
        << law.name() << ": v = " << samples.back().velocity.z() << ", balance " << expected;
  }
}

// With Rubinow–Keller torque only, I_p dΩ/dt = 8πμa³(ω/2 − Ω): a particle co-moving with a
// fluid in solid-body rotation (ω/2 = Ω_f) and released without spin spins up as
// Ω(t) = Ω_f (1 − e^{−t/τ_r}), τ_r = ρ_p a²/(15μ). The trapezoidal rule is second order:
// error ≈ (Δt/τ_r)²/12 relative; with Δt = τ_r/50 below 5e-5.
TEST(MreEngine, SpinRelaxesToHalfTheVorticity) {
  particles::MreModel m = water();
  m.forces.torque = particles::TorqueLaw::of<particles::RubinowKellerTorque>();
  m.forces.gravity = Vec3::Zero();
  m.forces.drag = particles::DragLaw::of<particles::StokesDrag>();
  flows::SolidBodyRotationParameters p;
  p.angular_velocity = Vec3(0, 0, 2.0);
  const flows::SolidBodyRotation flow(p);
  particles::Release r;
  r.positions = {Vec3::Zero()};  // on the axis: no translation
  r.radius = 1e-3;
  r.density = 2000;
  r.spin_of_fluid = false;
  r.angular_velocity = Vec3::Zero();
  const double tau_r = r.density * r.radius * r.radius / (15 * m.fluid.dynamic_viscosity());
  particles::MreIntegrator integrator(flow, m, tau_r / 50);
  integrator.add_release(r);
  integrator.run(2 * tau_r, [](const particles::MreIntegrator&) { return true; });
  const double t = integrator.time();
  const double exact = 2.0 * (1 - std::exp(-t / tau_r));
  EXPECT_NEAR(integrator.particles().wz[0] / exact, 1.0, 5e-5);
}

// Positions stay in the periodic box [0, 2πL)² of the cellular flow.
TEST(MreEngine, PeriodicFlowWrapsPositions) {
  particles::MreModel m = water(history::Method::window_tail);
  m.forces.gravity = Vec3(0, -9.81, 0);
  m.history.window = 0.03;
  const flows::CellularFlow flow(flows::CellularFlowParameters{});
  particles::MreIntegrator integrator(flow, m, 0.003);
  particles::Release r;
  for (int i = 0; i < 300; ++i) r.positions.emplace_back(0.002 * i, 0.31, 0);
  r.radius = 3.9685e-4;
  r.density = 1500;
  integrator.add_release(r);
  const double side = 2 * M_PI * 0.1;
  bool inside = true;
  integrator.run(3.0, [&](const particles::MreIntegrator& it) {
    const auto& s = it.particles();
    for (std::size_t p = 0; p < s.size(); ++p) {
      inside = inside && s.x[p] >= 0 && s.x[p] < side && s.y[p] >= 0 && s.y[p] < side;
    }
    return true;
  });
  EXPECT_TRUE(inside);
}

// window_tail: the history state per particle does not grow with time (thesis Eq. 3.72).
TEST(MreEngine, WindowTailMemoryIsBounded) {
  particles::MreModel m = water(history::Method::window_tail);
  m.history.window = 0.03;
  const flows::CellularFlow flow(flows::CellularFlowParameters{});
  particles::MreIntegrator integrator(flow, m, 0.003);
  particles::Release r;
  r.positions = {Vec3(0.1, 0.1, 0)};
  r.radius = 3.9685e-4;
  r.density = 1500;
  integrator.add_release(r);
  std::size_t after_window = 0;
  std::size_t largest = 0;
  integrator.run(3.0, [&](const particles::MreIntegrator& it) {
    if (it.step_count() == 20) after_window = it.history_bytes_per_particle();
    largest = std::max(largest, it.history_bytes_per_particle());
    return true;
  });
  EXPECT_GT(after_window, 0u);
  EXPECT_EQ(largest, after_window);
}

// Each particle's update reads only its own state: the trajectories must be bit-identical for
// one and two threads.
TEST(MreEngine, ResultsDoNotDependOnTheThreadCount) {
  auto run_with = [](int threads) {
    omp_set_num_threads(threads);
    particles::MreModel m = water(history::Method::window_tail);
    m.forces.gravity = Vec3(0, -9.81, 0);
    m.forces.drag = particles::DragLaw::of<particles::SchillerNaumannDrag>();
    m.history.window = 0.03;
    const flows::CellularFlow flow(flows::CellularFlowParameters{});
    particles::MreIntegrator integrator(flow, m, 0.003);
    particles::Release r;
    for (int i = 0; i < 2000; ++i) r.positions.emplace_back(0.0003 * i, 0.0002 * i, 0);
    r.radius = 3.9685e-4;
    r.density = 1500;
    integrator.add_release(r);
    integrator.run(0.3, [](const particles::MreIntegrator&) { return true; });
    return integrator.particles().x;
  };
  const std::vector<double> one = run_with(1);
  const std::vector<double> two = run_with(2);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one, two);
}

// The forces without history at the release, F_NH,0, against a hand evaluation of thesis
// Eq. (3.50)–(3.51) with every term on, Faxén included, in the cellular flow (where Δu = −2u/L²
// is not zero): weight − buoyancy, F_U = m_f Du/Dt, ½ m_f (Du/Dt + a²/10 D(Δu)/Dt), and Stokes
// drag on ũ − v, ũ = u + a²Δu/6. Round-off only: tolerance 1e-12 relative.
TEST(MreEngine, InitialForcesMatchTheMaxeyRileyTerms) {
  particles::MreModel m = water(history::Method::none);
  m.forces.faxen = true;
  m.forces.gravity = Vec3(0, -9.81, 0);
  flows::CellularFlowParameters cells;
  cells.length = 0.01;  // a/L = 0.2: the Faxén terms are ~1 % of drag and added mass
  const flows::CellularFlow flow(cells);
  particles::MreIntegrator integrator(flow, m, 0.003);
  particles::Release r;
  const Vec3 x(0.0031, 0.0047, 0.0);
  r.positions = {x};
  r.velocity_of_fluid = false;
  r.velocity = Vec3(0.01, -0.02, 0.0);
  r.radius = 2e-3;  // large, so that the Faxén terms are visible
  r.density = 1500;
  integrator.add_release(r);
  integrator.prepare();
  const auto& s = integrator.particles();

  const flows::FlowSample u = flow.sample(x, 0.0);
  const double a = r.radius, volume = 4.0 / 3.0 * M_PI * a * a * a;
  const double mp = r.density * volume, mf = 1000 * volume, mu = 1e-3;
  const Vec3 expected =
      (mp - mf) * m.forces.gravity + mf * u.material_derivative +
      0.5 * mf * (u.material_derivative + a * a / 10 * u.laplacian_material_derivative) +
      6 * M_PI * mu * a * (u.velocity + a * a / 6 * u.laplacian - r.velocity);
  const Vec3 got(s.fx[0], s.fy[0], s.fz[0]);
  EXPECT_LT((got - expected).norm(), 1e-12 * expected.norm())
      << got.transpose() << " vs " << expected.transpose();
  // The Faxén part is far above the tolerance (otherwise the test would not see it).
  const Vec3 faxen = 6 * M_PI * mu * a * a * a / 6 * u.laplacian +
                     0.5 * mf * a * a / 10 * u.laplacian_material_derivative;
  EXPECT_GT(faxen.norm(), 1e-4 * expected.norm());
}

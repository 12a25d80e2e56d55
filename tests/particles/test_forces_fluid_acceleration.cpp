// The undisturbed-flow, added-mass, gravity/buoyancy and Faxén terms (thesis Eq. 2.1, 3.49–3.51)
// against hand values and two exact consequences: a neutrally buoyant particle moving with the
// fluid accelerates exactly with it (it is a tracer), and a particle released from rest in still
// fluid starts with dv/dt = (m_p − m_f) g / (m_p + m_f/2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flows/cellular_flow.hpp"
#include "particles/forces/drag_force.hpp"
#include "particles/forces/fluid_acceleration_forces.hpp"

namespace riley::particles {
namespace {

constexpr double pi = std::numbers::pi;

TEST(FluidAccelerationForces, SphereMass) {
  // a = 1e-3 m, ρ = 2500: m = (4/3)π 1e-9·2500 = 1.04719755120e-5 kg
  EXPECT_NEAR(sphere_mass(1e-3, 2500.0), 1.04719755120e-5, 1e-16);
}

TEST(FluidAccelerationForces, HandValues) {
  const double m_f = 2e-6, a = 1e-3;
  const Vec3 du_dt(1.0, -2.0, 0.5), dlap_dt(100.0, 0.0, -300.0);
  // F_U = m_f Du/Dt
  EXPECT_NEAR((undisturbed_flow_force(m_f, du_dt) - Vec3(2e-6, -4e-6, 1e-6)).norm(), 0.0, 1e-21);
  // ½ m_f (Du/Dt + a²/10 D(Δu)/Dt) = 1e-6 (1 + 1e-5, −2, 0.5 − 3e-5)
  const Vec3 added = added_mass_explicit_force(m_f, a, du_dt, dlap_dt);
  EXPECT_NEAR((added - 1e-6 * Vec3(1.00001, -2.0, 0.49997)).norm(), 0.0, 1e-20);
  // F_U* = F_U + that (thesis Eq. 3.51); without Faxén: 3/2 m_f Du/Dt
  EXPECT_NEAR((fluid_acceleration_force(m_f, a, du_dt, dlap_dt) -
               (undisturbed_flow_force(m_f, du_dt) + added))
                  .norm(),
              0.0, 1e-21);
  EXPECT_NEAR((fluid_acceleration_force(m_f, a, du_dt, Vec3::Zero()) - 1.5 * m_f * du_dt).norm(),
              0.0, 1e-21);
  EXPECT_EQ(effective_mass(3e-6, m_f), 4e-6);
  // F_W = (m_p − m_f) g: a heavy particle is pushed along g, a light one against it.
  const Vec3 g(0, 0, -9.81);
  EXPECT_NEAR(weight_minus_buoyancy(3e-6, m_f, g)(2), -9.81e-6, 1e-20);
  EXPECT_GT(weight_minus_buoyancy(1e-6, m_f, g)(2), 0.0);
}

TEST(FluidAccelerationForces, NeutrallyBuoyantParticleIsATracer) {
  // m_p = m_f and v = u: drag vanishes and (m_p + m_f/2) dv/dt = F_U* + F_W = (3/2) m_f Du/Dt,
  // so dv/dt = Du/Dt exactly (thesis Ch. 2: a neutrally buoyant point particle follows the flow).
  const flows::CellularFlow flow(flows::CellularFlowParameters{});
  const double a = 1e-4, m = sphere_mass(a, 1000.0);
  const Vec3 x(0.03, 0.11, 0.0);
  const flows::FlowSample s = flow.sample(x, 0.37);
  const Vec3 force = fluid_acceleration_force(m, a, s.material_derivative, Vec3::Zero()) +
                     weight_minus_buoyancy(m, m, Vec3(0, -9.81, 0)) +
                     drag_force(DragModel{}, s.velocity - s.velocity, a, 1000.0, 1e-6);
  const Vec3 acceleration = force / effective_mass(m, m);
  EXPECT_NEAR((acceleration - s.material_derivative).norm(), 0.0,
              1e-14 * s.material_derivative.norm());
}

TEST(FluidAccelerationForces, ReleaseFromRestInStillFluid) {
  // ρ_p = 2500, ρ_f = 1000: dv/dt(0) = (2500 − 1000) g / (2500 + 500) = g/2.
  const double a = 2e-4, m_p = sphere_mass(a, 2500.0), m_f = sphere_mass(a, 1000.0);
  const Vec3 g(0, 0, -9.81);
  const Vec3 acceleration = weight_minus_buoyancy(m_p, m_f, g) / effective_mass(m_p, m_f);
  EXPECT_NEAR(acceleration(2), -9.81 / 2, 1e-14);
}

TEST(FluidAccelerationForces, FaxenSlipInTheCellularFlow) {
  // The cellular flow has Δu = −(2/L²) u, so the Faxén slip is u (1 − a²/(3L²)) − v:
  // with a = 3.9685e-4 m and L = 0.1 m (Table 3.1), the correction is a²/(3L²) = 5.2497e-6
  // (the thesis's a/L ≈ 0.004 of Eq. 3.74: negligible, as it says).
  const flows::CellularFlow flow(flows::CellularFlowParameters{});
  const double a = 3.9685e-4;
  const flows::FlowSample s = flow.sample(Vec3(0.02, 0.05, 0.0), 0.1);
  const Vec3 v(0.01, -0.17, 0.0);
  const Vec3 slip = faxen_slip(s.velocity, v, a, s.laplacian);
  const double correction = a * a / (3 * 0.01);
  EXPECT_NEAR(correction, 5.24970e-6, 1e-10);
  EXPECT_NEAR((slip - (s.velocity * (1 - correction) - v)).norm(), 0.0, 1e-16);
}

}  // namespace
}  // namespace riley::particles

// Lift (Saffman, Mei, Rubinow–Keller) and torque (Rubinow–Keller) against hand values and the
// directions derived in lift_laws.hpp. Hand values to 12 digits (30-digit arithmetic); 1e-11
// relative tolerance for the same closed forms evaluated in double precision.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "flows/vorticity.hpp"
#include "particles/forces/hydrodynamic_torque.hpp"
#include "particles/forces/lift_laws.hpp"

namespace riley::particles {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double rho = 1000.0, nu = 1e-6, mu = rho * nu;

// Simple shear u = (G y, 0, 0): the gradient G(0, 1) = G, vorticity (0, 0, −G).
Vec3 shear_vorticity(double shear_rate) {
  Mat3 gradient = Mat3::Zero();
  gradient(0, 1) = shear_rate;
  return flows::vorticity(gradient);
}

TEST(LiftLaws, NameTables) {
  EXPECT_EQ(ShearLiftLaw::named("mei", "shear lift law"), ShearLiftLaw::of<MeiLift>());
  EXPECT_EQ(ShearLiftLaw::of<SaffmanLift>().name(), "saffman");
  EXPECT_EQ(SpinLiftLaw::named("rubinow_keller", "spin lift law"),
            SpinLiftLaw::of<RubinowKellerLift>());
  EXPECT_EQ(TorqueLaw::named("none", "torque law"), TorqueLaw::of<NoTorque>());
  EXPECT_THROW((void)ShearLiftLaw::named("saffmann", "shear lift law"), core::InputError);
}

TEST(SaffmanLift, HandValue) {
  // a = 1e-4 m, water, G = 10 1/s, a particle lagging the fluid by W = 0.01 m/s:
  // |F| = 6.46 μ a² W √(G/ν) = 6.46·1e-3·1e-8·0.01·√(1e7) = 2.04283136847e-9 N, along +y.
  const Vec3 f = saffman_lift(Vec3(0.01, 0, 0), shear_vorticity(10.0), 1e-4, rho, nu);
  EXPECT_NEAR(f(1), 2.04283136847e-9, 2.04e-9 * 1e-11);
  EXPECT_EQ(f(0), 0.0);
  EXPECT_EQ(f(2), 0.0);
  // Same in the diameter form 1.615 μ d² W √(G/ν).
  EXPECT_NEAR(f(1), 1.615 * mu * 4e-8 * 0.01 * std::sqrt(10.0 / nu), 1e-20);
}

TEST(SaffmanLift, LaggingParticlesDriftTowardsTheFasterFluid) {
  for (const double shear_rate : {10.0, -10.0}) {  // faster fluid at +y, then at −y
    const Vec3 vorticity = shear_vorticity(shear_rate);
    const Vec3 towards_faster(0, shear_rate > 0 ? 1.0 : -1.0, 0);
    // Lagging (v_x < u_x, w = u − v along +x) and leading (w along −x), both flow directions of
    // the relative motion.
    const Vec3 lagging = saffman_lift(Vec3(0.01, 0, 0), vorticity, 1e-4, rho, nu);
    const Vec3 leading = saffman_lift(Vec3(-0.01, 0, 0), vorticity, 1e-4, rho, nu);
    EXPECT_GT(lagging.dot(towards_faster), 0.0) << "G = " << shear_rate;
    EXPECT_LT(leading.dot(towards_faster), 0.0) << "G = " << shear_rate;
  }
  // A heavy particle settling through a horizontal-velocity shear: u = (G y, 0, 0) is unchanged
  // but the slip is vertical: no force along y, the lift is along the flow (∓x) — the force is
  // always perpendicular to both the slip and the vorticity.
  const Vec3 f = saffman_lift(Vec3(0, 0.02, 0), shear_vorticity(10.0), 1e-4, rho, nu);
  EXPECT_NEAR(f.dot(Vec3(0, 0.02, 0)), 0.0, 1e-25);
  EXPECT_NEAR(f.dot(shear_vorticity(10.0)), 0.0, 1e-25);
  EXPECT_EQ(saffman_lift(Vec3(0.01, 0, 0), Vec3::Zero(), 1e-4, rho, nu), Vec3::Zero());
}

TEST(MeiLift, CorrectionHandValues) {
  // Re_d = 20, β = 0.1: √β = 0.316227766; (1 − 0.104797882) e^{−2} + 0.104797882 = 0.225950313898
  EXPECT_NEAR(mei_lift_correction(20.0, 0.1), 0.225950313898, 1e-11);
  // Re_d = 60, β = 0.1: 0.0524 √6 = 0.128353262522
  EXPECT_NEAR(mei_lift_correction(60.0, 0.1), 0.128353262522, 1e-11);
  // Re_d → 0: C = 1 for any β (Saffman's limit).
  EXPECT_DOUBLE_EQ(mei_lift_correction(0.0, 0.3), 1.0);
  // The switch at Re_d = 40 is discontinuous in Mei's fit: 0.121194080390 → 0.0524 √4 = 0.1048.
  EXPECT_NEAR(mei_lift_correction(40.0, 0.1), 0.121194080390, 1e-11);
  EXPECT_NEAR(mei_lift_correction(std::nextafter(40.0, 41.0), 0.1), 0.1048, 1e-11);
}

TEST(MeiLift, ForceIsCorrectionTimesSaffman) {
  // a = 1e-3 m, |w| = 0.01 m/s → Re_d = 2·1e-3·0.01/1e-6 = 20; |ω| = 1 → β = |ω| a / |w| = 0.1.
  const Vec3 slip(0.01, 0, 0), vorticity = shear_vorticity(1.0);
  const Vec3 saffman = saffman_lift(slip, vorticity, 1e-3, rho, nu);
  const Vec3 mei = mei_lift(slip, vorticity, 1e-3, rho, nu);
  EXPECT_NEAR((mei - 0.225950313898 * saffman).norm(), 0.0, 1e-11 * saffman.norm());
  // Through the registry, as the integrator calls it.
  const LiftInput in{slip, vorticity, Vec3::Zero(), 1e-3, rho, nu};
  EXPECT_EQ(lift_force(ShearLiftLaw::of<MeiLift>(), in), mei);
  EXPECT_EQ(lift_force(ShearLiftLaw::of<NoLift>(), in), Vec3::Zero());
  EXPECT_EQ(mei_lift(Vec3::Zero(), vorticity, 1e-3, rho, nu), Vec3::Zero());
}

TEST(RubinowKellerLift, MagnusDirectionAndHandValue) {
  // A ball moving along +x at 1 m/s in still fluid (w = u − v = −x̂) with backspin Ω_p = 10 ẑ
  // (its top moves backwards): F = π a³ ρ_f w × Ω_p = π·1e-9·1e3·(−x̂ × 10ẑ) = 3.14159265359e-5 ŷ.
  const Vec3 f = rubinow_keller_lift(Vec3(-1, 0, 0), Vec3(0, 0, 10), Vec3::Zero(), 1e-3, rho);
  EXPECT_NEAR(f(1), pi * 1e-5, 1e-16);
  EXPECT_EQ(f(0), 0.0);
  // In a vortical flow only the rotation relative to the fluid counts: Ω_p = ω/2 gives no lift.
  const Vec3 vorticity(0.4, -2.0, 6.0);
  EXPECT_NEAR(
      rubinow_keller_lift(Vec3(0.3, 0.1, -0.2), 0.5 * vorticity, vorticity, 1e-3, rho).norm(), 0.0,
      1e-25);
  const LiftInput spinning{Vec3(1, 0, 0), Vec3::Zero(), Vec3(0, 0, 1), 1e-3, rho, nu};
  EXPECT_EQ(lift_force(SpinLiftLaw::of<NoLift>(), spinning), Vec3::Zero());
  EXPECT_EQ(lift_force(SpinLiftLaw::of<RubinowKellerLift>(), spinning),
            rubinow_keller_lift(Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3::Zero(), 1e-3, rho));
}

TEST(RubinowKellerTorque, HandValueAndSplit) {
  // μ = 1e-3 Pa s, a = 1e-3 m, ω = 2 ẑ, Ω_p = 0: T = 8π μ a³ ω/2 = 8π·1e-12 ẑ = 2.51327412287e-11
  // ẑ.
  const LinearTorque torque = rubinow_keller_torque(Vec3(0, 0, 2), 1e-3, mu);
  EXPECT_NEAR(torque.coefficient, 8 * pi * 1e-12, 1e-25);
  EXPECT_NEAR(torque.at(Vec3::Zero())(2), 2.51327412287e-11, 1e-22);
  // T = 8π μ a³ (ω/2 − Ω_p) for any Ω_p; zero at Ω_p = ω/2.
  const Vec3 spin(3.0, -1.0, 0.5);
  const Vec3 expected = 8 * pi * mu * 1e-9 * (Vec3(0, 0, 1) - spin);
  EXPECT_NEAR((torque.at(spin) - expected).norm(), 0.0, 1e-24);
  EXPECT_NEAR(torque.at(Vec3(0, 0, 1)).norm(), 0.0, 1e-26);
  EXPECT_EQ(hydrodynamic_torque(TorqueLaw::of<NoTorque>(), Vec3(0, 0, 2), 1e-3, mu).at(spin),
            Vec3::Zero());
}

TEST(RubinowKellerTorque, ImplicitRelaxationToHalfTheVorticity) {
  // I dΩ/dt = T = e − c Ω relaxes Ω to ω/2 with τ_r = I/c = (2/5 m_p a²)/(8π μ a³) = ρ_p a²/(15 μ)
  // (= 0.2 s for ρ_p = 3000, a = 1e-3, μ = 1e-3). Backward Euler with the split — the stiff −cΩ
  // at the new level — is stable for any Δt and, with Δt = τ_r/1000, matches e^{−t/τ_r} to
  // first order (error ≈ t Δt/(2 τ_r²) e^{−t/τ_r} = 1.8e-4 at t = τ_r).
  const double a = 1e-3, rho_p = 3000.0;
  const double inertia = 0.4 * (4.0 / 3.0 * pi * a * a * a * rho_p) * a * a;
  const Vec3 vorticity(0, 0, 2);
  const LinearTorque torque = rubinow_keller_torque(vorticity, a, mu);
  const double tau = inertia / torque.coefficient;
  EXPECT_NEAR(tau, rho_p * a * a / (15 * mu), 1e-15);
  EXPECT_NEAR(tau, 0.2, 1e-15);
  double spin_z = 0.0;
  const double dt = tau / 1000;
  for (int step = 0; step < 1000; ++step) {
    spin_z =
        (inertia * spin_z + dt * torque.explicit_part(2)) / (inertia + dt * torque.coefficient);
  }
  const double exact = 1.0 - std::exp(-1.0);
  EXPECT_NEAR(spin_z, exact, 2.5e-4);
  EXPECT_GT(std::abs(spin_z - exact), 1e-5);  // a first-order scheme: the error is there
  // A huge step is stable and lands on the equilibrium ω/2.
  spin_z = (inertia * 0.0 + 1e6 * tau * torque.explicit_part(2)) /
           (inertia + 1e6 * tau * torque.coefficient);
  EXPECT_NEAR(spin_z, 1.0, 1e-5);
}

}  // namespace
}  // namespace riley::particles

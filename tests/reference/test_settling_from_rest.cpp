// Settling from rest and impulsive start in a quiescent fluid (Xu & Nadim 2015).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/error.hpp"
#include "mpmath_values.hpp"
#include "mre_residual.hpp"
#include "record.hpp"
#include "reference/settling_from_rest.hpp"
#include "reference/talbot_inversion.hpp"
#include "tanh_sinh.hpp"

namespace riley::reference {
namespace {

using Complex = std::complex<double>;
using LongComplex = std::complex<long double>;

// A glass bead (a = 1 mm, ρ_p = 2500) in water.
SettlingParameters glass_bead() {
  SettlingParameters p;
  p.radius = 1e-3;
  p.particle_density = 2500.0;
  p.fluid_density = 1000.0;
  p.kinematic_viscosity = 1e-6;
  p.gravity = Vec3(0.0, 0.0, -9.81);
  return p;
}

TEST(Settling, MatchesMpmathTalbotInversion) {
  // Five spheres: heavy (glass in water, the Riley example's sphere, a droplet in air) with complex
  // roots, light (ρ_p = 400, real roots) and ρ_p = 5ρ_f/8 (double root: the cluster contour).
  // Tolerance: rounding in the partial fractions gives ~1e-15 relative (measured); at the double
  // root the cluster contour, radius ~1e-2 |q|, loses two digits: ~1e-13 of the response scale
  // (1 = v_T or v0). Hence 1e-12 relative plus 2e-13 absolute.
  testing::WorstError simple("worst_error_simple_roots");
  testing::WorstError double_root("worst_error_double_root");
  for (const auto& entry : testing::settling_values) {
    SettlingParameters p;
    p.radius = entry.radius;
    p.particle_density = entry.particle_density;
    p.fluid_density = entry.fluid_density;
    p.kinematic_viscosity = entry.kinematic_viscosity;
    const SettlingSolution solution(p, BassetHistory::included);
    auto& worst = entry.particle_density == 625.0 ? double_root : simple;
    worst(std::abs(solution.gravity_response(entry.t) - entry.gravity_response) /
          std::abs(entry.gravity_response));
    worst(std::abs(solution.impulse_response(entry.t) - entry.impulse_response));
    EXPECT_NEAR(solution.gravity_response(entry.t), entry.gravity_response,
                1e-12 * std::abs(entry.gravity_response) + 2e-13)
        << "rho_p = " << entry.particle_density << " t = " << entry.t;
    EXPECT_NEAR(solution.impulse_response(entry.t), entry.impulse_response,
                1e-12 * std::abs(entry.impulse_response) + 2e-13)
        << "rho_p = " << entry.particle_density << " t = " << entry.t;
  }
}

TEST(Settling, WithoutHistoryTheLaplaceSolutionIsTheExponential) {
  // v = v_T + (v0 − v_T) e^{−t/τ_p}: the √s partial fractions (roots ±i/√τ_p) must reproduce it to
  // rounding relative to max(|v_T|, |v0|).
  SettlingParameters p = glass_bead();
  p.initial_velocity = Vec3(0.01, 0.0, 0.05);
  const SettlingSolution solution(p, BassetHistory::neglected);
  const double tau = solution.coefficients().response_time();
  for (double t : {0.0, 0.01 * tau, tau, 5.0 * tau, 40.0 * tau}) {
    const Vec3 exact = settling_velocity_without_history_closed_form(p, t);
    EXPECT_LE((solution.velocity(t) - exact).norm(), 1e-14 * solution.terminal_velocity().norm())
        << t;
  }
  // Displacement: x(t) = v_T t + (v0 − v_T) τ (1 − e^{−t/τ}).
  const double t = 3.0 * tau;
  const Vec3 vT = solution.terminal_velocity();
  const Vec3 x = vT * t + (p.initial_velocity - vT) * tau * (1.0 - std::exp(-t / tau));
  EXPECT_LE((solution.position(t) - x).norm(), 1e-14 * vT.norm() * t);
}

TEST(Settling, TerminalVelocityIsStokes) {
  // v_T = (m_p − m_f) g/(6πμa) = (2/9)(ρ_p − ρ_f) g a²/μ.
  const SettlingParameters p = glass_bead();
  const SettlingSolution solution(p, BassetHistory::included);
  const double stokes = 2.0 / 9.0 * (2500.0 - 1000.0) * 9.81 * 1e-6 / (1000.0 * 1e-6);
  EXPECT_NEAR(solution.terminal_velocity().z(), -stokes, 1e-15 * stokes);
  EXPECT_NEAR(solution.terminal_velocity().x(), 0.0, 0.0);
}

TEST(Settling, BassetAlgebraicApproachToTerminalVelocity) {
  // Small-s expansion of k/(s Q(√s)), β = b/k, μ = M/k:
  //   v/v_T = 1 − β/√(πt) + (β³ − 2βμ)/(2√π) t^{−3/2} + O(t^{−5/2}),   β/√π = a/√(πν).
  // The remainder after three terms must scale like t^{−5/2}: observed order from t and 4t.
  const SettlingParameters p = glass_bead();
  const SettlingSolution solution(p, BassetHistory::included);
  const auto& c = solution.coefficients();
  const double beta = c.history_sqrt_s / c.drag, mu = c.effective_mass / c.drag;
  EXPECT_NEAR(beta / std::sqrt(std::numbers::pi),
              p.radius / std::sqrt(std::numbers::pi * p.kinematic_viscosity), 1e-15);
  const auto remainder = [&](double t) {
    return solution.gravity_response(t) - 1.0 + beta / std::sqrt(std::numbers::pi * t) -
           (beta * beta * beta - 2.0 * beta * mu) / (2.0 * std::sqrt(std::numbers::pi)) *
               std::pow(t, -1.5);
  };
  const double tau = c.response_time();
  for (double t : {200.0 * tau, 800.0 * tau}) {
    const double order = std::log(remainder(t) / remainder(4.0 * t)) / std::log(4.0);
    EXPECT_NEAR(order, 2.5, 0.1) << t / tau;  // next term O(t^{-7/2}) shifts the ratio by ~τ/t
  }
  // Without history the approach is exponential: at t = 40 τ_p nothing is left (e^{−40}).
  const SettlingSolution without(p, BassetHistory::neglected);
  EXPECT_NEAR(without.gravity_response(40.0 * tau), 1.0, 1e-15);
  EXPECT_GT(1.0 - solution.gravity_response(40.0 * tau),
            0.1 * beta / std::sqrt(std::numbers::pi * 40.0 * tau));
}

TEST(Settling, ImpulsiveStartDecaysLikeTMinusThreeHalves) {
  // M/Q(√s) = μ(1 − β√s + ...): v/v0 → μβ/(2√π) t^{−3/2} (positive: no velocity reversal).
  const SettlingParameters p = glass_bead();
  const SettlingSolution solution(p, BassetHistory::included);
  const auto& c = solution.coefficients();
  const double beta = c.history_sqrt_s / c.drag, mu = c.effective_mass / c.drag;
  const double tau = c.response_time();
  const double t = 2000.0 * tau;
  const double leading = mu * beta / (2.0 * std::sqrt(std::numbers::pi)) * std::pow(t, -1.5);
  EXPECT_NEAR(solution.impulse_response(t) / leading, 1.0, 5e-3);  // relative correction O(τ/t)
  EXPECT_NEAR(solution.impulse_response(0.0), 1.0, 1e-15);
}

TEST(Settling, VelocityIncreasesMonotonically) {
  // Belmonte, Jacobsen & Jayaraman (2001): the settling sphere approaches v_T monotonically.
  for (double density : {400.0, 625.0, 2500.0, 19300.0}) {
    SettlingParameters p = glass_bead();
    p.particle_density = density;
    const SettlingSolution solution(p, BassetHistory::included);
    const double tau = solution.coefficients().response_time();
    double previous = 0.0;
    for (double t = 0.01 * tau; t < 200.0 * tau; t *= 1.3) {
      const double response = solution.gravity_response(t);
      EXPECT_GT(response, previous) << density << " " << t / tau;
      EXPECT_LT(response, 1.0) << density << " " << t / tau;
      previous = response;
    }
  }
}

TEST(Settling, DoubleRootDensityIsContinuous) {
  // ρ_p = 5ρ_f/8 makes Q(√s) a perfect square; the cluster contour must join the simple-root
  // formula of the neighbouring densities: |Δv| = O(Δρ) with a small constant.
  SettlingParameters p = glass_bead();
  p.particle_density = 625.0;
  const SettlingSolution exact(p, BassetHistory::included);
  p.particle_density = 625.0 * (1.0 + 2e-3);  // just outside the cluster tolerance
  const SettlingSolution above(p, BassetHistory::included);
  p.particle_density = 625.0 * (1.0 - 2e-3);
  const SettlingSolution below(p, BassetHistory::included);
  const double tau = exact.coefficients().response_time();
  for (double t : {0.1 * tau, tau, 10.0 * tau}) {
    const double mean = 0.5 * (above.gravity_response(t) + below.gravity_response(t));
    EXPECT_NEAR(exact.gravity_response(t), mean, 1e-6) << t / tau;  // O(Δρ²) ≈ 4e-6 relative
  }
}

TEST(Settling, SatisfiesTheMaxeyRileyEquationInTheTimeDomain) {
  // Residual of M a = −k v − C_B d/dt ∫ v/√(t−τ) + (m_p − m_f) g (slip g = −v), by quadrature.
  // Measured ≤ 1e-15 of the largest force with simple roots, 3e-13 at the double root (contour).
  for (double density : {400.0, 625.0, 2500.0}) {
    SettlingParameters p = glass_bead();
    p.particle_density = density;
    p.initial_velocity = Vec3(0.0, 0.0, 0.02);  // an upward throw: impulse and gravity parts
    for (BassetHistory history : {BassetHistory::included, BassetHistory::neglected}) {
      testing::WorstError worst(
          fmt::format("worst_relative_residual_rho{:g}_{}", density,
                      history == BassetHistory::included ? "with" : "without"));
      const SettlingSolution solution(p, history);
      const auto& c = solution.coefficients();
      const double tau = c.response_time();
      const auto slip = [&](double tau_) { return Complex(-solution.velocity(tau_).z()); };
      const auto slip_rate = [&](double tau_) { return Complex(-solution.acceleration(tau_).z()); };
      for (double t : {0.05 * tau, tau, 8.0 * tau, 100.0 * tau}) {
        const auto terms =
            testing::mre_residual(c, t, solution.acceleration(t).z(), 0.0, slip, slip_rate,
                                  (c.particle_mass - c.fluid_mass) * p.gravity.z());
        EXPECT_LE(worst(terms.relative()), 1e-12) << density << " t/tau = " << t / tau;
      }
    }
  }
}

TEST(Settling, EnergyBalance) {
  // Work of weight minus buoyancy = ½ M v² + drag dissipation k ∫ v² + history dissipation, the
  // last one zero without history and positive with it (the half-derivative is a positive
  // operator).
  const SettlingParameters p = glass_bead();
  for (BassetHistory history : {BassetHistory::neglected, BassetHistory::included}) {
    const SettlingSolution solution(p, history);
    const auto& c = solution.coefficients();
    const double t = 5.0 * c.response_time();
    const double weight = (c.particle_mass - c.fluid_mass) * p.gravity.z();
    const double work = weight * solution.position(t).z();
    const double kinetic = 0.5 * c.effective_mass * solution.velocity(t).squaredNorm();
    const double drag =
        c.drag *
        testing::tanh_sinh([&](double x, double) { return solution.velocity(x).squaredNorm(); }, t);
    const double history_dissipation = work - kinetic - drag;
    if (history == BassetHistory::neglected) {
      EXPECT_NEAR(history_dissipation, 0.0, 1e-12 * work);
    } else {
      EXPECT_GT(history_dissipation, 0.01 * work);
    }
  }
}

TEST(Settling, TalbotInversionAgreesForTheLightSphere) {
  // A bubble-like sphere (ρ_p = 100): real roots, strong history effect.
  SettlingParameters p = glass_bead();
  p.particle_density = 100.0;
  const SettlingSolution solution(p, BassetHistory::included);
  const auto& F = solution.gravity_response_transform();
  const LaplaceTransform transform = [&](LongComplex s) { return F(s); };
  const double tau = solution.coefficients().response_time();
  for (double t : {0.01 * tau, tau, 30.0 * tau}) {
    EXPECT_NEAR(talbot_inverse(transform, t), solution.gravity_response(t), 1e-11) << t / tau;
  }
}

TEST(Settling, RejectsNonPhysicalParameters) {
  SettlingParameters p = glass_bead();
  p.fluid_density = -1.0;
  EXPECT_THROW(SettlingSolution(p, BassetHistory::included), core::InputError);
}

}  // namespace
}  // namespace riley::reference

// Sphere in a uniform oscillating flow u = U sin(ωt + φ) (Xu & Nadim 2015).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "mpmath_values.hpp"
#include "mre_residual.hpp"
#include "record.hpp"
#include "reference/oscillating_flow.hpp"
#include "reference/pole_subtraction.hpp"

namespace riley::reference {
namespace {

using Complex = std::complex<double>;
using LongComplex = std::complex<long double>;

OscillatingFlowParameters glass_bead(double omega) {
  OscillatingFlowParameters p;
  p.radius = 1e-3;
  p.particle_density = 2500.0;
  p.fluid_density = 1000.0;
  p.kinematic_viscosity = 1e-6;
  p.amplitude = Vec3(0.02, 0.0, 0.0);
  p.angular_frequency = omega;
  return p;
}

TEST(OscillatingFlow, MatchesMpmathTalbotInversion) {
  // Velocity per unit U from rest, ωt up to 80 (13 periods); mpmath Talbot in 150 digits.
  // Tolerance relative to U: partial fractions with six roots, measured 2e-14; 1e-13.
  testing::WorstError worst("worst_error_per_unit_amplitude");
  for (const auto& entry : testing::oscillating_values) {
    OscillatingFlowParameters p;
    p.radius = entry.radius;
    p.particle_density = entry.particle_density;
    p.fluid_density = entry.fluid_density;
    p.kinematic_viscosity = entry.kinematic_viscosity;
    p.angular_frequency = entry.angular_frequency;
    p.phase = entry.phase;
    const OscillatingFlowSolution solution(p, BassetHistory::included);
    worst(std::abs(solution.flow_response(entry.t) - entry.velocity));
    EXPECT_NEAR(solution.flow_response(entry.t), entry.velocity, 1e-13)
        << "omega = " << entry.angular_frequency << " t = " << entry.t;
  }
}

TEST(OscillatingFlow, WithoutHistoryTheTransientIsExponential) {
  // v = U Im[H e^{i(ωt+φ)}] + (v0 − U Im[H e^{iφ}]) e^{−t/τ_p}, H = (i(3/2)m_f ω + k)/(iMω + k).
  OscillatingFlowParameters p = glass_bead(20.0);
  p.phase = 0.4;
  p.initial_velocity = Vec3(0.005, -0.002, 0.0);
  const OscillatingFlowSolution solution(p, BassetHistory::neglected);
  const auto& c = solution.coefficients();
  const Complex H = (Complex(0.0, 1.5 * c.fluid_mass * 20.0) + c.drag) /
                    (Complex(0.0, c.effective_mass * 20.0) + c.drag);
  EXPECT_LE(std::abs(solution.response_factor() - H), 1e-15 * std::abs(H));
  const double tau = c.response_time();
  for (double t : {0.0, 0.3 * tau, 2.0 * tau, 15.0 * tau}) {
    const Vec3 periodic = (H * std::polar(1.0, 20.0 * t + 0.4)).imag() * p.amplitude;
    const Vec3 initial_periodic = (H * std::polar(1.0, 0.4)).imag() * p.amplitude;
    const Vec3 exact = periodic + (p.initial_velocity - initial_periodic) * std::exp(-t / tau);
    // Six partial-fraction terms of size O(U) with erfcx on the real axis (Dawson parts cancel in
    // pairs): rounding ~1e-14 of U (measured 1.3e-14); 1e-13 of U.
    EXPECT_LE((solution.velocity(t) - exact).norm(), 1e-13 * p.amplitude.norm()) << t / tau;
    EXPECT_LE((solution.periodic_velocity(t) - periodic).norm(), 1e-15 * p.amplitude.norm());
  }
}

// Taylor coefficients r_0..r_n of N(q)/P(q) at q = 0 (power-series division).
std::vector<double> taylor_at_zero(const SqrtRationalTransform& F, int n) {
  const auto& N = F.numerators()[0];
  const auto& P = F.denominator();
  std::vector<double> r(n + 1);
  for (int j = 0; j <= n; ++j) {
    Complex value = N.coefficient(j);
    for (int i = 1; i <= j; ++i) value -= P.coefficient(i) * r[j - i];
    r[j] = (value / P.coefficient(0)).real();
  }
  return r;
}

TEST(OscillatingFlow, TransientDecaysAlgebraicallyWithHistory) {
  // Large-t behaviour of v − v_∞ from the expansion of v̂ at s = 0 in powers of q = √s (the poles
  // ±iω only contribute integer powers of s): r_1 q ↔ −r_1/(2√π) t^{−3/2}, r_3 q³ ↔ 3r_3/(4√π)
  // t^{−5/2}. From rest with φ = 0, v̂ = H(s) û(s) and H = 1 + O(s): r_1 = 0 and the transient
  // decays like t^{−5/2}; with a phase (u(0) ≠ 0) r_1 ≠ 0 and it decays like t^{−3/2}. Observed
  // orders from t and 4t (measured 2.506/2.503 and 1.502/1.501 at t/τ = 100/200: corrections
  // O(τ/t)); amplitudes to O(τ/t). Later times are not usable for φ = 0: the transient (~1e-11 U at
  // 1600 τ) drowns in the rounding of the phase ωt ~ 1e4 of the periodic part.
  for (double phase : {0.0, 0.9}) {
    OscillatingFlowParameters p = glass_bead(5.0);
    p.phase = phase;
    const OscillatingFlowSolution solution(p, BassetHistory::included);
    const auto r = taylor_at_zero(solution.flow_response_transform(), 3);
    const double U = p.amplitude.x();
    const double root_pi = std::sqrt(std::numbers::pi);
    const bool from_phase = phase != 0.0;
    EXPECT_EQ(from_phase, std::abs(r[1]) > 1e-12 * std::abs(r[3])) << "r1 = " << r[1];
    const double expected_order = from_phase ? 1.5 : 2.5;
    const auto asymptote = [&](double t) {
      return from_phase ? -r[1] * U / (2.0 * root_pi) * std::pow(t, -1.5)
                        : 3.0 * r[3] * U / (4.0 * root_pi) * std::pow(t, -2.5);
    };
    const auto transient = [&](double t) {
      return solution.velocity(t).x() - solution.periodic_velocity(t).x();
    };
    const double tau = solution.coefficients().response_time();
    for (double t : {100.0 * tau, 200.0 * tau}) {
      const double order = std::log(transient(t) / transient(4.0 * t)) / std::log(4.0);
      EXPECT_NEAR(order, expected_order, 0.01) << "phase " << phase << " t/tau " << t / tau;
      EXPECT_NEAR(transient(t) / asymptote(t), 1.0, 0.02)
          << "phase " << phase << " t/tau " << t / tau;
    }
  }
}

TEST(OscillatingFlow, NeutrallyBuoyantSphereReleasedWithTheFluidFollowsIt) {
  // ρ_p = ρ_f: (3/2) m_f = M, so w = u − v solves a homogeneous equation with w(0) = 0: v ≡ u.
  OscillatingFlowParameters p = glass_bead(3.0);
  p.particle_density = p.fluid_density;
  p.phase = 1.1;
  p.initial_velocity = oscillating_fluid_velocity(p, 0.0);
  for (BassetHistory history : {BassetHistory::included, BassetHistory::neglected}) {
    const OscillatingFlowSolution solution(p, history);
    EXPECT_LE(std::abs(solution.response_factor() - 1.0), 1e-15);
    for (double t : {0.01, 0.5, 7.0, 60.0}) {
      // Rounding in the six partial-fraction terms, ~1e-14 of U (measured 3.5e-14 at t = 60).
      EXPECT_LE((solution.velocity(t) - oscillating_fluid_velocity(p, t)).norm(),
                1e-13 * p.amplitude.norm())
          << t;
    }
  }
}

TEST(OscillatingFlow, ResponseFactorLimits) {
  // Slow oscillation: the particle follows the fluid (H → 1); fast: H → (3/2) m_f/M = 3ρ_f/(2ρ_p +
  // ρ_f). Deviations are O(√(ωτ)) with history (O(ωτ) without), so ωτ = 1e-8 and 1e8 give ~1e-4.
  const double tau = OscillatingFlowSolution(glass_bead(1.0), BassetHistory::included)
                         .coefficients()
                         .response_time();
  const OscillatingFlowSolution slow(glass_bead(1e-8 / tau), BassetHistory::included);
  const OscillatingFlowSolution fast(glass_bead(1e8 / tau), BassetHistory::included);
  EXPECT_NEAR(std::abs(slow.response_factor() - 1.0), 0.0, 1e-3);
  EXPECT_NEAR(std::abs(fast.response_factor() - 3.0 * 1000.0 / (2.0 * 2500.0 + 1000.0)), 0.0, 1e-3);
  // A heavy particle lags and has a smaller amplitude than the fluid at any frequency.
  const OscillatingFlowSolution mid(glass_bead(1.0 / tau), BassetHistory::included);
  EXPECT_LT(std::abs(mid.response_factor()), 1.0);
  EXPECT_LT(std::arg(mid.response_factor()), 0.0);
}

TEST(OscillatingFlow, SatisfiesTheMaxeyRileyEquationInTheTimeDomain) {
  // Released with a slip (v0 ≠ u(0)) and a phase: the g(0)/√t history term and the 1/√t
  // acceleration singularity are exercised. Residual by quadrature: measured 2e-14 of the largest
  // force; 1e-12.
  OscillatingFlowParameters p = glass_bead(8.0);
  p.phase = 0.9;
  p.initial_velocity = Vec3(-0.01, 0.0, 0.0);
  for (BassetHistory history : {BassetHistory::included, BassetHistory::neglected}) {
    testing::WorstError worst(history == BassetHistory::included
                                  ? "worst_relative_residual_with_history"
                                  : "worst_relative_residual_without_history");
    const OscillatingFlowSolution solution(p, history);
    const double omega = p.angular_frequency;
    const auto u = [&](double t) { return oscillating_fluid_velocity(p, t).x(); };
    const auto du = [&](double t) {
      return p.amplitude.x() * omega * std::cos(omega * t + p.phase);
    };
    const auto slip = [&](double t) { return Complex(u(t) - solution.velocity(t).x()); };
    const auto slip_rate = [&](double t) { return Complex(du(t) - solution.acceleration(t).x()); };
    for (double t : {0.003, 0.2, 1.5, 12.0}) {
      const auto terms = testing::mre_residual(
          solution.coefficients(), t, solution.acceleration(t).x(), du(t), slip, slip_rate, 0.0);
      EXPECT_LE(worst(terms.relative()), 1e-12) << "t = " << t;
    }
  }
}

TEST(OscillatingFlow, DoubleRootOfTheForcedDenominator) {
  // For ρ_p = 7ρ_f/4 and ω = k/M, Q(q) vanishes at q = √ω e^{3iπ/4}, a root of q⁴ + ω²: a double
  // root of the denominator. The cluster contour must match the pole-subtracted Talbot inversion.
  OscillatingFlowParameters p = glass_bead(1.0);
  p.particle_density = 1750.0;
  const auto c = OscillatingFlowSolution(p, BassetHistory::included).coefficients();
  p.angular_frequency = c.drag / c.effective_mass;
  const OscillatingFlowSolution solution(p, BassetHistory::included);
  const auto& F = solution.flow_response_transform();
  const LaplaceTransform transform = [&](LongComplex s) { return F(s); };
  const double omega = p.angular_frequency;
  const std::vector<SimplePole> poles{locate_simple_pole(transform, {0.0, omega}, 0.3 * omega),
                                      locate_simple_pole(transform, {0.0, -omega}, 0.3 * omega)};
  for (double t : {0.3 / omega, 3.0 / omega, 30.0 / omega}) {
    const double numerical = talbot_inverse_complex_without_poles(transform, poles, t).real();
    EXPECT_NEAR(solution.flow_response(t), numerical, 1e-11) << omega * t;
  }
}

}  // namespace
}  // namespace riley::reference

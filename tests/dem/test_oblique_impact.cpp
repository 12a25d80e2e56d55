// Oblique impacts of a sphere on a plane wall (Maw, Barber & Fawcett 1976; Thornton, Cummins &
// Cleary 2013 §4; Di Renzo & Di Maio 2004): rebound tangential velocity and spin against
//  - the gross-sliding closed form (large incidence angles): the slider carries μ F_n for the
//    whole contact, so the tangential impulse is μ(1 + e) m v_n: v_t' = v_t − μ(1 + e) v_n and
//    ω' = 5 μ (1 + e) v_n / (2a) (sphere, I = 2/5 m a²);
//  - the no-slip Mindlin solution (small angles, μ → ∞): the contact point oscillates on the
//    spring k_t = 8 G* a(t) during the Hertz impact, m_t ξ'' = −k_t ξ with 1/m_t = 1/m + a²/I
//    = 7/(2m). In the units of restitution_damping.hpp (x = δ/L, s = t/T) this is
//    ξ'' = −(7/2)(3/2) κ √x ξ with κ = 4G*/E* and x'' = −x^{3/2}; the tangential restitution
//    u_end/u_0 depends on κ alone and is computed here by RK4 on a fine graded grid;
//  - the linear law with a linear tangential spring (no slip): u_end = u_0 cos(ω_t t_c),
//    ω_t = √(7 k_t / (2m)), t_c = π √(m/k_n) (closed form).
// Incidence angles 5°–85° (Thornton et al. 2013 sweep 0–90°), e = 1 and e = 0.5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "dem_test_support.hpp"

namespace riley::dem {
namespace {

using testing::ImpactSetup;
using testing::run_impact;

constexpr double kDegree = std::numbers::pi / 180;

// u_end / u_0 of the no-slip Mindlin contact on an elastic Hertz impact (see the top).
double mindlin_no_slip_tangential_restitution(double kappa) {
  double x = 0, v = 1, xi = 0, u = 1;
  auto ax = [](double xx) { return xx > 0 ? -xx * std::sqrt(xx) : 0.0; };
  auto au = [&](double xx, double q) {
    return xx > 0 ? -3.5 * 1.5 * kappa * std::sqrt(xx) * q : 0.0;
  };
  const double h_max = 1e-4;
  while (true) {
    const double h = h_max * std::clamp(x / 0.05, 1e-3, 1.0);
    const double k1x = v, k1v = ax(x), k1q = u, k1u = au(x, xi);
    const double k2x = v + 0.5 * h * k1v, k2v = ax(x + 0.5 * h * k1x), k2q = u + 0.5 * h * k1u,
                 k2u = au(x + 0.5 * h * k1x, xi + 0.5 * h * k1q);
    const double k3x = v + 0.5 * h * k2v, k3v = ax(x + 0.5 * h * k2x), k3q = u + 0.5 * h * k2u,
                 k3u = au(x + 0.5 * h * k2x, xi + 0.5 * h * k2q);
    const double k4x = v + h * k3v, k4v = ax(x + h * k3x), k4q = u + h * k3u,
                 k4u = au(x + h * k3x, xi + h * k3q);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    if (xn < 0 && v < 0) return u;  // the last step's fraction changes u by O(h·√x) ≈ 0
    x = xn;
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    xi += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    u += h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
  }
}

ImpactSetup oblique(double angle, double restitution, double friction) {
  ImpactSetup s;
  const double speed = 3.9;  // Kharaz et al. (2001) alumina sphere at 3.9 m/s
  s.normal_speed = speed * std::cos(angle);
  s.tangential_speed = speed * std::sin(angle);
  s.pair = {restitution, friction, 0.0};
  s.steps_per_contact = 200;
  return s;
}

TEST(ObliqueImpact, GrossSlidingMatchesTheImpulseClosedForm) {
  // Sliding throughout when the contact point's tangential velocity stays positive with margin:
  // Ψ1 = 2 tan θ / (μ (1 + e)) ≥ 10 here (rigid theory: > 7). Tolerance 1 % of the tangential
  // velocity change: the impulse is μ ∫ F_n dt, exact but for the first-order onset error of the
  // normal impulse (≤ 0.5 % at 200 steps, test_normal_impact.cpp) and a short stick at the
  // first touch.
  const double mu = 0.092;
  for (double e : {1.0, 0.5}) {
    for (double degrees : {50.0, 60.0, 70.0, 80.0, 85.0}) {
      const ImpactSetup s = oblique(degrees * kDegree, e, mu);
      const double psi1 = 2 * s.tangential_speed / (mu * (1 + e) * s.normal_speed);
      ASSERT_GE(psi1, 10.0) << degrees;
      const auto r = run_impact(s);
      const double change = mu * (1 + e) * s.normal_speed;
      EXPECT_NEAR(r.velocity_after.x(), s.tangential_speed - change, 0.01 * change)
          << "e = " << e << ", angle " << degrees;
      EXPECT_NEAR(r.spin_after.y(), 2.5 * change / s.radius, 0.01 * 2.5 * change / s.radius)
          << "e = " << e << ", angle " << degrees;
      EXPECT_NEAR(r.restitution, e, 0.01 * e);
    }
  }
}

TEST(ObliqueImpact, NoSlipLimitMatchesTheMindlinSolution) {
  // μ = 10⁴: the slider never slips except at the very last instants (F_n → 0). Tolerance 1 %
  // of u_0 (discretization at 200 steps per contact, trapezoidal history: measured ≤ 0.3 %).
  ImpactSetup base;
  const double kappa = 4 * effective_shear_modulus(base.particle, base.wall) /
                       effective_young_modulus(base.particle, base.wall);
  const double reference = mindlin_no_slip_tangential_restitution(kappa);
  RecordProperty("kappa", std::to_string(kappa));
  RecordProperty("tangential_restitution", std::to_string(reference));
  // The spring's stiffness varies during the impact, so |u_end| ≠ u_0 in general; for
  // κ = 0.83 the contact point ends slower but in the incident direction (no reversal, as
  // ω_t/ω_n ≈ √(7κ/2) = 1.7 suggests from the linear analogue cos(1.7π) = 0.59).
  EXPECT_GT(reference, 0.0);
  EXPECT_LT(reference, 1.0);
  for (double degrees : {5.0, 15.0, 30.0, 45.0, 60.0}) {
    const ImpactSetup s = oblique(degrees * kDegree, 1.0, 1e4);
    const auto r = run_impact(s);
    const double u0 = s.tangential_speed;
    const double u_end = r.velocity_after.x() - s.radius * r.spin_after.y();
    EXPECT_NEAR(u_end, reference * u0, 0.01 * u0) << "angle " << degrees;
    // Spin from the same impulse: J/m = (u0 − u_end)/3.5, ω = 2.5 J/(m a).
    const double impulse = (u0 - reference * u0) / 3.5;
    EXPECT_NEAR(r.spin_after.y(), 2.5 * impulse / s.radius, 0.01 * 2.5 * u0 / s.radius);
  }
}

TEST(ObliqueImpact, LinearSpringNoSlipIsTheClosedForm) {
  // k_t = κ k_n with the default κ = 2/7: ω_t = √(7 κ k_n/(2m)) = ω_n and u_end = u_0 cos π = −u_0.
  // Also κ = 0.5: u_end = u_0 cos(π √(7/4)). Tolerance 1 % of u_0 (first-order onset, 200 steps).
  for (double ratio : {2.0 / 7.0, 0.5}) {
    ImpactSetup s = oblique(30 * kDegree, 1.0, 1e4);
    s.contact.law = ContactLaw::of<LinearSpring>();
    s.contact.normal_stiffness = 2e6;
    s.contact.tangential_stiffness_ratio = ratio;
    const auto r = run_impact(s);
    const double u0 = s.tangential_speed;
    const double u_end = r.velocity_after.x() - s.radius * r.spin_after.y();
    const double expected = u0 * std::cos(std::numbers::pi * std::sqrt(3.5 * ratio));
    EXPECT_NEAR(u_end, expected, 0.01 * u0) << "ratio " << ratio;
  }
}

TEST(ObliqueImpact, DISABLED_RecoilCurvePrinted) {
  // Not a check: Ψ2(Ψ1) (Thornton et al. 2013, Fig. 9 form) for docs/verification/dem.md.
  const double mu = 0.092;
  for (double degrees = 2.5; degrees < 89; degrees += 7.5) {
    const ImpactSetup s = oblique(degrees * kDegree, 1.0, mu);
    const auto r = run_impact(s);
    const double scale = 2 / (mu * 2 * s.normal_speed);
    const double u_end = r.velocity_after.x() - s.radius * r.spin_after.y();
    std::printf("angle %5.1f  psi1 %7.3f  psi2 %7.3f  rolling? spin a/v_n %.4f\n", degrees,
                scale * s.tangential_speed, scale * u_end,
                s.radius * r.spin_after.y() / s.normal_speed);
  }
}

}  // namespace
}  // namespace riley::dem

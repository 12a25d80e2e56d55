// The drag's time scale τ_D = τ_p / (f + Re f′) that limits the explicit drag's time step
// (particles/drag_time_scale.hpp): Stokes drag at any slip, the Schiller–Naumann derivative in
// closed form, and the slip expected from the terminal velocity.
#include <gtest/gtest.h>

#include <cmath>

#include "particles/drag_time_scale.hpp"
#include "particles/forces/terminal_velocity.hpp"

namespace riley::particles {
namespace {

TEST(DragTimeScale, IsTheResponseTimeForStokesDragAtAnySlip) {
  ForceModel forces;
  forces.drag = DragLaw::of<StokesDrag>();
  const FluidProperties water{1000.0, 1e-6};
  const double tau_p = response_time(1e-4, 2000.0, water);
  for (const double slip : {0.0, 0.01, 1.0, 30.0}) {
    EXPECT_NEAR(drag_time_scale(forces, water, 1e-4, 2000.0, slip), tau_p, 1e-12 * tau_p);
  }
  // Without the added mass the drag accelerates m_p alone.
  forces.added_mass = false;
  EXPECT_NEAR(drag_time_scale(forces, water, 1e-4, 2000.0, 1.0), tau_p * 2000.0 / 2500.0,
              1e-12 * tau_p);
}

TEST(DragTimeScale, FollowsTheSchillerNaumannSlopeInClosedForm) {
  // f = 1 + 0.15 Re^0.687: d(f Re)/dRe = 1 + 0.15 · 1.687 Re^0.687.
  ForceModel forces;
  forces.drag = DragLaw::of<SchillerNaumannDrag>();
  const FluidProperties water{1000.0, 1e-6};
  const double a = 1e-4, rho = 2000.0;
  for (const double slip : {0.05, 1.04, 4.0}) {  // Re_d = 10, 208, 800
    const double re = 2 * a * slip / water.kinematic_viscosity;
    const double slope = 1 + 0.15 * 1.687 * std::pow(re, 0.687);
    const double expected = response_time(a, rho, water) / slope;
    EXPECT_NEAR(drag_time_scale(forces, water, a, rho, slip), expected, 1e-7 * expected) << re;
  }
  // The case that diverged at Δt = 1 ms although τ_p = 5.6 ms: released at rest in a flow of
  // |u| = 1.04 m/s, Re_d = 208, τ_D = τ_p / 11.
  EXPECT_LT(drag_time_scale(forces, water, a, rho, 1.04), 1e-3);
  EXPECT_GT(response_time(a, rho, water), 4e-3);
}

TEST(DragTimeScale, FallsWithTheVoidageFunctionOfADenseLaw) {
  // Di Felice (1994) at Re → 0: f = (0.63 √(α_f Re) + 4.8)²/24 · α_f^(1−χ), χ → 3.7, so
  // d(f Re)/dRe → 0.96 α_f^−2.7 and τ_D(α_f) / τ_D(1) = α_f^2.7 (2.3 times shorter at 0.73).
  ForceModel forces;
  forces.drag = DragLaw::of<DenseDragLawEntry<DiFeliceDrag>>();
  const FluidProperties oil{1000.0, 1e-3};
  const double a = 5e-4, rho = 2500.0, slip = 1e-9;  // Re_d = 1e-9
  const double lone = drag_time_scale(forces, oil, a, rho, slip);
  // The slope's difference quotient spans Re_d up to 1e-4, where 0.63 √Re adds 0.26 %.
  EXPECT_NEAR(lone, response_time(a, rho, oil) / 0.96, 4e-3 * lone);
  for (const double alpha : {0.73, 0.5}) {
    const double ratio = drag_time_scale(forces, oil, a, rho, slip, alpha) / lone;
    EXPECT_NEAR(ratio, std::pow(alpha, 2.7), 1e-3 * ratio) << alpha;
  }
  // A dilute law ignores α_f.
  forces.drag = DragLaw::of<StokesDrag>();
  EXPECT_DOUBLE_EQ(drag_time_scale(forces, oil, a, rho, slip, 0.5),
                   drag_time_scale(forces, oil, a, rho, slip));
}

TEST(DragTimeScale, ExpectedSlipIsTheLargerOfReleaseSlipAndSettlingSpeed) {
  ForceModel forces;
  forces.drag = DragLaw::of<SchillerNaumannDrag>();
  forces.gravity = Vec3(0, 0, -9.81);
  const FluidProperties water{1000.0, 1e-6};
  SettlingProblem p{
      DragModel{DragLaw::of<SchillerNaumannDrag>(), {}}, 1e-4, 2000.0, 1000.0, 1e-6, 9.81};
  const double settling = terminal_velocity(p);
  EXPECT_NEAR(expected_slip_speed(forces, water, 1e-4, 2000.0, 0.0), settling, 1e-12);
  EXPECT_DOUBLE_EQ(expected_slip_speed(forces, water, 1e-4, 2000.0, 2.0), 2.0);
  // Without buoyancy the weight is m_p g: the settling of a particle ρ_f denser.
  forces.buoyancy = false;
  p.particle_density = 3000.0;
  EXPECT_NEAR(expected_slip_speed(forces, water, 1e-4, 2000.0, 0.0), terminal_velocity(p), 1e-12);
  forces.gravity = Vec3::Zero();
  EXPECT_EQ(expected_slip_speed(forces, water, 1e-4, 2000.0, 0.0), 0.0);
}

}  // namespace
}  // namespace riley::particles

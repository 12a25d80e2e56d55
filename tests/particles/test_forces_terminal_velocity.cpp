// The terminal velocity solver (force balance |m_p − m_f| g = 6π μ a f(Re_d) v_T, Brent's method)
// against Stokes's law, against an independent 30-digit solution (mpmath findroot) for the
// thesis's Table 3.1 particle, and against balances constructed to hold at a chosen Re_d.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "particles/forces/drag_laws.hpp"
#include "particles/forces/terminal_velocity.hpp"

namespace riley::particles {
namespace {

// Thesis Table 3.1: a = 3.9685e-4 m, ρ_p = 1500, ρ_f = 1000 kg/m³, ν = 1e-6 m²/s, g = 9.81 m/s².
SettlingProblem table_3_1(DragLaw law) {
  return SettlingProblem{DragModel{law, {}}, 3.9685e-4, 1500.0, 1000.0, 1e-6, 9.81};
}

TEST(TerminalVelocity, StokesLaw) {
  // v_T = 2 (ρ_p − ρ_f) g a² / (9 μ) = 2·1500·9.81·1e-10 / 9e-3 = 3.27e-4 m/s.
  const SettlingProblem p{DragModel{}, 1e-5, 2500.0, 1000.0, 1e-6, 9.81};
  EXPECT_NEAR(stokes_terminal_velocity(p), 3.27e-4, 1e-18);
  EXPECT_NEAR(terminal_velocity(p), 3.27e-4, 3.27e-4 * 1e-13);
}

TEST(TerminalVelocity, ThesisTable31IsTheStokesValue) {
  // Stokes: 2·500·9.81·(3.9685e-4)² / (9·1e-3) = 0.171664 m/s: the thesis's W_ter = 0.172 m/s
  // (3 digits) is Stokes's law. But Re_d = 2 a W / ν = 136.2 there, far outside Stokes drag.
  const double stokes = terminal_velocity(table_3_1(DragLaw::of<StokesDrag>()));
  EXPECT_NEAR(stokes, 0.171664015525, 1e-11);
  EXPECT_NEAR(stokes, 0.172, 0.0005);
  EXPECT_NEAR(2 * 3.9685e-4 * stokes / 1e-6, 136.2497291, 1e-6);
  // A finite-Re law settles the same particle three times slower (independent 30-digit solution
  // of the same balance with mpmath.findroot): SN 0.0564077998 m/s (Re_d 44.8),
  // HL 0.0555721384 m/s (Re_d 44.1).
  EXPECT_NEAR(terminal_velocity(table_3_1(DragLaw::of<SchillerNaumannDrag>())), 0.0564077998174836,
              0.0564 * 1e-12);
  EXPECT_NEAR(terminal_velocity(table_3_1(DragLaw::of<HaiderLevenspielDrag>())), 0.0555721384071282,
              0.0556 * 1e-12);
}

TEST(TerminalVelocity, RecoversAConstructedBalanceForEveryLaw) {
  // Choose Re_d, so v = Re_d ν / (2a); the balance holds for ρ_p = ρ_f + 9 μ f(Re_d) v / (2 a² g).
  // The solver, which knows only ρ_p, must return v.
  const double a = 1e-3, rho_f = 1000.0, nu = 1e-6, g = 9.81, mu = rho_f * nu;
  const ParticleShape shapes[] = {{1.0, 1.0}, {0.7, 1.1}};
  for (std::size_t i = 0; i < DragLaws::size; ++i) {
    for (const ParticleShape& shape : shapes) {
      const DragModel model{DragLaw::at_index(i), shape};
      for (const double re_d : {0.05, 3.0, 50.0, 600.0}) {
        const double v = re_d * nu / (2 * a);
        const double rho_p = rho_f + 9 * mu * drag_correction(model, re_d) * v / (2 * a * a * g);
        const double found = terminal_velocity(SettlingProblem{model, a, rho_p, rho_f, nu, g});
        // ρ_p is stored to ε ρ_p, so Δρ = ρ_p − ρ_f (∝ f v, which grows at most like v²) carries
        // a relative error ε ρ_p / Δρ that shows in v up to that size (1e-11 at Re_d = 0.05,
        // where Δρ = 0.0115 kg/m³); plus the solver's 1e-14.
        const double representation =
            std::numeric_limits<double>::epsilon() * rho_p / (rho_p - rho_f);
        EXPECT_NEAR(found, v, v * (1e-13 + 2 * representation))
            << model.law.name() << " Re_d = " << re_d;
      }
    }
  }
}

TEST(TerminalVelocity, SmallParticlesTendToStokes) {
  // a = 1e-6 m, ρ_p = 2000: v_Stokes = 2.18e-6 m/s, Re_d = 4.4e-6; the Schiller–Naumann
  // correction 0.15 Re_d^0.687 = 3.1e-5 is the whole departure from Stokes's law.
  const SettlingProblem stokes{DragModel{}, 1e-6, 2000.0, 1000.0, 1e-6, 9.81};
  SettlingProblem sn = stokes;
  sn.drag.law = DragLaw::of<SchillerNaumannDrag>();
  const double vs = terminal_velocity(stokes);
  const double re = 2 * 1e-6 * vs / 1e-6;
  const double correction = 0.15 * std::pow(re, 0.687);
  EXPECT_NEAR(terminal_velocity(sn) / vs, 1.0 / (1.0 + correction), correction * 1e-3);
  EXPECT_GT(1.0 - terminal_velocity(sn) / vs, 0.9 * correction);
}

TEST(TerminalVelocity, LightParticlesRiseNeutralOnesStay) {
  const SettlingProblem light{
      DragModel{DragLaw::of<SchillerNaumannDrag>(), {}}, 5e-4, 800.0, 1000.0, 1e-6, 9.81};
  EXPECT_LT(terminal_velocity(light), 0.0);
  SettlingProblem heavy = light;
  heavy.particle_density = 1200.0;  // same |ρ_p − ρ_f|: the same speed, the other way
  EXPECT_NEAR(terminal_velocity(light), -terminal_velocity(heavy), 1e-15);
  SettlingProblem neutral = light;
  neutral.particle_density = 1000.0;
  EXPECT_EQ(terminal_velocity(neutral), 0.0);
}

}  // namespace
}  // namespace riley::particles

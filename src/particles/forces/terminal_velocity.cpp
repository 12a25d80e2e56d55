#include "particles/forces/terminal_velocity.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "core/error.hpp"
#include "particles/forces/drag_force.hpp"
#include "particles/forces/fluid_acceleration_forces.hpp"

namespace riley::particles {
namespace {

// Brent (1973) root of `f` on [a, b] with f(a) f(b) ≤ 0: inverse quadratic interpolation or
// secant steps, falling back to bisection whenever they would not shrink the bracket fast enough.
template <class Function>
double brent_root(Function f, double a, double b, double fa, double fb, double relative_tolerance) {
  if (fa == 0) return a;
  if (fb == 0) return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if ((fb > 0 && fc > 0) || (fb < 0 && fc < 0)) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tolerance = 2.0 * 1e-16 * std::abs(b) + 0.5 * relative_tolerance * std::abs(b);
    const double half_interval = 0.5 * (c - b);
    if (std::abs(half_interval) <= tolerance || fb == 0) return b;
    if (std::abs(e) >= tolerance && std::abs(fa) > std::abs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) {  // secant
        p = 2.0 * half_interval * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * half_interval * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0)
        q = -q;
      else
        p = -p;
      if (2.0 * p < std::min(3.0 * half_interval * q - std::abs(tolerance * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = half_interval;
        e = d;
      }
    } else {
      d = half_interval;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tolerance ? d : (half_interval > 0 ? tolerance : -tolerance);
    fb = f(b);
  }
  throw core::SolverError("terminal_velocity: Brent's method did not converge");
}

}  // namespace

double stokes_terminal_velocity(const SettlingProblem& p) {
  const double mu = p.fluid_density * p.kinematic_viscosity;
  return 2.0 * (p.particle_density - p.fluid_density) * p.gravity * p.particle_radius *
         p.particle_radius / (9.0 * mu);
}

double terminal_velocity(const SettlingProblem& p) {
  const double a = p.particle_radius;
  const double mu = p.fluid_density * p.kinematic_viscosity;
  // |m_p − m_f| g from the density difference (no cancellation between two masses).
  const double net_weight =
      sphere_mass(a, std::abs(p.particle_density - p.fluid_density)) * p.gravity;
  if (net_weight == 0) return 0.0;
  // Drag minus net weight at speed v: negative at v = 0, increasing for every law here.
  auto imbalance = [&](double v) {
    const double re_d = diameter_reynolds_number(a, v, p.kinematic_viscosity);
    return drag_rate(p.drag, mu, a, re_d) * v - net_weight;
  };
  // Stokes's speed brackets the root when f ≥ 1; widen otherwise.
  double high = std::abs(stokes_terminal_velocity(p));
  double f_high = imbalance(high);
  for (int widening = 0; f_high < 0; ++widening) {
    if (widening == 100) throw core::SolverError("terminal_velocity: no root bracketed");
    high *= 2.0;
    f_high = imbalance(high);
  }
  const double speed = brent_root(imbalance, 0.0, high, -net_weight, f_high, 1e-14);
  return p.particle_density > p.fluid_density ? speed : -speed;
}

}  // namespace riley::particles

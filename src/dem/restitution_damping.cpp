#include "dem/restitution_damping.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace riley::dem {

namespace {

struct ImpactEnd {
  double exit_velocity;  // −x'(s_end) = e
  double duration;       // s_end
};

// Acceleration of the dimensionless impact (clamped: never attractive).
double acceleration(NormalLaw law, double x, double v, double damping) {
  if (x < 0) return 0.0;  // in contact from x = 0 on (the linear dashpot acts at once)
  double elastic, stiffness;
  if (law == NormalLaw::hertz) {
    const double root = std::sqrt(x);
    elastic = x * root;      // x^{3/2}
    stiffness = 1.5 * root;  // d/dx x^{3/2}
  } else {
    elastic = x;
    stiffness = 1.0;
  }
  const double force = elastic + damping * std::sqrt(stiffness) * v;
  return force > 0 ? -force : 0.0;
}

ImpactEnd integrate_impact(NormalLaw law, double damping, double h_max) {
  constexpr double max_time = 1e4;  // far beyond any e ≥ 1e-3
  double x = 0, v = 1, s = 0;
  auto f = [&](double xx, double vv) { return acceleration(law, xx, vv, damping); };
  while (s < max_time) {
    // Graded steps near the ends of the contact, where x^{1/4} (Hertz damping) is not smooth:
    // h ∝ x below x = 0.05 (at least 1e-4 h), which keeps RK4's error there far below 1e-9.
    const double h = h_max * std::clamp(x / 0.05, 1e-4, 1.0);
    const double k1x = v, k1v = f(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = f(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = f(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = f(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn <= 0 && s > 0) {
      // Exit inside this step: root of the cubic Hermite interpolant of x (Newton from the
      // linear estimate), velocity from the interpolant's derivative.
      double theta = x / (x - xn);
      for (int it = 0; it < 30; ++it) {
        const double t = theta, t2 = t * t, t3 = t2 * t;
        const double p = (2 * t3 - 3 * t2 + 1) * x + (t3 - 2 * t2 + t) * h * v +
                         (-2 * t3 + 3 * t2) * xn + (t3 - t2) * h * vn;
        const double dp = (6 * t2 - 6 * t) * x + (3 * t2 - 4 * t + 1) * h * v +
                          (-6 * t2 + 6 * t) * xn + (3 * t2 - 2 * t) * h * vn;
        const double step = p / dp;
        theta -= step;
        if (std::abs(step) < 1e-15) break;
      }
      const double t = theta, t2 = t * t;
      const double dp = (6 * t2 - 6 * t) * x + (3 * t2 - 4 * t + 1) * h * v +
                        (-6 * t2 + 6 * t) * xn + (3 * t2 - 2 * t) * h * vn;
      return {-dp / h, s + theta * h};
    }
    x = xn;
    v = vn;
    s += h;
  }
  throw std::runtime_error("restitution_of_damping: the impact did not end");
}

}  // namespace

double restitution_of_damping(NormalLaw law, double damping, double step) {
  if (!(damping >= 0)) throw std::invalid_argument("restitution_of_damping: damping must be >= 0");
  return integrate_impact(law, damping, step).exit_velocity;
}

double dimensionless_contact_duration(NormalLaw law, double damping, double step) {
  return integrate_impact(law, damping, step).duration;
}

double damping_for_restitution(NormalLaw law, double restitution) {
  if (!(restitution > 0 && restitution <= 1)) {
    throw std::invalid_argument("damping_for_restitution: restitution must be in (0, 1]");
  }
  if (restitution == 1) return 0.0;
  // Few distinct values occur in a run (one per material pair): remember them.
  static std::mutex mutex;
  static std::map<std::pair<int, double>, double> known;
  const std::pair<int, double> key{static_cast<int>(law), restitution};
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = known.find(key); it != known.end()) return it->second;
  }
  // Bracket, then the Illinois variant of regula falsi on e(γ) − e (superlinear, safe).
  auto f = [&](double g) { return restitution_of_damping(law, g) - restitution; };
  double lo = 0, hi = 1, f_lo = 1 - restitution, f_hi = f(hi);
  while (f_hi > 0) {
    lo = hi;
    f_lo = f_hi;
    hi *= 2;
    if (hi > 1e6) throw std::invalid_argument("damping_for_restitution: restitution too small");
    f_hi = f(hi);
  }
  double g = hi;
  int side = 0;
  for (int it = 0; it < 100; ++it) {
    g = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    const double fg = f(g);
    if (std::abs(fg) < 1e-13 || hi - lo < 1e-14 * hi) break;
    if (fg > 0) {
      lo = g;
      f_lo = fg;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = g;
      f_hi = fg;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  const std::lock_guard<std::mutex> lock(mutex);
  known[key] = g;
  return g;
}

}  // namespace riley::dem

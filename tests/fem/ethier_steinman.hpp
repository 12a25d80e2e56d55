#pragma once
// The Ethier–Steinman (1994) exact solution of the 3D Navier–Stokes equations, in the standard
// form of the reading notes (the printed thesis Eq. (4.96) is damaged): a = π/4, d = π/2,
//   u₁ = −a [e^{a x} sin(a y + d z) + e^{a z} cos(a x + d y)] e^{−ν d² t}   (cyclic for u₂, u₃)
//   p  = −(a²/2) [e^{2ax} + e^{2ay} + e^{2az} + 2 sin(ax + dy) cos(az + dx) e^{a(y+z)}
//        + 2 sin(ay + dz) cos(ax + dy) e^{a(z+x)} + 2 sin(az + dx) cos(ay + dz) e^{a(x+y)}]
//        e^{−2ν d² t}      (ρ = 1),
// divergence-free and a solution for any ν, with f = 0.
// Its spatial part U(x) (the velocity at t = 0) is a Beltrami field with ΔU = −d²U and
// U·∇U = −∇P (P the pressure at t = 0), so for any time factor g(t)
//   u = U(x) g(t),  p = P(x) g(t)²,  f = U(x) (g'(t) + ν d² g(t))
// solves the forced equations: `time_factor` / `time_derivative` give g and g' (expressions in
// t); empty means the free decay g = e^{−ν d² t}, f = 0.
#include <fmt/format.h>

#include <array>
#include <string>

#include "fem/fluid_settings.hpp"

namespace riley::fem::testing {

struct EthierSteinman {
  double nu;
  std::string time_factor;      // g(t), or empty for the free decay
  std::string time_derivative;  // g'(t)

  std::string decay(int power) const {
    if (!time_factor.empty()) return fmt::format("({})^{}", time_factor, power);
    return fmt::format("exp(-{}*{:.17g}*(pi/2)^2*t)", power, nu);
  }
  // f = U (g' + ν d² g); zero for the free decay.
  VectorExpression body_force() const {
    if (time_factor.empty()) return constant_vector(0, 0, 0);
    EthierSteinman spatial{nu, "1", "0"};
    const auto U = spatial.velocity_text();
    const std::string factor =
        fmt::format("(({}) + {:.17g}*(pi/2)^2*({}))", time_derivative, nu, time_factor);
    return {Expression::parse(U[0] + "*" + factor), Expression::parse(U[1] + "*" + factor),
            Expression::parse(U[2] + "*" + factor)};
  }
  std::array<std::string, 3> velocity_text(double factor = 1.0) const {
    const std::string a = "(pi/4)", d = "(pi/2)";
    auto component = [&](const std::string& x, const std::string& y, const std::string& z) {
      return fmt::format(
          "{:.17g}*(-{a})*(exp({a}*{x})*sin({a}*{y} + {d}*{z}) + "
          "exp({a}*{z})*cos({a}*{x} + {d}*{y}))*{decay}",
          factor, fmt::arg("a", a), fmt::arg("d", d), fmt::arg("x", x), fmt::arg("y", y),
          fmt::arg("z", z), fmt::arg("decay", decay(1)));
    };
    return {component("x", "y", "z"), component("y", "z", "x"), component("z", "x", "y")};
  }
  VectorExpression velocity() const {
    const auto text = velocity_text();
    return {Expression::parse(text[0]), Expression::parse(text[1]), Expression::parse(text[2])};
  }
  // ∂u/∂t = U g'(t) (free decay: −ν d² u).
  VectorExpression acceleration() const {
    if (time_factor.empty()) {
      const auto text = velocity_text(-nu * 3.14159265358979323846 * 3.14159265358979323846 / 4.0);
      return {Expression::parse(text[0]), Expression::parse(text[1]), Expression::parse(text[2])};
    }
    const auto U = EthierSteinman{nu, "1", "0"}.velocity_text();
    return {Expression::parse(U[0] + "*(" + time_derivative + ")"),
            Expression::parse(U[1] + "*(" + time_derivative + ")"),
            Expression::parse(U[2] + "*(" + time_derivative + ")")};
  }
  Expression pressure() const {
    const std::string a = "(pi/4)", d = "(pi/2)";
    return Expression::parse(
        fmt::format("-({a}^2/2)*(exp(2*{a}*x) + exp(2*{a}*y) + exp(2*{a}*z)"
                    " + 2*sin({a}*x + {d}*y)*cos({a}*z + {d}*x)*exp({a}*(y + z))"
                    " + 2*sin({a}*y + {d}*z)*cos({a}*x + {d}*y)*exp({a}*(z + x))"
                    " + 2*sin({a}*z + {d}*x)*cos({a}*y + {d}*z)*exp({a}*(x + y)))*{decay}",
                    fmt::arg("a", a), fmt::arg("d", d), fmt::arg("decay", decay(2))));
  }
};

}  // namespace riley::fem::testing

#pragma once
// A 3D manufactured solution of the volume-averaged (fluid-fraction) Navier–Stokes equations of
// the fluid solver, thesis Eqs. (4.131)–(4.132) (FluidSettings::volume_averaged), on the unit
// cube (ρ = 1 unless a test scales the pressure):
//   ∂u/∂t + u·∇u + ∇p − 2ν∇·(∇ˢu) + (2/3)ν∇(∇·u) = f                                (4.131)
//   α_f ∇·u + u·∇α_f = −∂α_f/∂t,   i.e.  ∂α_f/∂t + ∇·(α_f u) = 0                   (4.132)
// The 3D counterpart of volume_averaged_flow.hpp.
//
// Construction. A travelling fluid-fraction wave along k = (2, 3, 1),
//   α_f = 0.8 + 0.2 sin φ,   φ = 2x + 3y + z − ωt        (α_f ∈ [0.6, 1]),
// and a flux w = α_f u with ∇·w = −∂α_f/∂t = 0.2 ω cos φ:
//   w = W + (0.2 ω / 2) sin φ e_x,
//   W = (sin πx cos πy cos πz,  cos πx sin πy cos πz,  −2 cos πx cos πy sin πz),  ∇·W = 0,
// so that u = w/α_f satisfies (4.132) exactly and is not solenoidal where α_f varies. The
// pressure is p = cos πx sin πy sin πz; ω = 0 gives a steady solution, and `frozen` the steady
// equations at t = 0 with the wave's rate kept (see there). The body force follows
// from (4.131) with 2∇·(∇ˢu) = Δu + ∇(∇·u):
//   f = ∂u/∂t + u·∇u + ∇p − νΔu − (ν/3)∇(∇·u),
// every derivative composed by the jet rules below (Leibniz, chain) from the hand-differentiated
// elementary fields sin πx_i, cos πx_i and sin φ. test_volume_averaged_3d.cpp checks f and
// (4.132) against finite differences of the evaluated expressions.
#include <fmt/format.h>

#include <array>
#include <string>

#include "fem/fluid_settings.hpp"

namespace riley::fem::testing {

// A field with its first and second space derivatives and its time derivative, each as the text
// of an expression (fem/expression.hpp). "0" marks an identically zero entry, which the rules
// drop, so that the compound expressions stay short.
struct Jet3 {
  std::string v = "0";
  std::array<std::string, 3> d{"0", "0", "0"};  // ∂/∂x_i
  std::array<std::array<std::string, 3>, 3> dd{{{"0", "0", "0"}, {"0", "0", "0"}, {"0", "0", "0"}}};
  std::string t = "0";  // ∂/∂t
};

namespace jet3_text {

inline bool zero(const std::string& a) {
  return a == "0";
}
inline std::string sum(const std::string& a, const std::string& b) {
  if (zero(a)) return b;
  if (zero(b)) return a;
  return "(" + a + " + " + b + ")";
}
inline std::string product(const std::string& a, const std::string& b) {
  if (zero(a) || zero(b)) return "0";
  return "(" + a + ")*(" + b + ")";
}
inline std::string scaled(double k, const std::string& a) {
  if (k == 0.0 || zero(a)) return "0";
  return fmt::format("({:.17g}*{})", k, a);
}

}  // namespace jet3_text

inline Jet3 operator+(const Jet3& a, const Jet3& b) {
  using jet3_text::sum;
  Jet3 r;
  r.v = sum(a.v, b.v);
  r.t = sum(a.t, b.t);
  for (int i = 0; i < 3; ++i) {
    r.d[i] = sum(a.d[i], b.d[i]);
    for (int j = 0; j < 3; ++j) r.dd[i][j] = sum(a.dd[i][j], b.dd[i][j]);
  }
  return r;
}

inline Jet3 operator*(double k, const Jet3& a) {
  using jet3_text::scaled;
  Jet3 r;
  r.v = scaled(k, a.v);
  r.t = scaled(k, a.t);
  for (int i = 0; i < 3; ++i) {
    r.d[i] = scaled(k, a.d[i]);
    for (int j = 0; j < 3; ++j) r.dd[i][j] = scaled(k, a.dd[i][j]);
  }
  return r;
}

// (ab)' = a'b + ab',  (ab)_ij = a_ij b + a_i b_j + a_j b_i + a b_ij.
inline Jet3 operator*(const Jet3& a, const Jet3& b) {
  using jet3_text::product;
  using jet3_text::sum;
  Jet3 r;
  r.v = product(a.v, b.v);
  r.t = sum(product(a.t, b.v), product(a.v, b.t));
  for (int i = 0; i < 3; ++i) {
    r.d[i] = sum(product(a.d[i], b.v), product(a.v, b.d[i]));
    for (int j = 0; j < 3; ++j) {
      r.dd[i][j] = sum(sum(product(a.dd[i][j], b.v), product(a.d[i], b.d[j])),
                       sum(product(a.d[j], b.d[i]), product(a.v, b.dd[i][j])));
    }
  }
  return r;
}

// 1/a: (1/a)' = −a'/a²,  (1/a)_ij = −a_ij/a² + 2 a_i a_j/a³.
inline Jet3 reciprocal(const Jet3& a) {
  using jet3_text::product;
  using jet3_text::scaled;
  using jet3_text::sum;
  const std::string inverse = "(1/(" + a.v + "))";
  const std::string inverse2 = inverse + "^2", inverse3 = inverse + "^3";
  Jet3 r;
  r.v = inverse;
  r.t = scaled(-1.0, product(a.t, inverse2));
  for (int i = 0; i < 3; ++i) {
    r.d[i] = scaled(-1.0, product(a.d[i], inverse2));
    for (int j = 0; j < 3; ++j) {
      r.dd[i][j] = sum(scaled(-1.0, product(a.dd[i][j], inverse2)),
                       scaled(2.0, product(product(a.d[i], a.d[j]), inverse3)));
    }
  }
  return r;
}

inline Jet3 constant_jet(double c) {
  Jet3 r;
  r.v = fmt::format("{:.17g}", c);
  return r;
}

// sin(π x_i) or cos(π x_i), x_i = x, y or z.
inline Jet3 sin_pi(int i) {
  static constexpr const char* names[3] = {"x", "y", "z"};
  Jet3 r;
  r.v = fmt::format("sin(pi*{})", names[i]);
  r.d[i] = fmt::format("(pi*cos(pi*{}))", names[i]);
  r.dd[i][i] = fmt::format("(-pi^2*sin(pi*{}))", names[i]);
  return r;
}
inline Jet3 cos_pi(int i) {
  static constexpr const char* names[3] = {"x", "y", "z"};
  Jet3 r;
  r.v = fmt::format("cos(pi*{})", names[i]);
  r.d[i] = fmt::format("(-pi*sin(pi*{}))", names[i]);
  r.dd[i][i] = fmt::format("(-pi^2*cos(pi*{}))", names[i]);
  return r;
}

// sin φ of the plane wave φ = k·x − ωt: ∂_i = k_i cos φ, ∂_ij = −k_i k_j sin φ, ∂_t = −ω cos φ.
inline Jet3 sin_wave(const std::array<double, 3>& k, double omega) {
  const std::string phase =
      fmt::format("({:.17g}*x + {:.17g}*y + {:.17g}*z - {:.17g}*t)", k[0], k[1], k[2], omega);
  const std::string sin_phase = "sin" + phase, cos_phase = "cos" + phase;
  Jet3 r;
  r.v = sin_phase;
  r.t = jet3_text::scaled(-omega, cos_phase);
  for (int i = 0; i < 3; ++i) {
    r.d[i] = jet3_text::scaled(k[i], cos_phase);
    for (int j = 0; j < 3; ++j) r.dd[i][j] = jet3_text::scaled(-k[i] * k[j], sin_phase);
  }
  return r;
}

struct VolumeAveragedFlow3D {
  double nu;
  double omega = 0.0;      // ω (1/s) of the travelling wave; 0: steady
  double mean = 0.8;       // α_f = mean + amplitude sin φ
  double amplitude = 0.2;  // 0: a constant α_f = mean and a solenoidal u = W/mean
  std::array<double, 3> wave{2.0, 3.0, 1.0};  // k
  // The whole pressure gradient (FluidSettings::whole_pressure_gradient, set II): (1/α_f) ∇p
  // in (4.131) instead of ∇p, and in f.
  bool whole_pressure_gradient = false;
  // The steady equations at t = 0 (f without ∂u/∂t), the wave frozen there: α_f(x, 0) with its
  // rate ∂α_f/∂t(x, 0) ≠ 0 as the source of (4.132), u(x, 0), p(x) — a steady problem that
  // keeps the rate term.
  bool frozen = false;

  Jet3 fraction() const { return constant_jet(mean) + amplitude * sin_wave(wave, omega); }

  Jet3 flux(int i) const {  // w_i = (α_f u)_i
    if (i == 0) {
      // ∂x(c sin φ) = c k_x cos φ = −∂α_f/∂t = amplitude ω cos φ.
      const double c = amplitude * omega / wave[0];
      return sin_pi(0) * cos_pi(1) * cos_pi(2) + c * sin_wave(wave, omega);
    }
    if (i == 1) return cos_pi(0) * sin_pi(1) * cos_pi(2);
    return -2.0 * (cos_pi(0) * cos_pi(1) * sin_pi(2));
  }

  Jet3 velocity_jet(int i) const { return flux(i) * reciprocal(fraction()); }
  Jet3 pressure_jet() const { return cos_pi(0) * sin_pi(1) * sin_pi(2); }

  VectorExpression velocity() const {
    return {Expression::parse(velocity_jet(0).v), Expression::parse(velocity_jet(1).v),
            Expression::parse(velocity_jet(2).v)};
  }
  VectorExpression acceleration() const {
    return {Expression::parse(velocity_jet(0).t), Expression::parse(velocity_jet(1).t),
            Expression::parse(velocity_jet(2).t)};
  }
  Expression pressure() const { return Expression::parse(pressure_jet().v); }
  Expression fraction_value() const { return Expression::parse(fraction().v); }
  Expression fraction_rate() const { return Expression::parse(fraction().t); }

  // f_i = ∂u_i/∂t + u_j ∂_j u_i + ∂_i p − ν ∂_jj u_i − (ν/3) ∂_i ∂_j u_j as text (without
  // ∂u_i/∂t when frozen).
  std::array<std::string, 3> body_force_text() const {
    using jet3_text::product;
    using jet3_text::scaled;
    using jet3_text::sum;
    const Jet3 u[3] = {velocity_jet(0), velocity_jet(1), velocity_jet(2)};
    const Jet3 p = pressure_jet();
    std::array<std::string, 3> f;
    for (int i = 0; i < 3; ++i) {
      const std::string pressure =
          whole_pressure_gradient ? product(p.d[i], reciprocal(fraction()).v) : p.d[i];
      std::string text = sum(frozen ? "0" : u[i].t, pressure);
      for (int j = 0; j < 3; ++j) {
        text = sum(text, product(u[j].v, u[i].d[j]));
        text = sum(text, scaled(-nu, u[i].dd[j][j]));
        text = sum(text, scaled(-nu / 3.0, u[j].dd[j][i]));
      }
      f[i] = text;
    }
    return f;
  }
  VectorExpression body_force() const {
    const auto f = body_force_text();
    return {Expression::parse(f[0]), Expression::parse(f[1]), Expression::parse(f[2])};
  }
};

}  // namespace riley::fem::testing

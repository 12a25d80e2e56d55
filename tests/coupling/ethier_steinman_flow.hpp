#pragma once
// The Ethier & Steinman (1994) exact Navier–Stokes solution as an analytic flows::FlowField, for
// the verification of tracking in mesh fields (NOTES.md: the standard form; thesis Eq. 4.96 is
// damaged). With E(t) = exp(−ν d² t):
//   u1 = −a [e^{a x} sin(a y + d z) + e^{a z} cos(a x + d y)] E,  u2, u3 by cyclic permutation
//   (x, y, z) → (y, z, x) → (z, x, y).
// Each term e^{a x} sin(a y + d z) has Laplacian (a² − a² − d²)(…), so Δu = −d² u, and
// ∂u/∂t = −ν d² u, Du/Dt = ∂u/∂t + (∇u) u, D(Δu)/Dt = −d² Du/Dt.
#include <cmath>
#include <numbers>

#include "flows/flow_field.hpp"

namespace riley::coupling::testing {

class EthierSteinmanFlow final : public flows::FlowField {
 public:
  // ν = 0 gives the steady (Euler) field.
  explicit EthierSteinmanFlow(double viscosity, double a = std::numbers::pi / 4,
                              double d = std::numbers::pi / 2)
      : nu_(viscosity), a_(a), d_(d) {}

  std::string name() const override { return "ethier_steinman"; }
  flows::FlowScales scales() const override { return {1.0, 1.0, 1.0}; }

  flows::FlowSample sample(const Vec3& x, double t) const override {
    const double decay = std::exp(-nu_ * d_ * d_ * t);
    flows::FlowSample s;
    // Component i is component 0 at the cyclically permuted point; so is its gradient row.
    for (int i = 0; i < 3; ++i) {
      const double p0 = x[i], p1 = x[(i + 1) % 3], p2 = x[(i + 2) % 3];
      const Vec3 row = first_component_gradient(p0, p1, p2) * decay;
      s.velocity(i) = first_component(p0, p1, p2) * decay;
      // d/dp0, d/dp1, d/dp2 are d/dx_i, d/dx_{i+1}, d/dx_{i+2}.
      s.gradient(i, i) = row[0];
      s.gradient(i, (i + 1) % 3) = row[1];
      s.gradient(i, (i + 2) % 3) = row[2];
    }
    s.time_derivative = -nu_ * d_ * d_ * s.velocity;
    s.material_derivative = s.time_derivative + s.gradient * s.velocity;
    s.laplacian = -d_ * d_ * s.velocity;
    s.laplacian_material_derivative = -d_ * d_ * s.material_derivative;
    return s;
  }

 private:
  double first_component(double x, double y, double z) const {
    return -a_ * (std::exp(a_ * x) * std::sin(a_ * y + d_ * z) +
                  std::exp(a_ * z) * std::cos(a_ * x + d_ * y));
  }
  Vec3 first_component_gradient(double x, double y, double z) const {
    const double ex = std::exp(a_ * x), ez = std::exp(a_ * z);
    const double s1 = std::sin(a_ * y + d_ * z), c1 = std::cos(a_ * y + d_ * z);
    const double s2 = std::sin(a_ * x + d_ * y), c2 = std::cos(a_ * x + d_ * y);
    return -a_ * Vec3(a_ * ex * s1 - a_ * ez * s2,   // ∂/∂x
                      a_ * ex * c1 - d_ * ez * s2,   // ∂/∂y
                      d_ * ex * c1 + a_ * ez * c2);  // ∂/∂z
  }

  double nu_, a_, d_;
};

}  // namespace riley::coupling::testing

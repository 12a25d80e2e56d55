#pragma once
// Solid-body (rigid) rotation with angular velocity Ω about the axis through c:
//
//   u = Ω × (x − c),  G = [Ω]×  (G(i, j) = ε_ikj Ω_k, antisymmetric), ∇×u = 2Ω,
//   ∂u/∂t = 0,  Du/Dt = Ω × (Ω × (x − c)) (centripetal),  Δu = 0.
//
// A steady Navier–Stokes solution with p/ρ = |Ω × (x − c)|²/2. The flow of the Candelier,
// Angilella & Souhar (2004) closed-form spiral (thesis §3.6, second benchmark).
#include <vector>

#include "core/case_keys.hpp"
#include "core/case_reader.hpp"
#include "flows/flow_field.hpp"
#include "flows/flow_info.hpp"

namespace riley::flows {

class SolidBodyRotation;

struct SolidBodyRotationParameters {
  static constexpr FlowInfo info{
      "solid_body_rotation",
      "u = Ω × (x − c), a fluid turning as a rigid body (Candelier et al. 2004)"};
  using Flow = SolidBodyRotation;

  Vec3 angular_velocity = Vec3(0, 0, 1);  // Ω (rad/s)
  Vec3 axis_point = Vec3::Zero();         // c (m), any point on the rotation axis
  // L (m): the distance from the axis at which the scales are taken; U = |Ω| L, T = 1/|Ω|.
  double length_scale = 1.0;
  static std::vector<core::KeySpec> keys();  // its [fluid.flow] keys
  static SolidBodyRotationParameters read(core::CaseReader& c, const FlowContext& context);
};

class SolidBodyRotation final : public FlowField {
 public:
  explicit SolidBodyRotation(const SolidBodyRotationParameters& parameters);
  std::string name() const override { return "solid_body_rotation"; }
  FlowSample sample(const Vec3& x, double t) const override;
  void sample_block(std::size_t count, const double* x, const double* y, const double* z, double t,
                    const FlowNeeds& needs, FlowBlock& out) const override;
  FlowScales scales() const override;
  double kinematic_pressure(const Vec3& x, double t) const;  // p/ρ = |Ω × (x − c)|²/2
  const SolidBodyRotationParameters& parameters() const { return parameters_; }

 private:
  SolidBodyRotationParameters parameters_;
};

}  // namespace riley::flows

#pragma once
// A spatially uniform flow oscillating along a fixed direction e (unit vector):
//
//   u = e (U0 + U1 sin(ω t + φ)),  ∂u/∂t = Du/Dt = e U1 ω cos(ω t + φ),  G = 0,  Δu = 0.
//
// A Navier–Stokes solution driven by the uniform pressure gradient −ρ ∂u/∂t:
// p/ρ = −(x·e) U1 ω cos(ω t + φ). (The flow of Stokes's oscillating-sphere problem far from the
// sphere; Xu & Nadim 2015 oscillation case.)
#include <vector>

#include "core/case_keys.hpp"
#include "core/case_reader.hpp"
#include "flows/flow_field.hpp"
#include "flows/flow_info.hpp"

namespace riley::flows {

class OscillatingFlow;

struct OscillatingFlowParameters {
  static constexpr FlowInfo info{"oscillating", "u = e (U₀ + U₁ sin(ω t + φ)), uniform in space"};
  using Flow = OscillatingFlow;

  Vec3 direction = Vec3(1, 0, 0);            // e (normalized on construction; must be nonzero)
  double mean_velocity = 0.0;                // U0 (m/s)
  double amplitude = 1.0;                    // U1 (m/s)
  double angular_frequency = 1.0;            // ω (rad/s), positive
  double phase = 0.0;                        // φ (rad)
  static std::vector<core::KeySpec> keys();  // its [fluid.flow] keys
  static OscillatingFlowParameters read(core::CaseReader& c, const FlowContext& context);
};

class OscillatingFlow final : public FlowField {
 public:
  explicit OscillatingFlow(const OscillatingFlowParameters& parameters);
  std::string name() const override { return "oscillating"; }
  FlowSample sample(const Vec3& x, double t) const override;
  void sample_block(std::size_t count, const double* x, const double* y, const double* z, double t,
                    const FlowNeeds& needs, FlowBlock& out) const override;
  // U = |U0| + |U1| (peak speed), T = 1/ω, L = U T.
  FlowScales scales() const override;
  double kinematic_pressure(const Vec3& x, double t) const;  // p/ρ (m²/s²)
  const OscillatingFlowParameters& parameters() const { return parameters_; }

 private:
  OscillatingFlowParameters parameters_;  // direction normalized
};

}  // namespace riley::flows

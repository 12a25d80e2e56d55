#pragma once
// A uniform, steady flow u = U0: all derivatives vanish. A Navier–Stokes solution with constant
// pressure.
#include <vector>

#include "core/case_keys.hpp"
#include "core/case_reader.hpp"
#include "flows/flow_field.hpp"
#include "flows/flow_info.hpp"

namespace riley::flows {

class UniformFlow;

struct UniformFlowParameters {
  static constexpr FlowInfo info{"uniform", "u = U₀, constant (U₀ = 0: a quiescent fluid)"};
  using Flow = UniformFlow;

  Vec3 velocity = Vec3::Zero();  // U0 (m/s)
  // L (m): a uniform flow has no length of its own; the length the validity report compares the
  // particle with (e.g. the size of the domain). U = |U0|, T = L/U (infinite when U0 = 0).
  double length_scale = 1.0;
  static std::vector<core::KeySpec> keys();  // its [fluid.flow] keys
  static UniformFlowParameters read(core::CaseReader& c, const FlowContext& context);
};

class UniformFlow final : public FlowField {
 public:
  explicit UniformFlow(const UniformFlowParameters& parameters);
  std::string name() const override { return "uniform"; }
  FlowSample sample(const Vec3& x, double t) const override;
  void sample_block(std::size_t count, const double* x, const double* y, const double* z, double t,
                    const FlowNeeds& needs, FlowBlock& out) const override;
  FlowScales scales() const override;
  double kinematic_pressure(const Vec3&, double) const { return 0.0; }  // p/ρ (m²/s²)
  const UniformFlowParameters& parameters() const { return parameters_; }

 private:
  UniformFlowParameters parameters_;
};

}  // namespace riley::flows

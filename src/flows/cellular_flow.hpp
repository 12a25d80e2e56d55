#pragma once
// The time-modulated cellular flow of the thesis's third history-force benchmark (thesis §3.6.3,
// Eq. 3.73; Guseva et al. 2013 without the π factor, footnote 7 of the thesis):
//
//   u(x, t) = U (1 + k sin(ω U t / L)) (sin(x/L) cos(y/L), −cos(x/L) sin(y/L), 0).
//
// Sign: Eq. (3.73) as printed has +cos(x/L) sin(y/L) in the second component, whose divergence
// is 2 (U/L)(1 + k sin ...) cos(x/L) cos(y/L) ≠ 0. The field above derives from the stream
// function ψ = U L (1 + k sin(ω U t / L)) sin(x/L) sin(y/L) (u = ∂ψ/∂y, v = −∂ψ/∂x) of Guseva et
// al. (2013), and is divergence-free. Vortices of side πL alternate in sense; the doubly periodic
// box of four vortices has side 2πL (origin 0). Gravity, in the benchmark, points along −y.
// This flow is not a Navier–Stokes solution (it needs a body force); it is kinematic.
#include <vector>

#include <numbers>
#include "core/case_keys.hpp"
#include "core/case_reader.hpp"
#include "flows/flow_info.hpp"

#include "flows/flow_field.hpp"

namespace riley::flows {

// Defaults: thesis Table 3.1.
class CellularFlow;

struct CellularFlowParameters {
  static constexpr FlowInfo info{"cellular",
                                 "the time-modulated cellular flow of thesis Eq. (3.73): vortices "
                                 "of side πL in a periodic box of side 2πL"};
  using Flow = CellularFlow;

  double velocity = 0.3;                           // U (m/s)
  double length = 0.1;                             // L (m)
  double modulation_amplitude = 2.72;              // k (-)
  double modulation_frequency = std::numbers::pi;  // ω (-): angular frequency in units of U/L
  static std::vector<core::KeySpec> keys();        // its [fluid.flow] keys
  static CellularFlowParameters read(core::CaseReader& c, const FlowContext& context);
};

class CellularFlow final : public FlowField {
 public:
  explicit CellularFlow(const CellularFlowParameters& parameters);
  std::string name() const override { return "cellular"; }
  FlowSample sample(const Vec3& x, double t) const override;
  void sample_block(std::size_t count, const double* x, const double* y, const double* z, double t,
                    const FlowNeeds& needs, FlowBlock& out) const override;
  Periodicity periodicity() const override;
  FlowScales scales() const override;
  const CellularFlowParameters& parameters() const { return parameters_; }

 private:
  struct Amplitude {
    double value;  // U (1 + k sin(ω U t / L))
    double rate;   // its time derivative
  };
  Amplitude amplitude(double t) const;
  CellularFlowParameters parameters_;
};

}  // namespace riley::flows

#pragma once
// Arnold–Beltrami–Childress flow (Arnold 1965; Childress 1970; Dombre et al. 1986), wavenumber k,
// triply periodic box of side 2π/k:
//
//   u = F(t) (A sin kz + C cos ky,  B sin kx + A cos kz,  C sin ky + B cos kx).
//
// It is a Beltrami field, ∇×u = k u, so (u·∇)u = ∇(|u|²/2) − u×(∇×u) = ∇(|u|²/2), and Δu = −k² u.
// steady (F = 1): a steady Euler solution (p/ρ = −|u|²/2); for Navier–Stokes it needs the body
//   force ν k² u.
// decaying (F = e^{−νk²t}): an exact Navier–Stokes solution for any ν, with p/ρ = −|u|²/2:
//   ∂u/∂t = −νk² u = νΔu and (u·∇)u = −∇p/ρ.
#include <vector>

#include "core/case_keys.hpp"
#include "core/case_reader.hpp"
#include "flows/flow_field.hpp"
#include "flows/flow_info.hpp"

namespace riley::flows {

class AbcFlow;

struct AbcFlowParameters {
  static constexpr FlowInfo info{"abc",
                                 "the Arnold–Beltrami–Childress flow, periodic box of side 2π/k "
                                 "(decaying: an exact Navier–Stokes solution)"};
  using Flow = AbcFlow;

  double a = 1.0;                            // A (m/s)
  double b = 1.0;                            // B (m/s)
  double c = 1.0;                            // C (m/s)
  double wavenumber = 1.0;                   // k (1/m)
  bool decaying = false;                     // F(t) = e^{−νk²t} instead of 1
  double kinematic_viscosity = 0.0;          // ν (m²/s), used when decaying
  static std::vector<core::KeySpec> keys();  // its [fluid.flow] keys
  static AbcFlowParameters read(core::CaseReader& c, const FlowContext& context);
};

class AbcFlow final : public FlowField {
 public:
  explicit AbcFlow(const AbcFlowParameters& parameters);
  std::string name() const override { return "abc"; }
  FlowSample sample(const Vec3& x, double t) const override;
  void sample_block(std::size_t count, const double* x, const double* y, const double* z, double t,
                    const FlowNeeds& needs, FlowBlock& out) const override;
  Periodicity periodicity() const override;
  // U = √(A² + B² + C²) (the rms speed over the box), L = 1/k, T = L/U.
  FlowScales scales() const override;
  // p/ρ = −|u|²/2 (m²/s²): with it the decaying flow solves Navier–Stokes, the steady one Euler.
  double kinematic_pressure(const Vec3& x, double t) const;
  const AbcFlowParameters& parameters() const { return parameters_; }

 private:
  double decay(double t) const;  // F(t)
  AbcFlowParameters parameters_;
};

}  // namespace riley::flows

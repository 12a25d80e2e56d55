#pragma once
// Taylor–Green vortices (Taylor & Green 1937), wavenumber k, periodic box of side 2π/k.
//
// decaying_2d — the exact Navier–Stokes solution (any ν):
//   u = U e^{−2νk²t} (sin kx cos ky, −cos kx sin ky, 0),
//   p/ρ = (U²/4) e^{−4νk²t} (cos 2kx + cos 2ky).
//   It satisfies ∂u/∂t + (u·∇)u = −∇p/ρ + νΔu with ∂u/∂t = νΔu and (u·∇)u = −∇p/ρ.
// frozen_3d — the classic 3D initial field, held fixed in time (NOT a Navier–Stokes solution; it
//   is the usual start of the Taylor–Green transition to turbulence, used here as a
//   divergence-free 3D test field with all three coordinates active):
//   u = U (sin kx cos ky cos kz, −cos kx sin ky cos kz, 0),  ∂u/∂t = 0.
#include <vector>

#include <array>
#include <string_view>
#include "core/case_keys.hpp"
#include "core/case_reader.hpp"
#include "core/named_choice.hpp"
#include "flows/flow_info.hpp"

#include "flows/flow_field.hpp"

namespace riley::flows {

enum class TaylorGreenForm { decaying_2d, frozen_3d };
inline constexpr core::NamedChoices<TaylorGreenForm, 2> taylor_green_forms{
    "Taylor-Green form", {"decaying_2d", "frozen_3d"}};

class TaylorGreenFlow;

struct TaylorGreenParameters {
  static constexpr FlowInfo info{"taylor_green",
                                 "Taylor–Green vortices: the decaying 2D Navier–Stokes solution or "
                                 "a frozen 3D cell, periodic box of side 2π/k"};
  using Flow = TaylorGreenFlow;

  TaylorGreenForm form = TaylorGreenForm::decaying_2d;
  double velocity = 1.0;             // U (m/s)
  double wavenumber = 1.0;           // k (1/m); box side 2π/k
  double kinematic_viscosity = 0.0;  // ν (m²/s), decay rate of decaying_2d (ignored by frozen_3d)
  static std::vector<core::KeySpec> keys();  // its [fluid.flow] keys
  static TaylorGreenParameters read(core::CaseReader& c, const FlowContext& context);
};

class TaylorGreenFlow final : public FlowField {
 public:
  explicit TaylorGreenFlow(const TaylorGreenParameters& parameters);
  std::string name() const override { return "taylor_green"; }
  FlowSample sample(const Vec3& x, double t) const override;
  void sample_block(std::size_t count, const double* x, const double* y, const double* z, double t,
                    const FlowNeeds& needs, FlowBlock& out) const override;
  Periodicity periodicity() const override;
  FlowScales scales() const override;  // U, L = 1/k, T = L/U
  // p/ρ (m²/s²) that makes decaying_2d a Navier–Stokes solution; frozen_3d is not one and
  // throws std::logic_error.
  double kinematic_pressure(const Vec3& x, double t) const;
  const TaylorGreenParameters& parameters() const { return parameters_; }

 private:
  double decay(double t) const;  // e^{−2νk²t} (decaying_2d)
  TaylorGreenParameters parameters_;
};

}  // namespace riley::flows

#pragma once
// Generalized Newtonian rheology, thesis Eqs. (4.103)–(4.106):
//   τ = 2 μ_eff(γ̇) S,  γ̇ = √(2 S:S),  S = ½(∇u + ∇uᵀ)
//   newtonian         μ_eff = μ
//   power_law         μ_eff = K γ̇^(n−1)                 (τ₀ = 0)
//   herschel_bulkley  μ_eff = K γ̇^(n−1) + τ₀/γ̇
// regularized as in Eq. (4.106): below the shear rate γ̇₀ the viscosity is the constant
// μ₀ = μ_eff(γ̇₀) (continuity at γ̇₀), which keeps μ_eff finite where the fluid is at rest.
// The solver works with kinematic quantities: ν_eff = μ_eff/ρ.
#include "core/named_choice.hpp"
#include <string_view>

#include "core/vec.hpp"

namespace riley::fem {

enum class RheologyModel { newtonian, power_law, herschel_bulkley };

inline constexpr core::NamedChoices<RheologyModel, 3> rheology_models{
    "rheology", {"newtonian", "power_law", "herschel_bulkley"}};
inline std::string_view to_string(RheologyModel model) {
  return rheology_models.name(model);
}

struct Rheology {
  RheologyModel model = RheologyModel::newtonian;
  double density = 1.0;               // ρ (kg/m³)
  double viscosity = 0.0;             // ν for newtonian (m²/s)
  double consistency = 0.0;           // K (Pa·sⁿ)
  double flow_index = 1.0;            // n
  double yield_stress = 0.0;          // τ₀ (Pa), herschel_bulkley
  double regularization_rate = 1e-3;  // γ̇₀ (1/s)

  // ν_eff for the shear rate γ̇ (1/s).
  double kinematic_viscosity(double shear_rate) const;
  bool is_newtonian() const { return model == RheologyModel::newtonian; }
};

// γ̇ = √(2 S:S) for the velocity gradient G(i, j) = ∂u_i/∂x_j.
double shear_rate(const Mat3& gradient);

}  // namespace riley::fem

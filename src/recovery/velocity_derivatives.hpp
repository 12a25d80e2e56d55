#pragma once
// The derivatives of a nodal velocity field that the particle forces need (thesis Table 4.1):
// velocity gradient, convective term u·∇u (Eq. 4.78), material derivative (Eq. 4.76–4.77),
// vorticity ∇×u (lift and torque, NOTES: ∇×u, not Table 4.1's −curl) and Laplacian (Faxén terms).
// All arrays are node-major: 3 values per node (9 for the gradient, G(i, j) at 3 i + j).
#include <optional>
#include <span>
#include <vector>

#include "recovery/recovery.hpp"

namespace riley::recovery {

// (u·∇u)_i = Σ_j u_j G(i, j) at every node.
void convective_term(std::span<const double> velocity, std::span<const double> gradient,
                     std::span<double> out);

// ω = ∇×u = (G(2,1) − G(1,2), G(0,2) − G(2,0), G(1,0) − G(0,1)).
void vorticity(std::span<const double> gradient, std::span<double> out);

// Du/Dt ≈ (u^{n+1} − u^n)/Δt + u^{n+1}·∇u^{n+1} (Eq. 4.76–4.77), `gradient` of u^{n+1}.
void material_derivative(std::span<const double> velocity,
                         std::span<const double> previous_velocity, double time_step,
                         std::span<const double> gradient, std::span<double> out);

struct VelocityDerivatives {
  std::vector<double> gradient;    // 9 per node
  std::vector<double> convective;  // 3 per node
  std::vector<double> vorticity;   // 3 per node
  std::vector<double> laplacian;   // 3 per node (empty unless requested)
  std::vector<double> material;    // 3 per node (empty unless a previous velocity is given)
};

struct PreviousVelocity {
  std::span<const double> velocity;  // u^n, 3 per node
  double time_step = 0.0;            // Δt > 0
};

// Everything above from one gradient pass (and one Laplacian pass if `with_laplacian`).
VelocityDerivatives recover_velocity_derivatives(
    Recovery& recovery, std::span<const double> velocity, bool with_laplacian,
    std::optional<PreviousVelocity> previous = std::nullopt);

}  // namespace riley::recovery

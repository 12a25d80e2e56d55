#pragma once
// The least-squares quadratic fit of the polynomial preserving recovery (Zhang & Naga 2005;
// thesis Eq. 4.81–4.84) for one node and its cloud, in scaled local coordinates
// ξ = (x − x_a) / h_a with h_a = half the cloud's diameter (Eq. 4.83):
//   p(ξ) = a_0 + Σ a_i ξ_i + Σ a_ii ξ_i² + Σ_{i<j} a_ij ξ_i ξ_j,   min Σ_b (p(ξ_b) − u_b)²,
// solved through the normal equations (AᵀA) a = Aᵀ u. The node's gradient is ∇p(0) = a_i / h_a and
// its Laplacian Δp = 2 Σ a_ii / h_a² ("divide the fit coefficients by h^degree"). Both are linear
// in the nodal values: the fit returns their weights per cloud node.
#include <span>
#include <vector>

#include "core/vec.hpp"

namespace riley::recovery {

struct PprFitResult {
  bool accepted = false;   // RUNTEST passed
  double condition = 0.0;  // σ_max / σ_min of the scaled matrix Â
  double scale = 0.0;      // h_a
};

// RUNTEST of Algorithm 4 on the cloud (positions relative to the node, the node itself first at
// the origin): conditioning and exact reproduction of a test quadratic (see PprOptions).
// When accepted and `weights` is not null, fills 4 weights per cloud node: ∂/∂x, ∂/∂y, ∂/∂z, Δ.
template <int Dimension>
PprFitResult ppr_fit(std::span<const Vec3> offsets, double max_condition, double test_tolerance,
                     std::vector<double>* weights);

// Number of monomials of degree ≤ 2 in `dimension` variables: the minimum cloud size m_PPR.
constexpr int ppr_monomial_count(int dimension) {
  return dimension == 2 ? 6 : 10;
}

}  // namespace riley::recovery

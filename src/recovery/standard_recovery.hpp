#pragma once
// "standard": the volume-weighted average of the element gradients at each node, thesis
// Eq. (4.72)–(4.73):  G_a = (1/|Ω_a|) Σ_{e ∋ a} |Ω_e| ∇u_h|_e,  |Ω_a| = Σ_{e ∋ a} |Ω_e|.
// It equals the L² projection with the lumped mass matrix (Eq. 4.74–4.75). As a linear operator
// G_a = Σ_b W_ab u_b on the node graph, W_ab = (1/|Ω_a|) Σ_{e ∋ a, b} |Ω_e| ∇N_b|_e.
// The Laplacian is the divergence of the recovered gradient, recovered the same way (Eq. 4.79).
#include "recovery/nodal_stencil.hpp"
#include "recovery/recovery.hpp"

namespace riley::recovery {

// W_ab on the pattern of mesh.node_neighbours, 3 weights per entry.
NodalStencil standard_gradient_stencil(const mesh::Mesh& mesh);

class StandardRecovery final : public Recovery {
 public:
  explicit StandardRecovery(const mesh::Mesh& mesh);
  Method method() const override { return Method::standard; }
  void gradient(std::span<const double> values, int components, std::span<double> out) override;
  void laplacian(std::span<const double> values, std::span<const double> gradient, int components,
                 std::span<double> out) override;
  RecoveryReport report() const override;
  const NodalStencil& stencil() const { return stencil_; }

 private:
  NodalStencil stencil_;
};

// out[C a + c] = Σ_j Σ_b W_ab[j] gradient[3 (C b + c) + j]: the standard recovery of the
// divergence of each row of a nodal gradient field (for Laplacians, and for ppr fallbacks).
void standard_divergence(const NodalStencil& stencil, std::span<const double> gradient,
                         int components, std::span<double> out);
// The same for one node only.
void standard_divergence_at(const NodalStencil& stencil, Index node,
                            std::span<const double> gradient, int components,
                            std::span<double> out);

}  // namespace riley::recovery

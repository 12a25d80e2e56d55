#pragma once
// "ffc": the edge-based recovery of Pouliot et al. (2013), thesis Eq. (4.85)–(4.90). The
// recovered P1 gradient must reproduce, at the midpoint of every edge ab, the directional
// derivative of u_h along the edge (which is continuous across elements):
//   ½ (G_a + G_b) · l_ab = (u_b − u_a) / L_ab,   l_ab the unit vector from a to b, L_ab the length.
// Multiplied by l_ab, each edge contributes to the rows of both of its nodes
//   L_ab (G_a + G_b) = 2 (u_b − u_a)/L_ab · l_ab,   L_ab = l_ab l_abᵀ   (Eq. 4.88),
// and the assembled system is stabilized with ε h S_ab, S_ab = [I −I; −I I], h = L_ab
// (Eq. 4.89–4.90), which penalizes G_a − G_b and vanishes on constant gradients (so linear fields
// stay exact). The matrix is symmetric positive definite (d × d blocks on the node graph): CG, one
// solve per field component. Laplacian: the same recovery applied to the gradient, trace taken.
#include "recovery/nodal_stencil.hpp"
#include "recovery/recovery.hpp"
#include "recovery/sparse_cg.hpp"

namespace riley::recovery {

// The stabilized FFC matrix (unknowns d·a + i) for `mesh`.
SparseMatrix ffc_matrix(const mesh::Mesh& mesh, double epsilon);

class FfcRecovery final : public Recovery {
 public:
  FfcRecovery(const mesh::Mesh& mesh, const FfcOptions& options, const SolverOptions& solver);
  Method method() const override { return Method::ffc; }
  void gradient(std::span<const double> values, int components, std::span<double> out) override;
  RecoveryReport report() const override;

 private:
  NodalStencil rhs_;  // f_a = Σ_b w_ab u_b, w_ab = 2 l_ab / L_ab, w_aa = −Σ_b w_ab
  CgSolver solver_;
};

}  // namespace riley::recovery

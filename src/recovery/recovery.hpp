#pragma once
// Nodal derivative recovery on a P1 simplex mesh (thesis §4.4): given nodal values of one or
// more scalar fields (e.g. the three velocity components), recover nodal gradients and
// Laplacians with a named method (method.hpp). A Recovery object is built once per mesh: it
// precomputes what the method needs (stencils, clouds and fits, matrices), then each pass is a
// sparse product or a few CG solves.
//
// Layout: `components` fields stored node-major, values[components * node + c]. Gradients:
// out[3 * (components * node + c) + j] = ∂f_c/∂x_j (so for the velocity, 9 values per node with
// row i = ∂u_i/∂x_j, Riley's G(i, j)). In 2D the z derivative is 0.
#include <cstddef>
#include <memory>
#include <span>
#include <string>

#include "mesh/mesh.hpp"
#include "recovery/method.hpp"

namespace riley::recovery {

using mesh::Index;

struct PprOptions {
  // Algorithm 4 grows the cloud of node a one node at a time (closest first, from successive
  // layers of neighbours) until RUNTEST passes; RUNTEST (unspecified in the thesis) is here:
  //   the scaled least-squares matrix Â (coordinates (x - x_a)/h_a, Eq. 4.83) has condition
  //   number σ_max/σ_min ≤ max_condition, and the fit reproduces the test quadratic
  //   q(ξ) = Σ (all monomials up to degree 2) with relative error ≤ test_tolerance in its
  //   gradient and Laplacian at the node.
  double max_condition = 50.0;
  double test_tolerance = 1e-9;
  // Cloud cap (thesis: "fixing a maximum number of nodes in a cloud ... say, 20"): when the test
  // still fails with this many nodes, the node falls back to the standard method. Fallbacks are
  // counted in the report, never silent.
  int max_cloud = 40;
};

// Preconditioner of the CG solves.
enum class Preconditioner {
  jacobi,              // diagonal scaling, OpenMP-parallel products (mass matrices: O(1) condition)
  incomplete_cholesky  // IC(0) with AMD ordering (Eigen::IncompleteCholesky), sequential
};

struct FfcOptions {
  // Stabilization ε h S_ab of Eq. (4.89)–(4.90), with h the edge length L_ab; Pouliot et al.
  // recommend ε = 1e-6.
  double epsilon = 1e-6;
  // Measured on [0,4]³ (sines): IC halves the iterations on irregular meshes (30 vs 63–85) but its
  // setup and sequential solves cost more than parallel Jacobi; on regular conformal meshes both
  // need O(n) iterations (the stabilized near-null space). Jacobi is the default.
  Preconditioner preconditioner = Preconditioner::jacobi;
};

struct SolverOptions {
  // CG (Eigen, Jacobi preconditioner) for the "l2" mass-matrix and "ffc" edge systems:
  // stop when ‖r‖ ≤ tolerance ‖b‖.
  double tolerance = 1e-10;
  int max_iterations = 20000;
};

struct RecoveryOptions {
  PprOptions ppr;
  FfcOptions ffc;
  SolverOptions solver;
};

// What the method did: for logs, for `riley recover`, and for tests.
struct RecoveryReport {
  Method method = Method::standard;
  Index nodes = 0;
  // ppr
  Index fallback_nodes = 0;      // nodes recovered with the standard method instead
  double mean_cloud_size = 0.0;  // over the nodes with a successful fit
  int max_cloud_size = 0;
  // l2, ffc: all solves since the Recovery was built
  int solves = 0;
  int max_iterations = 0;  // the largest CG iteration count of one solve
  double max_relative_residual = 0.0;
  // Memory held by the Recovery object (operators, matrices, clouds), bytes.
  std::size_t memory_bytes = 0;

  std::string summary() const;
};

class Recovery {
 public:
  explicit Recovery(const mesh::Mesh& mesh) : mesh_(mesh) {}
  virtual ~Recovery() = default;
  Recovery(const Recovery&) = delete;
  Recovery& operator=(const Recovery&) = delete;

  virtual Method method() const = 0;
  const mesh::Mesh& mesh() const { return mesh_; }

  // Nodal gradients of `components` fields (layout above). `out` has 3 · components · nodes values.
  virtual void gradient(std::span<const double> values, int components, std::span<double> out) = 0;

  // Nodal Laplacians, out[components * node + c]. `gradient` must be this method's gradient of
  // `values`. Default (standard, ffc): the gradient of the gradient, trace taken (thesis §4.4.2).
  virtual void laplacian(std::span<const double> values, std::span<const double> gradient,
                         int components, std::span<double> out);

  virtual RecoveryReport report() const = 0;

 private:
  const mesh::Mesh& mesh_;
};

// Builds the recovery of the given method for `mesh` (the mesh must outlive it).
std::unique_ptr<Recovery> make_recovery(Method method, const mesh::Mesh& mesh,
                                        const RecoveryOptions& options = {});

}  // namespace riley::recovery

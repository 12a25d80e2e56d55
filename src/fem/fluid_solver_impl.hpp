#pragma once
// Internal state of FluidSolver, shared by its implementation files (not a public header).
//   fluid_solver.cpp       set-up, Picard iterations, time steps, results
//   fluid_assembly.cpp     element loops: system, OSS projections, viscosities, subscales
//   fluid_constraints.cpp  Dirichlet, slip and pressure constraints; traction loads; reactions
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "fem/anderson.hpp"
#include "fem/bossak.hpp"
#include "fem/element_partition.hpp"
#include "fem/fluid_solver.hpp"
#include "fem/l2_projection.hpp"
#include "fem/linear_solver.hpp"
#include "fem/sparse_matrix.hpp"

namespace riley::fem {

using mesh::Index;

// A velocity component prescribed at one dof (Dirichlet).
struct DirichletDof {
  Index dof;
  const Expression* value;  // component expression of the boundary condition
  Index node;
};

// A node on a slip boundary (and on no Dirichlet one): u·n = 0 for each plane meeting there.
struct SlipNode {
  Index node;
  std::vector<Vec3> normals;   // orthonormal constraint directions (one per plane, < dim)
  std::vector<Vec3> tangents;  // the free directions, completing an orthonormal basis
};

// A boundary face with a prescribed traction (Pa); outflow faces need nothing.
struct TractionFace {
  Index face;
  const VectorExpression* value;
};

struct FluidSolver::Impl {
  const mesh::Mesh& mesh;
  FluidSettings settings;
  std::vector<BoundaryCondition> conditions;
  int dim;
  int block;  // dim + 1

  // Linear algebra on the fixed pattern.
  BlockPattern pattern;
  ElementPositions positions;
  ElementPartition partition;  // owner-computes assembly (element_partition.hpp)
  // Makes `partition` match the current OpenMP thread count.
  void refresh_partition();
  BlockCsrMatrix matrix;
  std::unique_ptr<LinearSolver> solver;
  std::unique_ptr<AndersonAccelerator> anderson;  // if settings.anderson_depth > 0

  // State.
  double time = 0.0;
  std::vector<double> unknowns;      // U, interleaved, kinematic pressure
  std::vector<double> acceleration;  // u̇ at the nodes (dim per node)
  bool have_acceleration = false;
  std::vector<double> subscales, old_subscales;  // dynamic subscales: ũ per element, point, dim
  std::vector<double> fluid_fraction;            // α_f per node
  std::vector<double> fluid_fraction_rate;       // ∂α_f/∂t per element
  std::vector<double> element_viscosity;         // ν_eff per element
  // OSS: per node π_mom (dim values) then π_mass, and their load vectors ∫ N^a r.
  std::vector<double> projections, projection_load;
  std::unique_ptr<L2Projection> projector;  // OSS and/or the projected viscous stress
  // Projected viscous stress 2ν∇ˢu per node (dim² values, row-major) and its loads; and its
  // divergence per element (dim values).
  std::vector<double> stress_projection, stress_load, viscous_divergence;
  std::vector<double> lumped_mass;  // ∫ N^a per node

  // Per-step work arrays.
  std::vector<double> history;     // g^n per node (dim)
  std::vector<double> body_force;  // f(t^{n+1}) per node (dim): g + s/(α_f ρ_f)
  // The particles' force per unit volume s on the fluid (N/m³) per node (dim); empty: none.
  std::vector<double> momentum_source;
  // The particles' drag per unit volume and slip K (kg/(m³ s)) per node; empty: none. With it,
  // σ = K/(α_f ρ_f) per node (`reaction`) enters τ₁ (stabilization.hpp).
  std::vector<double> drag_coefficient, reaction;
  // Semi-implicit drag exchange (DragExchange::semi_implicit): the velocity u* the particles'
  // drag was computed with (dim per node), and the reaction term σ (u − u*) in transient steps.
  std::vector<double> drag_reference;
  bool implicit_drag = false;
  std::vector<double> rhs, residual, reactions, increment;

  // Constraints.
  std::vector<std::uint8_t> constrained;  // per dof: Dirichlet or pressure pin
  std::vector<DirichletDof> dirichlet;
  std::vector<SlipNode> slip_nodes;
  std::vector<TractionFace> traction_faces;
  std::vector<Index> do_nothing_faces;  // boundary faces with ν ∂u/∂n − p n = 0
  std::optional<Index> pinned_pressure_dof;
  bool pressure_null_space = false;
  bool body_force_depends_on_time = false;

  Impl(const mesh::Mesh& m, FluidSettings s, std::vector<BoundaryCondition> c);

  // ---- fluid_assembly.cpp ----
  // Assembles A(a = u of `state`) and b for the given Bossak coefficients (mass factor 0:
  // steady) into `matrix` and `rhs`.
  void assemble(const BossakCoefficients& coefficients, bool steady);
  void update_viscosities();
  void update_projections();
  void update_viscous_divergence();
  void update_subscales(const BossakCoefficients& coefficients);
  void compute_lumped_mass();

  // ---- fluid_constraints.cpp ----
  void build_constraints();             // once, in the constructor
  void set_dirichlet_values(double t);  // writes u_D(t) into `unknowns`
  void add_traction_loads(double t);    // adds ∫ t_N·v to `rhs`
  void add_do_nothing_terms();  // adds −∫ ν (∇u)ᵀn·v on do-nothing faces to `matrix`
  // Turns the assembled system and `residual` into the constrained one (rows replaced).
  void apply_constraints();

  // ---- fluid_solver.cpp ----
  // f^a = g(x_a, t) + s^a/(α_f^a ρ_f) into `body_force`.
  void evaluate_body_force(double t);
  void add_momentum_source();
  // σ = K/(α_f ρ_f) per node into `reaction` (empty without a drag coefficient).
  void update_reaction();
  PicardReport picard(const BossakCoefficients& coefficients, bool steady, double t);
  double free_residual_norm() const;
};

}  // namespace riley::fem

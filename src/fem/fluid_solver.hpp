#pragma once
// The incompressible Navier–Stokes solver of Riley: P1/P1 triangles or tetrahedra, VMS
// stabilization (ASGS or OSS, quasi-static or dynamic subscales), Bossak time integration or a
// steady mode, Picard iterations, PETSc linear solves (thesis §4.3, Appendix G).
//
// Per time step (thesis Algorithm 6 and Eqs. (4.59)–(4.63)): start from the last converged
// solution with the Dirichlet values of t^{n+1}; then repeat
//   assemble A(a = u_i) and b at the iterate U_i,   R_i = b − A U_i,
//   stop if ‖R_i‖ ≤ tol ‖R_0‖ (or the last increment was ≤ tol ‖u‖),
//   solve A δ = R_i, U_{i+1} = U_i + δ.
// Pressures are kinematic inside (p/ρ) and in Pa at the interface.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec.hpp"
#include "fem/fluid_settings.hpp"
#include "mesh/mesh.hpp"

namespace riley::fem {

// How the particles' drag reaches the fluid over a step (FluidSolver::set_drag_coefficient):
// as the given force (explicit_force), or that force plus its linearized change with the fluid
// velocity, −K (u − u*) (semi_implicit).
enum class DragExchange { explicit_force, semi_implicit };

struct PicardReport {
  int iterations = 0;  // linear solves in this step
  bool converged = false;
  std::vector<double> residuals;  // ‖R_i‖ (free unknowns) at each assembled iterate
  int linear_iterations = 0;      // Krylov iterations, summed over the step
  double assembly_seconds = 0.0;  // element loops, constraints, residual
  double setup_seconds = 0.0;     // preconditioner set-up
  double solve_seconds = 0.0;     // Krylov iterations
  std::string linear_reason;      // PETSc's reason for the last linear solve
};

class FluidSolver {
 public:
  // Throws core::InputError when a boundary condition names a boundary the mesh does not have,
  // or when a named boundary of the mesh has no condition.
  FluidSolver(const mesh::Mesh& mesh, FluidSettings settings,
              std::vector<BoundaryCondition> boundary_conditions);
  ~FluidSolver();
  FluidSolver(const FluidSolver&) = delete;
  FluidSolver& operator=(const FluidSolver&) = delete;

  int dimension() const;
  const mesh::Mesh& mesh() const;
  const FluidSettings& settings() const;
  double time() const;
  void set_time(double t);
  std::size_t unknown_count() const;

  // Initial state at the current time: velocity (m/s) and, optionally, pressure (Pa).
  void set_initial_velocity(const VectorExpression& velocity);
  void set_initial_pressure(const Expression& pressure);
  // ∂u/∂t at the current time (m/s²): lets the first step use Bossak instead of backward Euler.
  void set_initial_acceleration(const VectorExpression& acceleration);
  // The same from nodal values (3 per node; the pressure 1 per node, in Pa), e.g. the fields of
  // an earlier run (fluid_state_file.hpp). An empty pressure leaves it; an empty acceleration
  // leaves the first step backward Euler.
  void set_initial_state(std::span<const double> velocity, std::span<const double> pressure,
                         std::span<const double> acceleration);

  // Fluid fraction α_f at the nodes and ∂α_f/∂t per element (volume-averaged form, §4.8).
  void set_fluid_fraction(std::span<const double> nodal_fraction,
                          std::span<const double> element_rate);
  // α_f at the nodes (1 unless set).
  std::span<const double> fluid_fraction() const;

  // The force per unit volume the particles exert on the fluid (N/m³) at the nodes, Dim
  // components per node (3 in 3D): it enters the momentum equation as s/(α_f ρ_f) (Eq. 4.127
  // divided by α_f ρ_f), α_f the nodal fluid fraction. An empty span removes it.
  //
  // Two-way coupling's s = −f_fp of Eq. (4.127), so that f = g + s/(α_f ρ_f) in Eq. (4.131)
  // (set I; set II's s also holds the particles' stress force, with whole_pressure_gradient).
  // The nodal values s^a/(α_f^a ρ_f) are added to the nodal body force f^a, which the element
  // kernel interpolates with the P1 shape functions: the source enters every term f enters —
  // the Galerkin (f, v), ρ_u of ASGS and the dynamic subscales — and, being a P1 field like the
  // Bossak terms, drops out of OSS's orthogonal projection Π⊥ (navier_stokes_kernel.hpp). It is
  // kept until replaced, and divided by the α_f set when a solve starts (solve_steady, advance).
  void set_momentum_source(std::span<const double> nodal_force_density);
  // The drag the particles exert per unit volume and unit slip, K ≥ 0 (kg/(m³ s)), at the nodes:
  // s ≈ −K (u − v̄). It sets the reaction rate σ = K/(α_f ρ_f) of the stabilization parameter
  // τ₁ (stabilization.hpp), so that in a dense bed the subscales stay those of a drag-dominated
  // flow. With DragExchange::semi_implicit, the velocity at the call is taken as the u* the
  // particles' drag (the momentum source) was computed with, and every transient step until the
  // next call adds the reaction term σ (u − u*) (navier_stokes_kernel.hpp): the fluid sees
  // s − K (u − u*) ≈ −K (u − v̄) at its new velocity, which keeps the exchange stable when
  // σ Δt is not small (a dense bed of a liquid). Steady solves keep the explicit force. An empty
  // span removes it. Kept until replaced.
  void set_drag_coefficient(std::span<const double> nodal_coefficient, DragExchange exchange);

  // Steady mode: Picard iterations on the steady equations at the current time.
  PicardReport solve_steady();
  // One Bossak step from time() to time() + dt. The state is left unchanged when it throws.
  PicardReport advance(double dt);

  Vec3 velocity(mesh::Index node) const;    // m/s (z = 0 in 2D)
  double pressure(mesh::Index node) const;  // Pa
  // ∂u/∂t at the nodes (m/s², z = 0 in 2D): known after the first transient step or when set.
  bool has_acceleration() const;
  Vec3 acceleration(mesh::Index node) const;
  // Unknowns interleaved per node: Dim velocity components, then p/ρ.
  std::span<const double> unknowns() const;
  // Effective kinematic viscosity of each element at the last assembly (m²/s).
  std::span<const double> element_viscosities() const;

  // Force exerted by the fluid on a named Dirichlet boundary (N in 3D, N/m in 2D): the sum of
  // the reactions (the residual of the unconstrained system) at its nodes, consistent with the
  // discrete equations (stabilization and inertia included).
  //
  // It is ρ_f times the residual of the equations as solved, Eq. (4.131) = Eq. (4.127) divided
  // by α_f ρ_f: the discrete counterpart of −∫ σ·n dΓ (σ the averaged fluid stress of
  // Eq. (4.124), n the outward normal), not of −∫ α_f σ·n dΓ. Testing with v = e_i on every
  // node: when the velocity is prescribed on the whole boundary, the forces on all its nodes
  // (each counted once) add up to
  //   ρ_f ∫ (f_h − [∂u/∂t]_h − a_h·∇u_h) dΩ,   f_h the P1 interpolant of g + s/(α_f ρ_f),
  // [∂u/∂t]_h the Bossak acceleration (0 in steady mode); the quasi-static stabilization terms
  // drop out (they test with ∇v = 0), the dynamic ASGS term (∂ũ/∂t, v) does not. A fluid at
  // rest thus carries ρ_f ∫ g dΩ + ∫ s/α_f dΩ onto the walls: the momentum source
  // (set_momentum_source) is included, divided by α_f as in the equations.
  Vec3 boundary_force(std::string_view boundary) const;

  // Assembles the linearized system at the current state (steady form, or one Bossak step of
  // dt), without solving: for benchmarks and diagnostics.
  void assemble_system(double dt = 0.0);

  std::string linear_solver_description() const;
  // Bytes of the matrix, pattern, vectors and element tables (PETSc's own copies excluded).
  std::size_t memory_bytes() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace riley::fem

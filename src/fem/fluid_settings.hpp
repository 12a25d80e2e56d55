#pragma once
// Everything that defines a fluid problem besides the mesh: physics, boundary conditions by
// boundary name, and the numerical method. Filled from a case file by fem/fluid_case.cpp, or
// directly by tests and benchmarks.
#include <array>
#include <string>
#include <vector>

#include "core/named_choice.hpp"
#include "fem/bossak.hpp"
#include "fem/expression.hpp"
#include "fem/l2_projection.hpp"
#include "fem/navier_stokes_kernel.hpp"
#include "fem/rheology.hpp"

namespace riley::fem {

// The viscous term of the ASGS residual on P1 elements (navier_stokes_kernel.hpp).
enum class ViscousResidual {
  dropped,          // ∇·(2ν∇ˢu_h) = 0 inside P1 elements (the plain method)
  projected_stress  // ∇·Π(2ν∇ˢu_h), Π the L² projection, from the previous iterate
};

// The first Picard iterate of a time step (fluid_solver.cpp, FluidSolver::advance).
enum class Predictor {
  previous,               // u^{n+1,0} = u^n
  constant_acceleration,  // u^{n+1,0} = u^n + Δt u̇^n: the Bossak update (4.57) with u̇^{n+1} = u̇^n
};

enum class BoundaryType {
  velocity,  // u = u_D(x, t) (constant, profile or expression per component)
  no_slip,   // u = 0
  outflow,   // traction-free: σ·n = 0 (σ = −p I + 2ν∇ˢu), the natural condition of (4.142)
  traction,  // σ·n = t_N(x, t), thesis Eq. (4.15c) (given in Pa, divided by ρ)
  slip,      // u·n = 0, no tangential traction
  // ν ∂u/∂n − p n = 0: the do-nothing condition of the Laplacian form (Heywood, Rannacher &
  // Turek 1996), which fully developed channel flow satisfies; the outflow of Schäfer & Turek.
  do_nothing
};

inline constexpr core::NamedChoices<BoundaryType, 6> boundary_types{
    "boundary type", {"velocity", "no_slip", "outflow", "traction", "slip", "do_nothing"}};
inline std::string_view to_string(BoundaryType type) {
  return boundary_types.name(type);
}
// The choices of `type` for the error messages: "no_slip", "velocity", ... or "do_nothing".
std::string boundary_type_choices();

// A vector given by one expression per component (x, y, z in m; t in s).
using VectorExpression = std::array<Expression, 3>;
VectorExpression constant_vector(double x, double y, double z);

struct BoundaryCondition {
  std::string boundary;  // gmsh physical group of faces
  BoundaryType type = BoundaryType::no_slip;
  VectorExpression value = constant_vector(0, 0, 0);  // velocity (m/s) or traction (Pa)
};

struct FluidSettings {
  Rheology rheology;                                       // density, viscosity model
  VectorExpression body_force = constant_vector(0, 0, 0);  // f (m/s², per unit mass)

  Stabilization stabilization = Stabilization::asgs;
  ProjectionMass oss_projection = ProjectionMass::consistent;  // Π of the OSS method
  ViscousResidual viscous_residual = ViscousResidual::projected_stress;
  bool dynamic_subscales = false;
  bool volume_averaged = false;  // thesis §4.8 form (α_f fields)
  // With volume_averaged: −∇p instead of −α_f ∇p, (1/α_f) ∇p in Eq. (4.131) divided by α_f ρ_f
  // ("set II" of two-way coupling: the particles' stress force is fed back instead;
  // navier_stokes_kernel.hpp).
  bool whole_pressure_gradient = false;
  StabilizationConstants constants{};

  bool steady = false;
  BossakParameters bossak{};  // α_B = −0.3, γ = 0.8
  // The first step is backward Euler (no initial acceleration is known; local error O(Δt²),
  // so the scheme stays second order), unless start_with_bossak is set.
  bool start_with_bossak = false;
  Predictor predictor = Predictor::previous;

  double picard_tolerance = 1e-6;  // ‖R_i‖ ≤ tol ‖R_0‖, or ‖δu‖ ≤ tol ‖u‖
  int max_picard_iterations = 20;
  // Anderson acceleration of the Picard iterations (anderson.hpp): the number of previous
  // increments mixed in (0: plain Picard).
  int anderson_depth = 0;
  // What to do when Picard reaches max iterations without converging.
  bool fail_if_not_converged = false;
  double divergence_factor = 1e6;  // ‖R_i‖ > factor ‖R_0‖ (or NaN): SolverError

  std::string petsc_options;  // empty: kDefaultFluidSolverOptions
};

}  // namespace riley::fem

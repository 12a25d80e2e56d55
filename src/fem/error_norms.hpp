#pragma once
// L² errors of a fluid solution against exact fields (manufactured and closed-form solutions),
// with a degree-5 quadrature on every element (exact for the P1 interpolant times smooth data
// to well below the discretization error).
#include "fem/fluid_solver.hpp"

namespace riley::fem {

struct SolutionErrors {
  double velocity = 0.0;       // ‖u_h − u‖_L²
  double pressure = 0.0;       // ‖p_h − p‖_L² (Pa), means removed if asked
  double velocity_norm = 0.0;  // ‖u‖_L², for relative errors
  double pressure_norm = 0.0;  // ‖p‖_L² (mean removed if asked)
};

// `pressure` in Pa. With remove_pressure_mean, p_h and p are compared up to their means
// (problems where the pressure is defined up to a constant).
SolutionErrors solution_errors(const FluidSolver& solver, const VectorExpression& velocity,
                               const Expression& pressure, double t, bool remove_pressure_mean);

}  // namespace riley::fem

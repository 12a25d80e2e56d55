#pragma once
// Error measures of the recovery study (thesis Eq. 4.92–4.94) for nodal vector fields:
//   ‖f‖₂ = (Σ_i |f(x_i)|² Ω_i)^{1/2}, Ω_i the nodal volume (Eq. 4.73),
//   E₂   = ‖f_h − f‖₂ / ‖f‖₂,
//   E_max = max_i |f_h(x_i) − f(x_i)| / f_rms,  f_rms = ‖f‖₂ / (Σ Ω_i)^{1/2}.
// The printed Eq. (4.94) divides by ‖f‖₂ itself, which carries the units of √volume; dividing by
// the volume-normalized norm keeps E_max dimensionless and E_max ≥ E₂ (orders are unaffected).
#include <span>

namespace riley::recovery {

struct ErrorNorms {
  double e2 = 0.0;
  double e_max = 0.0;
};

// `approximate` and `exact` hold `components` values per node; `nodal_volumes` one per node.
ErrorNorms relative_errors(std::span<const double> approximate, std::span<const double> exact,
                           int components, std::span<const double> nodal_volumes);

}  // namespace riley::recovery

#include "validity/collision_stokes_number.hpp"

#include <cmath>

namespace riley::validity {

double settling_collision_stokes_number(double gravity, double radius, double kinematic_viscosity,
                                        double solid_fraction, double rho, double size_spread) {
  const double archimedes =
      gravity * radius * radius * radius / (kinematic_viscosity * kinematic_viscosity);  // g a³/ν²
  return 2.0 / 27.0 * archimedes * solid_fraction * (2.0 * rho + 1.0) * std::fabs(rho - 1.0) *
         size_spread;
}

double turbulent_collision_stokes_number(double solid_fraction, double stokes,
                                         double integral_stokes, double integral_length,
                                         double radius) {
  const double s = integral_stokes;
  return solid_fraction / (1.0 + s) *
         (1.2 * stokes + 6.5 * s * s / std::sqrt(1.0 + s) * integral_length / radius);
}

double collision_stokes_number(double settling, double turbulent) {
  return settling + turbulent;
}

}  // namespace riley::validity

#include "validity/rarefaction.hpp"

#include <cmath>
#include <numbers>

namespace riley::validity {

double knudsen_number(double mean_free_path, double radius) {
  return mean_free_path / radius;
}

double inverse_slip_coefficient(double knudsen, double accommodation) {
  return (2.0 - accommodation) / accommodation * knudsen;
}

double slip_drag_ratio(double inverse_slip) {
  return (1.0 + 2.0 * inverse_slip) / (1.0 + 3.0 * inverse_slip);
}

double slip_drag_error(double inverse_slip) {
  return inverse_slip / (1.0 + 3.0 * inverse_slip);
}

double kinetic_mean_free_path(double dynamic_viscosity, double pressure, double gas_constant,
                              double temperature) {
  return dynamic_viscosity / pressure *
         std::sqrt(std::numbers::pi * gas_constant * temperature / 2.0);
}

}  // namespace riley::validity

#include "reference/sphere_in_fluid.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace riley::reference {
namespace {

void require_positive(double value, const char* name, const char* where) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw core::InputError(where,
                           fmt::format("{} must be a positive finite number, got {}", name, value));
  }
}

}  // namespace

MaxeyRileyCoefficients maxey_riley_coefficients(const SphereInFluid& sphere, BassetHistory history,
                                                const char* where) {
  require_positive(sphere.radius, "radius (m)", where);
  require_positive(sphere.particle_density, "particle density (kg/m^3)", where);
  require_positive(sphere.fluid_density, "fluid density (kg/m^3)", where);
  require_positive(sphere.kinematic_viscosity, "kinematic viscosity (m^2/s)", where);
  const double pi = std::numbers::pi;
  const double a = sphere.radius;
  const double volume = 4.0 / 3.0 * pi * a * a * a;
  const double dynamic_viscosity = sphere.fluid_density * sphere.kinematic_viscosity;
  MaxeyRileyCoefficients c;
  c.particle_mass = sphere.particle_density * volume;
  c.fluid_mass = sphere.fluid_density * volume;
  c.effective_mass = c.particle_mass + 0.5 * c.fluid_mass;
  c.drag = 6.0 * pi * dynamic_viscosity * a;
  if (history == BassetHistory::included) {
    c.history = 6.0 * a * a * std::sqrt(pi * sphere.fluid_density * dynamic_viscosity);
    c.history_sqrt_s = c.history * std::sqrt(pi);
  }
  return c;
}

}  // namespace riley::reference

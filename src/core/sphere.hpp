#pragma once
// Volume, mass and moment of inertia of a sphere of radius a: the one place these are written.
#include <numbers>

namespace riley::core {

// V = (4/3) π a³ (m³).
inline constexpr double sphere_volume(double radius) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// m = ρ V (kg): the particle's mass with its density, that of the fluid it displaces with ρ_f.
inline constexpr double sphere_mass(double radius, double density) {
  return sphere_volume(radius) * density;
}

// I = (2/5) m a² (kg m²), about a diameter.
inline constexpr double sphere_moment_of_inertia(double radius, double density) {
  return 0.4 * sphere_mass(radius, density) * radius * radius;
}

}  // namespace riley::core

#include "particles/forces/lift_laws.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "flows/name_table.hpp"
#include "particles/forces/reynolds_numbers.hpp"

namespace riley::particles {

std::string_view shear_lift_law_name(ShearLiftLaw law) {
  return flows::name_of(law, shear_lift_law_names);
}
ShearLiftLaw shear_lift_law_from_name(std::string_view name) {
  return flows::enum_from_name<ShearLiftLaw>(name, shear_lift_law_names, "shear lift law");
}
std::string_view spin_lift_law_name(SpinLiftLaw law) {
  return flows::name_of(law, spin_lift_law_names);
}
SpinLiftLaw spin_lift_law_from_name(std::string_view name) {
  return flows::enum_from_name<SpinLiftLaw>(name, spin_lift_law_names, "spin lift law");
}

Vec3 saffman_lift(const Vec3& slip, const Vec3& vorticity, double radius, double fluid_density,
                  double kinematic_viscosity) {
  const double vorticity_magnitude = vorticity.norm();
  if (vorticity_magnitude == 0) return Vec3::Zero();
  // √(ρ_f μ) = ρ_f √ν
  const double coefficient = saffman_coefficient * radius * radius * fluid_density *
                             std::sqrt(kinematic_viscosity / vorticity_magnitude);
  return coefficient * slip.cross(vorticity);
}

double mei_lift_correction(double re_d, double beta) {
  const double root_beta = std::sqrt(beta);
  if (re_d <= 40.0) {
    return (1.0 - 0.3314 * root_beta) * std::exp(-0.1 * re_d) + 0.3314 * root_beta;
  }
  return 0.0524 * std::sqrt(beta * re_d);
}

Vec3 mei_lift(const Vec3& slip, const Vec3& vorticity, double radius, double fluid_density,
              double kinematic_viscosity) {
  const double slip_speed = slip.norm();
  const double vorticity_magnitude = vorticity.norm();
  if (slip_speed == 0 || vorticity_magnitude == 0) return Vec3::Zero();
  const double re_d = diameter_reynolds_number(radius, slip_speed, kinematic_viscosity);
  const double beta = vorticity_magnitude * radius / slip_speed;  // |ω| d / (2|w|)
  return mei_lift_correction(re_d, beta) *
         saffman_lift(slip, vorticity, radius, fluid_density, kinematic_viscosity);
}

Vec3 shear_lift_force(ShearLiftLaw law, const Vec3& slip, const Vec3& vorticity, double radius,
                      double fluid_density, double kinematic_viscosity) {
  switch (law) {
    case ShearLiftLaw::none:
      return Vec3::Zero();
    case ShearLiftLaw::saffman:
      return saffman_lift(slip, vorticity, radius, fluid_density, kinematic_viscosity);
    case ShearLiftLaw::mei:
      return mei_lift(slip, vorticity, radius, fluid_density, kinematic_viscosity);
  }
  return Vec3::Zero();
}

Vec3 rubinow_keller_lift(const Vec3& slip, const Vec3& particle_angular_velocity,
                         const Vec3& vorticity, double radius, double fluid_density) {
  const Vec3 relative_rotation = particle_angular_velocity - 0.5 * vorticity;
  return std::numbers::pi * radius * radius * radius * fluid_density *
         slip.cross(relative_rotation);
}

Vec3 spin_lift_force(SpinLiftLaw law, const Vec3& slip, const Vec3& particle_angular_velocity,
                     const Vec3& vorticity, double radius, double fluid_density, double) {
  switch (law) {
    case SpinLiftLaw::none:
      return Vec3::Zero();
    case SpinLiftLaw::rubinow_keller:
      return rubinow_keller_lift(slip, particle_angular_velocity, vorticity, radius, fluid_density);
  }
  return Vec3::Zero();
}

}  // namespace riley::particles

#include "particles/forces/hydrodynamic_torque.hpp"

#include <numbers>

#include "flows/name_table.hpp"

namespace riley::particles {

std::string_view torque_law_name(TorqueLaw law) {
  return flows::name_of(law, torque_law_names);
}
TorqueLaw torque_law_from_name(std::string_view name) {
  return flows::enum_from_name<TorqueLaw>(name, torque_law_names, "torque law");
}

LinearTorque rubinow_keller_torque(const Vec3& vorticity, double radius, double dynamic_viscosity) {
  const double coefficient = 8.0 * std::numbers::pi * dynamic_viscosity * radius * radius * radius;
  return {coefficient, 0.5 * coefficient * vorticity};
}

LinearTorque hydrodynamic_torque(TorqueLaw law, const Vec3& vorticity, double radius,
                                 double dynamic_viscosity) {
  switch (law) {
    case TorqueLaw::none:
      return {};
    case TorqueLaw::rubinow_keller:
      return rubinow_keller_torque(vorticity, radius, dynamic_viscosity);
  }
  return {};
}

}  // namespace riley::particles

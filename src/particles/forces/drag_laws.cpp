#include "particles/forces/drag_laws.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "flows/name_table.hpp"

namespace riley::particles {

std::string_view drag_law_name(DragLaw law) {
  return flows::name_of(law, drag_law_names);
}

DragLaw drag_law_from_name(std::string_view name) {
  return flows::enum_from_name<DragLaw>(name, drag_law_names, "drag law");
}

void validate(const ParticleShape& shape) {
  if (!(shape.sphericity > 0.0 && shape.sphericity <= 1.0)) {
    throw core::InputError(
        "", fmt::format("particle sphericity must be in (0, 1] (got {})", shape.sphericity));
  }
  if (!(shape.projected_to_volume_diameter > 0.0) ||
      !std::isfinite(shape.projected_to_volume_diameter)) {
    throw core::InputError(
        "", fmt::format("d_n/d_v must be positive (got {})", shape.projected_to_volume_diameter));
  }
}

}  // namespace riley::particles

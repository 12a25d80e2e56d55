#include "particles/forces/drag_laws.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace riley::particles {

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

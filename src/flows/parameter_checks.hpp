#pragma once
// Checks of flow parameters at construction (the case-file layer checks ranges too; these
// guard the library against being built with a meaningless flow).
#include <cmath>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/vec.hpp"

namespace riley::flows::detail {

inline void require_positive(double value, std::string_view flow, std::string_view parameter) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw core::InputError("", fmt::format("{} flow: {} must be positive and finite (got {})", flow,
                                           parameter, value));
  }
}

inline void require_non_negative(double value, std::string_view flow, std::string_view parameter) {
  if (!(value >= 0) || !std::isfinite(value)) {
    throw core::InputError("", fmt::format("{} flow: {} must be non-negative and finite (got {})",
                                           flow, parameter, value));
  }
}

inline void require_finite(double value, std::string_view flow, std::string_view parameter) {
  if (!std::isfinite(value)) {
    throw core::InputError(
        "", fmt::format("{} flow: {} must be finite (got {})", flow, parameter, value));
  }
}

inline void require_finite(const Vec3& value, std::string_view flow, std::string_view parameter) {
  if (!value.allFinite()) {
    throw core::InputError("", fmt::format("{} flow: {} must be finite (got {}, {}, {})", flow,
                                           parameter, value(0), value(1), value(2)));
  }
}

}  // namespace riley::flows::detail

#pragma once
// Named choices (docs/developer-guide.md: "named choices, never integer codes"): an enum class
// whose values index an array of names. The case-file layer passes the array to
// io::CaseFile::choice() and converts the chosen name back with enum_from_name().
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace riley::flows {

template <class Enum, std::size_t N>
constexpr std::string_view name_of(Enum value, const std::array<std::string_view, N>& names) {
  return names[static_cast<std::size_t>(value)];
}

// The enum value called `name`; an InputError listing the valid names otherwise. `what` names
// the kind of choice in the message ("drag law", "flow").
template <class Enum, std::size_t N>
Enum enum_from_name(std::string_view name, const std::array<std::string_view, N>& names,
                    std::string_view what) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) return static_cast<Enum>(i);
  }
  std::string message =
      "unknown " + std::string(what) + " \"" + std::string(name) + "\"; expected one of:";
  for (std::size_t i = 0; i < N; ++i) message += (i == 0 ? " " : ", ") + std::string(names[i]);
  throw core::InputError("", message);
}

}  // namespace riley::flows

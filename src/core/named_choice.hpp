#pragma once
// Named choices (docs/developer-guide.md: "named choices, never integer codes"): the one helper
// that turns a name of a case file or a command line into a value and back.
//
//   enum class Stabilization { asgs, oss };
//   inline constexpr core::NamedChoices<Stabilization, 2> stabilizations{
//       "stabilization", {"asgs", "oss"}};          // in the order of the enum
//   stabilizations.name(Stabilization::oss)        // "oss"
//   stabilizations.from_name("asgs")               // Stabilization::asgs, InputError otherwise
//   c.choice("fluid.solver.stabilization", Stabilization::asgs, stabilizations)  // io::CaseFile
//
// Models registered by kind (drag laws, flows, ...: core/model_registry.hpp) are chosen the same
// way through their ModelId.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace riley::core {

// "one of "a", "b", "c"" for messages.
template <std::size_t N>
std::string quoted_list(const std::array<std::string_view, N>& names) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) text += ", ";
    text += '"';
    text += names[i];
    text += '"';
  }
  return text;
}

template <class Enum, std::size_t N>
struct NamedChoices {
  std::string_view what;                  // the kind of choice in messages ("drag law")
  std::array<std::string_view, N> names;  // names[i] is the name of Enum(i)

  constexpr std::string_view name(Enum value) const {
    return names[static_cast<std::size_t>(value)];
  }
  constexpr std::optional<Enum> find(std::string_view name) const {
    for (std::size_t i = 0; i < N; ++i) {
      if (names[i] == name) return static_cast<Enum>(i);
    }
    return std::nullopt;
  }
  // The value called `name`; core::InputError (at `where`) listing the names otherwise.
  Enum from_name(std::string_view name, std::string_view where = "") const {
    if (const std::optional<Enum> value = find(name)) return *value;
    throw InputError(std::string(where), "unknown " + std::string(what) + " \"" +
                                             std::string(name) + "\"; expected one of " +
                                             quoted_list(names));
  }
};

}  // namespace riley::core

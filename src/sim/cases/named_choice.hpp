#pragma once
// Reading a named choice into an enum whose values index an array of names (the convention of
// flows/name_table.hpp and the force-law tables).
#include <array>
#include <cstddef>
#include <string_view>

#include "io/case_file.hpp"

namespace riley::sim {

template <class Enum, std::size_t N>
Enum read_choice(io::CaseFile& c, std::string_view key, Enum fallback,
                 const std::array<std::string_view, N>& names) {
  const std::string name = c.choice(key, names[static_cast<std::size_t>(fallback)], names);
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) return static_cast<Enum>(i);
  }
  return fallback;  // unreachable: choice() accepted only the names
}

}  // namespace riley::sim

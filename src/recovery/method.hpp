#pragma once
// The derivative-recovery methods of thesis §4.4.1, registered by name in one table.
#include <span>
#include <string_view>

#include "core/named_choice.hpp"

namespace riley::recovery {

enum class Method {
  standard,  // volume-weighted average of element gradients ≡ lumped L² projection (Eq. 4.71–4.75)
  l2,        // consistent L² projection onto P1 (Eq. 4.68–4.70), solved with CG
  ppr,       // Zhang & Naga (2005) polynomial preserving recovery, clouds by Algorithm 4
  ffc        // Pouliot et al. (2013) edge-based recovery, stabilized (Eq. 4.85–4.90)
};

inline constexpr core::NamedChoices<Method, 4> method_names{"recovery method",
                                                            {"standard", "l2", "ppr", "ffc"}};

struct MethodInfo {
  Method method;
  std::string_view name;  // the name in case files and on the command line
  std::string_view description;
};

// The table of methods (one line per method).
std::span<const MethodInfo> recovery_methods();

std::string_view to_string(Method method);

// The method of the given name; throws core::InputError(where, ...) listing the known names.
Method parse_method(std::string_view name, std::string_view where = "recovery method");

}  // namespace riley::recovery

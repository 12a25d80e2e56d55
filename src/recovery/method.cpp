#include "recovery/method.hpp"

#include <array>
#include <string>

#include "core/error.hpp"

namespace riley::recovery {
namespace {

constexpr std::array<MethodInfo, 4> table = {{
    {Method::standard, "standard",
     "volume-weighted nodal average of element gradients (lumped L2 projection)"},
    {Method::l2, "l2", "consistent L2 projection of the element gradients (mass-matrix solve, CG)"},
    {Method::ppr, "ppr",
     "Zhang-Naga polynomial preserving recovery: quadratic least-squares fit on node clouds"},
    {Method::ffc, "ffc",
     "Pouliot et al. edge-based recovery (directional derivatives along edges), stabilized"},
}};

}  // namespace

std::span<const MethodInfo> recovery_methods() {
  return table;
}

std::string_view to_string(Method method) {
  for (const MethodInfo& info : table) {
    if (info.method == method) return info.name;
  }
  return "unknown";
}

Method parse_method(std::string_view name, std::string_view where) {
  std::string known;
  for (const MethodInfo& info : table) {
    if (info.name == name) return info.method;
    known += (known.empty() ? "\"" : ", \"") + std::string(info.name) + "\"";
  }
  throw core::InputError(std::string(where), "unknown recovery method \"" + std::string(name) +
                                                 "\" (expected one of " + known + ")");
}

}  // namespace riley::recovery

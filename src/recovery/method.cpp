#include "recovery/method.hpp"

#include <array>
#include <string>

#include "core/error.hpp"

namespace riley::recovery {
namespace {

// In the order of Method and method_names.
constexpr std::array<MethodInfo, 4> table = {{
    {Method::standard, method_names.name(Method::standard),
     "volume-weighted nodal average of element gradients (lumped L2 projection)"},
    {Method::l2, method_names.name(Method::l2),
     "consistent L2 projection of the element gradients (mass-matrix solve, CG)"},
    {Method::ppr, method_names.name(Method::ppr),
     "Zhang-Naga polynomial preserving recovery: quadratic least-squares fit on node clouds"},
    {Method::ffc, method_names.name(Method::ffc),
     "Pouliot et al. edge-based recovery (directional derivatives along edges), stabilized"},
}};

}  // namespace

std::span<const MethodInfo> recovery_methods() {
  return table;
}

std::string_view to_string(Method method) {
  return method_names.name(method);
}

Method parse_method(std::string_view name, std::string_view where) {
  return method_names.from_name(name, where);
}

}  // namespace riley::recovery

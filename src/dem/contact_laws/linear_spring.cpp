#include "dem/contact_laws/linear_spring.hpp"

#include "dem/contact_laws/contact_law_registry.hpp"

namespace riley::dem {

namespace {
const core::NumberKey normal_stiffness_key{
    "dem.normal_stiffness", core::required, core::NumberRule::positive(), "N/m",
    "k_n of the linear law (read only for contact = \"linear\")"};
const core::NumberKey stiffness_ratio_key{
    "dem.tangential_stiffness_ratio", ContactSettings{}.tangential_stiffness_ratio,
    core::NumberRule::positive(), "",
    "κ = k_t / k_n of the linear law, 2/7 by default (read only for contact = \"linear\")"};
}  // namespace

std::vector<core::KeySpec> LinearSpring::parameter_keys() {
  return {normal_stiffness_key.spec(), stiffness_ratio_key.spec()};
}

void LinearSpring::read_parameters(core::CaseReader& c, ContactSettings& s) {
  s.normal_stiffness = c.get(normal_stiffness_key);
  s.tangential_stiffness_ratio = c.get(stiffness_ratio_key);
}

}  // namespace riley::dem

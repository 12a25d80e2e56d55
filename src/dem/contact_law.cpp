#include "dem/contact_law.hpp"

#include <cmath>

#include <fmt/format.h>

#include <string>

#include "core/error.hpp"

namespace riley::dem {

PairCoefficients pair_coefficients(const ContactSettings& settings, const Material& a,
                                   const Material& b, const PairProperties& pair) {
  PairCoefficients c;
  c.law = settings.law;
  c.effective_modulus = effective_young_modulus(a, b);
  c.effective_shear_modulus = effective_shear_modulus(a, b);
  c.normal_stiffness = settings.normal_stiffness;
  c.tangential_stiffness = settings.tangential_stiffness_ratio * settings.normal_stiffness;
  c.normal_damping =
      damping_for_restitution(contact_law_info(settings.law).normal, pair.restitution);
  c.tangential_damping = settings.tangential_damping ? c.normal_damping : 0.0;
  c.stiffness_ratio_root = settings.law.visit(
      [&](auto law) { return decltype(law)::stiffness_ratio_root(c, settings); });
  c.friction = pair.friction;
  c.rolling_friction = pair.rolling_friction;
  c.restitution = pair.restitution;
  return c;
}

}  // namespace riley::dem

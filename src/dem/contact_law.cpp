#include "dem/contact_law.hpp"

#include <cmath>

#include <fmt/format.h>

#include <string>

#include "core/error.hpp"

namespace riley::dem {

std::string_view contact_law_name(ContactLaw law) {
  return contact_law_names[static_cast<std::size_t>(law)];
}

ContactLaw contact_law_from_name(std::string_view name) {
  for (std::size_t i = 0; i < contact_law_names.size(); ++i) {
    if (contact_law_names[i] == name) return static_cast<ContactLaw>(i);
  }
  throw core::InputError("dem.contact", fmt::format("unknown contact law '{}' (known: {})", name,
                                                    fmt::join(contact_law_names, ", ")));
}

PairCoefficients pair_coefficients(const ContactSettings& settings, const Material& a,
                                   const Material& b, const PairProperties& pair) {
  PairCoefficients c;
  c.law = settings.law;
  c.effective_modulus = effective_young_modulus(a, b);
  c.effective_shear_modulus = effective_shear_modulus(a, b);
  c.normal_stiffness = settings.normal_stiffness;
  c.tangential_stiffness = settings.tangential_stiffness_ratio * settings.normal_stiffness;
  const NormalLaw normal =
      settings.law == ContactLaw::hertz_mindlin ? NormalLaw::hertz : NormalLaw::linear;
  c.normal_damping = damping_for_restitution(normal, pair.restitution);
  c.tangential_damping = settings.tangential_damping ? c.normal_damping : 0.0;
  if (settings.law == ContactLaw::hertz_mindlin) {
    c.stiffness_ratio_root = c.effective_modulus > 0
                                 ? std::sqrt(4 * c.effective_shear_modulus / c.effective_modulus)
                                 : 0.0;
  } else {
    c.stiffness_ratio_root = std::sqrt(settings.tangential_stiffness_ratio);
  }
  c.friction = pair.friction;
  c.rolling_friction = pair.rolling_friction;
  c.restitution = pair.restitution;
  return c;
}

}  // namespace riley::dem

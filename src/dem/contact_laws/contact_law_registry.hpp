#pragma once
// The DEM contact laws by name (dem.contact = "hertz_mindlin"), one registration line per law
// (each law is a file of dem/contact_laws/; contact_law_info.hpp says how to add one).
#include "core/model_registry.hpp"
#include "dem/contact_laws/contact_law_info.hpp"
#include "dem/contact_laws/hertz_mindlin.hpp"
#include "dem/contact_laws/linear_spring.hpp"

namespace riley::dem {

using ContactLaws = core::ModelList<HertzMindlin,  // the default
                                    LinearSpring>;
using ContactLaw = core::ModelId<ContactLaws>;

inline const ContactLawInfo& contact_law_info(ContactLaw law) {
  return law.visit([](auto model) -> const ContactLawInfo& { return decltype(model)::info; });
}

// Settings of a contact law that are not material properties.
struct ContactSettings {
  ContactLaw law;                  // Hertz–Mindlin
  bool tangential_damping = true;  // γ_t = γ_n (Tsuji et al. 1992); false: γ_t = 0
  double normal_stiffness = 1e5;   // k_n of the linear law (N/m)
  double tangential_stiffness_ratio = 2.0 / 7.0;  // κ = k_t/k_n of the linear law
};

}  // namespace riley::dem

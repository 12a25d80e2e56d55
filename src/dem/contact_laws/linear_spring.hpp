#pragma once
// The linear spring–dashpot of Cundall & Strack (1979): F_el = k_n δ, k_t = κ k_n constant (case
// keys dem.normal_stiffness and dem.tangential_stiffness_ratio). The normal spring stores
// ½ k_n δ² = ½ F_el δ; the contact lasts the same at every impact speed.
#include <cmath>
#include <vector>

#include "core/case_keys.hpp"
#include "core/case_reader.hpp"
#include "dem/contact_laws/contact_law_info.hpp"
#include "dem/hertz_theory.hpp"

namespace riley::dem {

struct ContactSettings;

struct LinearSpring {
  static constexpr ContactLawInfo info{
      "linear",
      "linear spring–dashpot (Cundall & Strack 1979) with damping from the restitution, "
      "tangential spring κ k_n with Coulomb limit and history",
      NormalLaw::linear};

  // dem.normal_stiffness (required) and dem.tangential_stiffness_ratio (linear_spring.cpp).
  static std::vector<core::KeySpec> parameter_keys();
  static void read_parameters(core::CaseReader& c, ContactSettings& s);

  template <class Pair>
  static ContactStiffness stiffness(const Pair& c, double, double overlap) {
    return {c.normal_stiffness * overlap, c.normal_stiffness, c.tangential_stiffness, 0.5};
  }
  template <class Pair, class Settings>
  static double stiffness_ratio_root(const Pair&, const Settings& s) {
    return std::sqrt(s.tangential_stiffness_ratio);
  }
  template <class Pair>
  static double contact_duration(const Pair& c, double, double effective_mass, double) {
    return linear_contact_duration(c.normal_stiffness, effective_mass, c.normal_damping);
  }
};

}  // namespace riley::dem

#pragma once
// Hertz–Mindlin (thesis §A.1.1; Thornton, Cummins & Cleary 2013): the Hertz (1882) normal force
// F_el = (4/3) E* √R* δ^{3/2} with k_n = dF_el/dδ = 2 E* a, a = √(R* δ) the contact radius, and
// the tangential spring of Mindlin (1949), k_t = 8 G* a. The normal spring stores
// (8/15) E* √R* δ^{5/2} = (2/5) F_el δ.
#include <cmath>
#include <vector>

#include "core/case_keys.hpp"
#include "core/case_reader.hpp"
#include "dem/contact_laws/contact_law_info.hpp"
#include "dem/hertz_theory.hpp"

namespace riley::dem {

struct ContactSettings;

struct HertzMindlin {
  static constexpr ContactLawInfo info{
      "hertz_mindlin",
      "Hertz normal force with damping set from the restitution, Mindlin–Deresiewicz tangential "
      "spring with Coulomb limit and history (Thornton, Cummins & Cleary 2013)",
      NormalLaw::hertz};

  // No parameters of its own: the materials' E and ν.
  static std::vector<core::KeySpec> parameter_keys() { return {}; }
  static void read_parameters(core::CaseReader&, ContactSettings&) {}

  template <class Pair>
  static ContactStiffness stiffness(const Pair& c, double effective_radius, double overlap) {
    const double a = std::sqrt(effective_radius * overlap);  // contact radius
    return {4.0 / 3.0 * c.effective_modulus * a * overlap, 2.0 * c.effective_modulus * a,
            8.0 * c.effective_shear_modulus * a, 0.4};
  }
  // √(k_t/k_n) = √(4 G*/E*), the same at every overlap.
  template <class Pair, class Settings>
  static double stiffness_ratio_root(const Pair& c, const Settings&) {
    return c.effective_modulus > 0 ? std::sqrt(4 * c.effective_shear_modulus / c.effective_modulus)
                                   : 0.0;
  }
  template <class Pair>
  static double contact_duration(const Pair& c, double effective_radius, double effective_mass,
                                 double impact_speed) {
    return hertz_impact(c.effective_modulus, effective_radius, effective_mass, impact_speed)
        .contact_duration;
  }
};

}  // namespace riley::dem

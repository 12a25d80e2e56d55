#pragma once
// What every DEM contact law declares (dem/contact_laws/contact_law_registry.hpp is the
// registry; dem/contact_law.hpp evaluates a contact with it). A law gives the elastic normal force
// and the normal and tangential spring stiffnesses at an overlap; the damping (set from the
// restitution), the tangential history, the Coulomb slider and the rolling resistance are common
// to all laws.
//
// A law is a struct in its own file under dem/contact_laws/:
//   struct MyLaw {
//     static constexpr ContactLawInfo info{"my_law", "Author (year): ...", NormalLaw::...};
//     // its case parameters (core/case_keys.hpp), read into ContactSettings:
//     static std::vector<core::KeySpec> parameter_keys();
//     static void read_parameters(core::CaseReader& c, ContactSettings& s);
//     // F_el, k_n, k_t at the overlap δ of a pair (R* its effective radius):
//     template <class Pair> static ContactStiffness stiffness(const Pair& c, double R, double δ);
//     // √(k_t/k_n) (a constant of the pair) and the contact duration at an impact speed:
//     template <class Pair, class Settings>
//     static double stiffness_ratio_root(const Pair& c, const Settings& s);
//     template <class Pair> static double contact_duration(const Pair& c, double R, double m,
//                                                          double speed);
//   };
// plus its line in ContactLaws.
#include <string_view>

#include "dem/restitution_damping.hpp"

namespace riley::dem {

struct ContactLawInfo {
  std::string_view name;  // in case files: dem.contact = "name"
  std::string_view doc;   // one line
  NormalLaw normal;       // the elastic law the damping is set for (restitution_damping.hpp)
};

// The springs of a contact at one overlap.
struct ContactStiffness {
  double elastic_force;          // F_el (N)
  double normal;                 // k_n = dF_el/dδ (N/m), for the normal damping √(m* k_n)
  double tangential;             // k_t (N/m)
  double elastic_energy_factor;  // the normal spring's energy is this × F_el δ (J)
};

}  // namespace riley::dem

#pragma once
// The lift laws by name: shear lift (forces.lift) and spin lift (forces.spin_lift), one
// registration line per law (each law is a file of particles/forces/lift/, which documents how to
// add one).
#include "core/model_registry.hpp"
#include "particles/forces/lift/lift_law.hpp"
#include "particles/forces/lift/mei.hpp"
#include "particles/forces/lift/no_lift.hpp"
#include "particles/forces/lift/rubinow_keller.hpp"
#include "particles/forces/lift/saffman.hpp"

namespace riley::particles {

using ShearLiftLaws = core::ModelList<NoLift,  // the default
                                      SaffmanLift, MeiLift>;
using SpinLiftLaws = core::ModelList<NoLift,  // the default
                                     RubinowKellerLift>;
using ShearLiftLaw = core::ModelId<ShearLiftLaws>;
using SpinLiftLaw = core::ModelId<SpinLiftLaws>;

template <class Id>
const LiftLawInfo& lift_law_info(Id law) {
  return law.visit([](auto model) -> const LiftLawInfo& { return decltype(model)::info; });
}

// The force of the chosen law (zero for none), N.
template <class Id>
Vec3 lift_force(Id law, const LiftInput& in) {
  return law.visit([&](auto model) { return decltype(model)::force(in); });
}

}  // namespace riley::particles

#pragma once
// The hydrodynamic torque laws by name (forces.torque), one registration line per law (each law
// is a file of particles/forces/torque/, which documents how to add one).
#include "core/model_registry.hpp"
#include "particles/forces/torque/no_torque.hpp"
#include "particles/forces/torque/rubinow_keller.hpp"
#include "particles/forces/torque/torque_law.hpp"

namespace riley::particles {

using TorqueLaws = core::ModelList<NoTorque,  // the default
                                   RubinowKellerTorque>;
using TorqueLaw = core::ModelId<TorqueLaws>;

inline const TorqueLawInfo& torque_law_info(TorqueLaw law) {
  return law.visit([](auto model) -> const TorqueLawInfo& { return decltype(model)::info; });
}

// The torque law chosen (zero for none).
inline LinearTorque hydrodynamic_torque(TorqueLaw law, const Vec3& vorticity, double radius,
                                        double dynamic_viscosity) {
  return law.visit(
      [&](auto model) { return decltype(model)::torque(vorticity, radius, dynamic_viscosity); });
}

}  // namespace riley::particles

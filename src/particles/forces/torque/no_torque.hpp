#pragma once
#include "particles/forces/torque/torque_law.hpp"

namespace riley::particles {

// No hydrodynamic torque, and no rotation tracked without contacts (the default).
struct NoTorque {
  static constexpr TorqueLawInfo info{"none", "no hydrodynamic torque (rotation not tracked)"};
  static LinearTorque torque(const Vec3&, double, double) { return {}; }
};

}  // namespace riley::particles

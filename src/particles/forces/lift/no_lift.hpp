#pragma once
#include "particles/forces/lift/lift_law.hpp"

namespace riley::particles {

// No lift force (the default of forces.lift and forces.spin_lift).
struct NoLift {
  static constexpr LiftLawInfo info{"none", "no lift force", LiftTheory::none};
  static Vec3 force(const LiftInput&) { return Vec3::Zero(); }
};

}  // namespace riley::particles

#pragma once
#include "particles/forces/drag/drag_law.hpp"

namespace riley::particles {

// Stokes (1851): f = 1, C_D = 24 / Re_d; creeping flow, Re_d ≪ 1.
struct StokesDrag {
  static constexpr DragLawInfo info{"stokes", "Stokes (1851), creeping flow: f = 1, C_D = 24/Re_d",
                                    1.0};
  static double correction(double, const ParticleShape&) { return 1.0; }
};

}  // namespace riley::particles

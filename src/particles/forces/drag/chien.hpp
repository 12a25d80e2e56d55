#pragma once
#include <cmath>

#include "particles/forces/drag/drag_law.hpp"

namespace riley::particles {

// Chien (1994), 0.2 ≤ ψ ≤ 1, Re_d < 5000: C_D = 30/Re_d + 67.289 exp(−5.03 ψ).
// No Stokes limit: f → 1.25 as Re_d → 0 (for any ψ).
struct ChienDrag {
  static constexpr DragLawInfo info{
      "chien",
      "Chien (1994), particles of sphericity 0.2 ≤ ψ ≤ 1 (particles.sphericity): 30/Re_d + "
      "67.289 exp(−5.03 ψ), Re_d < 5000",
      5000, true};
  static double correction(double re_d, const ParticleShape& shape) {
    return 1.25 + 67.289 * std::exp(-5.03 * shape.sphericity) * re_d / 24.0;
  }
};

}  // namespace riley::particles

#pragma once
#include "particles/forces/drag/drag_law.hpp"

#include <cmath>

namespace riley::particles {

// Haider & Levenspiel (1989), their fit for spheres, Re_d < 2.6e5:
// C_D = (24/Re_d)(1 + 0.1806 Re_d^0.6459) + 0.4251 / (1 + 6880.95/Re_d).
struct HaiderLevenspielDrag {
  static constexpr DragLawInfo info{
      "haider_levenspiel",
      "Haider & Levenspiel (1989), sphere: (24/Re_d)(1 + 0.1806 Re_d^0.6459) + 0.4251/(1 + "
      "6880.95/Re_d)",
      2.6e5};
  static double correction(double re_d, const ParticleShape&) {
    return 1.0 + 0.1806 * std::pow(re_d, 0.6459) + 0.4251 * re_d * re_d / (24.0 * (re_d + 6880.95));
  }
};

}  // namespace riley::particles

#pragma once
#include <cmath>

#include "particles/forces/drag/drag_law.hpp"

namespace riley::particles {

// Schiller & Naumann (1933), sphere: C_D = (24/Re_d)(1 + 0.15 Re_d^0.687) for Re_d ≤ 1000 and
// C_D = 0.44 above (Newton regime, as in Clift, Grace & Weber 1978). The two branches do not
// meet: f jumps by +0.39 % at Re_d = 1000 (18.2620 → 18.3333). Valid to Re_d ≈ 2e5 with the
// Newton branch.
struct SchillerNaumannDrag {
  static constexpr DragLawInfo info{
      "schiller_naumann",
      "Schiller & Naumann (1933), sphere: (24/Re_d)(1 + 0.15 Re_d^0.687), 0.44 above Re_d = 1000",
      2e5};
  static double correction(double re_d, const ParticleShape&) {
    return re_d <= 1000.0 ? 1.0 + 0.15 * std::pow(re_d, 0.687) : 0.44 * re_d / 24.0;
  }
};

}  // namespace riley::particles

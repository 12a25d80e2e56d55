#pragma once
#include <cmath>

#include "particles/forces/drag/drag_law.hpp"

namespace riley::particles {

// Ganser (1993) shape factors: Stokes K1 = [d_n/(3 d_v) + (2/3) ψ^(-1/2)]^(-1) (without the wall
// term), Newton K2 = 10^(1.8148 (−log10 ψ)^0.5743). K1 = K2 = 1 for a sphere.
inline double ganser_stokes_shape_factor(const ParticleShape& shape) {
  return 1.0 /
         (shape.projected_to_volume_diameter / 3.0 + 2.0 / (3.0 * std::sqrt(shape.sphericity)));
}
inline double ganser_newton_shape_factor(const ParticleShape& shape) {
  return std::pow(10.0, 1.8148 * std::pow(-std::log10(shape.sphericity), 0.5743));
}

// Ganser (1993), Eq. 18, in the generalized Reynolds number Re* = Re_d K1 K2:
// C_D / K2 = (24/Re*)(1 + 0.1118 Re*^0.6567) + 0.4305 / (1 + 3305/Re*). Re* < 1e5 (Re_d for a
// sphere). Stokes limit: f → 1/K1 (1 for a sphere).
struct GanserDrag {
  static constexpr DragLawInfo info{
      "ganser",
      "Ganser (1993), isometric nonspherical particles of sphericity ψ (particles.sphericity), "
      "Re* = Re_d K1 K2 < 1e5",
      1e5, true};
  static double correction(double re_d, const ParticleShape& shape) {
    const double k1 = ganser_stokes_shape_factor(shape);
    const double k2 = ganser_newton_shape_factor(shape);
    const double re_star = re_d * k1 * k2;
    return (1.0 + 0.1118 * std::pow(re_star, 0.6567)) / k1 +
           0.4305 * k2 * re_d * re_star / (24.0 * (re_star + 3305.0));
  }
};

}  // namespace riley::particles

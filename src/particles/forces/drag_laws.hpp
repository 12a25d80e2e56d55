#pragma once
// Steady drag correlations, written as the correction to Stokes drag
//
//   f(Re_d) = C_D Re_d / 24,   so that   F_D = 6π μ a f(Re_d) (u − v)
//
// (the thesis Eq. 4.8, F_D = ½ ρ_f π a² C_D |w| w, is the same force). Every correlation here
// takes the DIAMETER-based Reynolds number Re_d = 2 a |u − v| / ν (NOTES.md). f is finite at
// Re_d = 0, which C_D = 24 f / Re_d is not.
#include <array>
#include <cmath>
#include <string_view>

namespace riley::particles {

enum class DragLaw { stokes, schiller_naumann, haider_levenspiel, ganser, chien };
inline constexpr std::array<std::string_view, 5> drag_law_names = {
    "stokes", "schiller_naumann", "haider_levenspiel", "ganser", "chien"};

std::string_view drag_law_name(DragLaw law);
DragLaw drag_law_from_name(std::string_view name);  // core::InputError listing the names otherwise

// Shape of a nonspherical particle, for the laws that use it (ganser, chien); a sphere by
// default. The particle's size is its volume-equivalent radius a everywhere.
struct ParticleShape {
  double sphericity = 1.0;  // ψ = (area of the volume-equivalent sphere) / (particle area), (0, 1]
  // d_n / d_v: diameter of the circle of the particle's projected area over the
  // volume-equivalent diameter (Ganser 1993); 1 for isometric particles.
  double projected_to_volume_diameter = 1.0;
};
void validate(const ParticleShape& shape);  // core::InputError if out of range

struct DragModel {
  DragLaw law = DragLaw::stokes;
  ParticleShape shape;
};

// Stokes (1851): f = 1, C_D = 24 / Re_d.
inline double stokes_drag_correction(double) {
  return 1.0;
}

// Schiller & Naumann (1933), sphere: C_D = (24/Re_d)(1 + 0.15 Re_d^0.687) for Re_d ≤ 1000 and
// C_D = 0.44 above (Newton regime, as in Clift, Grace & Weber 1978). The two branches do not
// meet: f jumps by +0.39 % at Re_d = 1000 (18.2620 → 18.3333).
inline double schiller_naumann_drag_correction(double re_d) {
  return re_d <= 1000.0 ? 1.0 + 0.15 * std::pow(re_d, 0.687) : 0.44 * re_d / 24.0;
}

// Haider & Levenspiel (1989), their fit for spheres, Re_d < 2.6e5:
// C_D = (24/Re_d)(1 + 0.1806 Re_d^0.6459) + 0.4251 / (1 + 6880.95/Re_d).
inline double haider_levenspiel_drag_correction(double re_d) {
  return 1.0 + 0.1806 * std::pow(re_d, 0.6459) + 0.4251 * re_d * re_d / (24.0 * (re_d + 6880.95));
}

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
// C_D / K2 = (24/Re*)(1 + 0.1118 Re*^0.6567) + 0.4305 / (1 + 3305/Re*). Re* < 1e5.
// Stokes limit: f → 1/K1 (1 for a sphere).
inline double ganser_drag_correction(double re_d, const ParticleShape& shape) {
  const double k1 = ganser_stokes_shape_factor(shape);
  const double k2 = ganser_newton_shape_factor(shape);
  const double re_star = re_d * k1 * k2;
  return (1.0 + 0.1118 * std::pow(re_star, 0.6567)) / k1 +
         0.4305 * k2 * re_d * re_star / (24.0 * (re_star + 3305.0));
}

// Chien (1994), 0.2 ≤ ψ ≤ 1, Re_d < 5000: C_D = 30/Re_d + 67.289 exp(−5.03 ψ).
// No Stokes limit: f → 1.25 as Re_d → 0 (for any ψ).
inline double chien_drag_correction(double re_d, const ParticleShape& shape) {
  return 1.25 + 67.289 * std::exp(-5.03 * shape.sphericity) * re_d / 24.0;
}

// f(Re_d) of the chosen law.
inline double drag_correction(const DragModel& model, double re_d) {
  switch (model.law) {
    case DragLaw::stokes:
      return stokes_drag_correction(re_d);
    case DragLaw::schiller_naumann:
      return schiller_naumann_drag_correction(re_d);
    case DragLaw::haider_levenspiel:
      return haider_levenspiel_drag_correction(re_d);
    case DragLaw::ganser:
      return ganser_drag_correction(re_d, model.shape);
    case DragLaw::chien:
      return chien_drag_correction(re_d, model.shape);
  }
  return 1.0;
}

// f(Re_d) of `law` for an isometric particle of sphericity ψ (d_n = d_v; a sphere by default).
inline double drag_correction(DragLaw law, double re_d, double sphericity = 1.0) {
  return drag_correction(DragModel{law, ParticleShape{sphericity, 1.0}}, re_d);
}

// C_D(Re_d) = 24 f(Re_d) / Re_d (Re_d > 0).
inline double drag_coefficient(const DragModel& model, double re_d) {
  return 24.0 * drag_correction(model, re_d) / re_d;
}

}  // namespace riley::particles

#include "particles/drag_time_scale.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "particles/forces/reynolds_numbers.hpp"
#include "particles/forces/terminal_velocity.hpp"

namespace riley::particles {

double drag_time_scale(const ForceModel& forces, const FluidProperties& fluid, double radius,
                       double density, double slip_speed, double fluid_fraction) {
  const DragModel drag{forces.drag, ParticleShape{forces.sphericity, 1.0}};
  const double re = diameter_reynolds_number(radius, slip_speed, fluid.kinematic_viscosity);
  // d(f Re)/dRe by a central difference (one-sided at Re = 0); every law is smooth for Re > 0.
  const double step = 1e-4 * std::max(re, 1.0);
  const double low = std::max(re - step, 0.0), high = re + step;
  const double slope =
      (drag_correction(drag, high, fluid_fraction) * high -
       drag_correction(drag, low, fluid_fraction) * low) /
      (high - low);
  // The mass the drag accelerates: m_p, plus m_f/2 with the added mass on the left (Eq. 3.56).
  const double mass_density = density + (forces.added_mass ? 0.5 * fluid.density : 0.0);
  const double stokes_time =
      mass_density * 2.0 * radius * radius / (9.0 * fluid.dynamic_viscosity());
  return stokes_time / std::max(slope, 1e-300);
}

double expected_slip_speed(const ForceModel& forces, const FluidProperties& fluid, double radius,
                           double density, double release_slip) {
  const double g = forces.gravity.norm();
  double settling = 0;
  if (g > 0) {
    SettlingProblem p;
    p.drag = DragModel{forces.drag, ParticleShape{forces.sphericity, 1.0}};
    p.particle_radius = radius;
    // Without buoyancy the weight is m_p g, the buoyant weight of a particle ρ_f denser.
    p.particle_density = forces.buoyancy ? density : density + fluid.density;
    p.fluid_density = fluid.density;
    p.kinematic_viscosity = fluid.kinematic_viscosity;
    p.gravity = g;
    settling = std::abs(terminal_velocity(p));
  }
  return std::max(std::abs(release_slip), settling);
}

ReleaseDragLimit release_drag_limit(const MreModel& model, const Release& release,
                                    double flow_speed, double fluid_fraction) {
  const double release_slip =
      release.velocity_of_fluid ? 0.0 : release.velocity.norm() + flow_speed;
  ReleaseDragLimit limit;
  limit.time_scale = std::numeric_limits<double>::infinity();
  auto consider = [&](double a) {
    const double w =
        expected_slip_speed(model.forces, model.fluid, a, release.density, release_slip);
    // The slip of a lone particle: in a suspension it is smaller, and τ_D no shorter.
    const double t =
        drag_time_scale(model.forces, model.fluid, a, release.density, w, fluid_fraction);
    if (t < limit.time_scale) limit = {t, w, a};
  };
  if (release.radii.empty()) {
    consider(release.radius);
  } else {
    consider(*std::min_element(release.radii.begin(), release.radii.end()));
    consider(*std::max_element(release.radii.begin(), release.radii.end()));
  }
  return limit;
}

}  // namespace riley::particles

#include "validity/case_numbers.hpp"

#include <algorithm>
#include <cmath>

#include "validity/brownian_motion.hpp"
#include "validity/collision_stokes_number.hpp"
#include "validity/conventions.hpp"
#include "validity/dimensionless_numbers.hpp"
#include "validity/rarefaction.hpp"

namespace riley::validity {
namespace {

SlipEstimate estimate_slip(const Input& in, double rho, double stokes) {
  SlipEstimate s;
  s.flow_driven = flow_driven_slip(rho, stokes, in.flow.velocity);
  if (in.terminal_velocity) {
    s.settling = *in.terminal_velocity;
  } else if (in.gravity > 0) {
    s.settling =
        stokes_settling_velocity(rho, in.gravity, in.particle.radius, in.fluid.kinematic_viscosity);
  }
  if (in.slip_velocity) {
    s.used = *in.slip_velocity;
    s.source = "given";
  } else if (s.settling > s.flow_driven) {
    s.used = s.settling;
    s.source = in.terminal_velocity ? "settling, case drag law" : "settling, Stokes, Eq. 2.76";
  } else {
    s.used = s.flow_driven;
    s.source = stokes >= 1 ? "flow-driven, Eq. 2.97" : "flow-driven, Eq. 2.89";
  }
  return s;
}

}  // namespace

CaseNumbers compute_case_numbers(const Input& in) {
  CaseNumbers n;
  const double a = in.particle.radius;
  const double nu = in.fluid.kinematic_viscosity;
  const double U = in.flow.velocity;
  const double L = in.flow.length;
  const double T = in.flow.time;

  n.rho = relative_density(in.particle.density, in.fluid.density);
  n.response_time = response_time(a, n.rho, nu);
  n.viscous_time = viscous_time(a, nu);
  n.stokes = stokes_number(n.response_time, T);
  n.flow_reynolds = flow_reynolds_number(U, L, nu);
  n.froude = froude_number(U, L, in.gravity);
  n.radius_ratio = a / L;
  n.local_reynolds = local_flow_reynolds_number(a, U, L, nu);

  n.slip = estimate_slip(in, n.rho, n.stokes);
  n.particle_reynolds = particle_reynolds_number(a, n.slip.used, nu);
  n.unsteady_reynolds =
      n.particle_reynolds * n.particle_reynolds * (2.0 * n.rho + 1.0) / 9.0;  // Eq. (2.13)

  // Shear rate and particle spin of the order of the velocity gradient U/L (thesis Eq. 2.3 and
  // Maxey's argument before Eq. 2.20).
  n.shear_rate = U / L;
  n.shear_reynolds = shear_reynolds_number(a, n.shear_rate, nu);
  n.rotation_reynolds = rotation_reynolds_number(a, n.shear_rate, nu);
  n.rotational_stokes = rotational_stokes_number(a, n.rho, nu, T);

  double drag_ratio = 1.0;
  if (in.fluid.is_gas && in.fluid.mean_free_path) {
    n.knudsen = knudsen_number(*in.fluid.mean_free_path, a);
    n.inverse_slip = inverse_slip_coefficient(*n.knudsen, typical_accommodation);
    drag_ratio = slip_drag_ratio(*n.inverse_slip);
  }

  n.temperature_assumed = !in.fluid.temperature.has_value();
  n.temperature = in.fluid.temperature.value_or(room_temperature);
  const BrownianParticle brownian{a, n.rho, in.fluid.density, nu, n.temperature, drag_ratio};
  n.diffusivity = brownian_diffusivity(brownian);
  n.schmidt = schmidt_number(brownian);
  if (n.slip.settling > 0) n.settling_peclet = settling_peclet_number(brownian, n.slip.settling);
  // The inertial drift of Eq. (2.74) over the flow time T (Eq. 2.77–2.78).
  if (n.slip.flow_driven > 0 && std::isfinite(T)) {
    n.brownian_drift = brownian_to_drift_ratio(brownian, n.slip.flow_driven, T);
  }

  if (in.particle.count && in.domain_volume) {
    n.solid_fraction = solid_fraction(*in.particle.count, a, *in.domain_volume);
  }
  n.kolmogorov_length = in.flow.kolmogorov_length.value_or(L);
  n.settling = settling_coefficient(n.stokes, a / n.kolmogorov_length);
  n.integral_length = in.flow.integral_length.value_or(L);
  n.integral_stokes = stokes_number(n.response_time, in.flow.integral_time.value_or(T));
  if (n.solid_fraction) {
    const double settling = settling_collision_stokes_number(in.gravity, a, nu, *n.solid_fraction,
                                                             n.rho, in.particle.size_spread);
    const double turbulent = turbulent_collision_stokes_number(
        *n.solid_fraction, n.stokes, n.integral_stokes, n.integral_length, a);
    n.collision_stokes = collision_stokes_number(settling, turbulent);
  }

  n.sizes = table_2_4(choose_regime(n.rho, n.stokes), n.rho, n.stokes);
  n.shear_lift = shear_lift_to_drag(n.shear_reynolds);
  n.spin_lift = spin_lift_to_drag(n.rotation_reynolds);
  n.taylor_microscale = in.flow.taylor_microscale.value_or(L);
  n.faxen = faxen_importance(a, U, L, n.slip.used, n.taylor_microscale);
  return n;
}

}  // namespace riley::validity

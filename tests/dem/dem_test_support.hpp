#pragma once
// Helpers for the DEM tests: a single impact of a sphere on a plane wall or on another sphere,
// run with the velocity-Verlet integrator or with the Adams–Bashforth particle engine, and the
// quantities measured from it (restitution, contact duration, peak force, rebound velocities).
#include <cmath>
#include <memory>
#include <numbers>

#include "dem/contact_model.hpp"
#include "dem/velocity_verlet.hpp"
#include "flows/uniform_flow.hpp"
#include "particles/mre_integrator.hpp"

namespace riley::dem::testing {

inline double sphere_mass(double a, double rho) {
  return rho * 4.0 / 3.0 * std::numbers::pi * a * a * a;
}

struct ImpactSetup {
  double radius = 2.55e-3;  // Kharaz, Gorham & Salman (2001) alumina sphere (used by
  double density = 4000;    // Di Renzo & Di Maio 2004 and Thornton et al. 2013)
  Material particle{"alumina", 380e9, 0.23};
  Material wall{"aluminium", 70e9, 0.33};
  PairProperties pair{1.0, 0.0, 0.0};
  ContactSettings contact{};
  double normal_speed = 3.9;       // approach speed (m/s)
  double tangential_speed = 0;     // along +x (m/s)
  double steps_per_contact = 100;  // Δt = t_c(e = 1) / steps_per_contact
  bool sphere_on_sphere = false;   // else sphere on the plane z = 0
  bool adams_bashforth = false;    // the particle engine (Eq. A.2) instead of velocity Verlet
};

struct ImpactResult {
  double restitution = 0;       // −v_n,after / v_n,before (normal relative velocity of centres)
  double contact_duration = 0;  // from the interpolated crossings of zero overlap (s)
  double peak_force = 0;        // max |F_n| over the steps (N)
  Vec3 velocity_after = Vec3::Zero();  // sphere 0
  Vec3 spin_after = Vec3::Zero();
  double hertz_duration = 0;    // Hertz theory at e = 1 (s)
  double hertz_peak_force = 0;  // (N)
  double time_step = 0;
};

// The Hertz impact of the setup's pair (e = 1 theory).
inline HertzImpact setup_theory(const ImpactSetup& s) {
  const Material& other = s.sphere_on_sphere ? s.particle : s.wall;
  const double m = sphere_mass(s.radius, s.density);
  const double radius = s.sphere_on_sphere ? 0.5 * s.radius : s.radius;
  const double mass = s.sphere_on_sphere ? 0.5 * m : m;
  return hertz_impact(effective_young_modulus(s.particle, other), radius, mass, s.normal_speed);
}

inline ImpactResult run_impact(const ImpactSetup& s) {
  MaterialTable materials;
  materials.add(s.particle, s.pair);
  if (!s.sphere_on_sphere) materials.add(s.wall, s.pair);
  ContactModelSettings settings;
  settings.contact = s.contact;
  ContactModel model(materials, settings);
  if (!s.sphere_on_sphere) model.add_wall(Wall::plane(Vec3::Zero(), Vec3::UnitZ(), 1));
  const HertzImpact theory = setup_theory(s);
  double reference_duration = theory.contact_duration;
  if (s.contact.law == ContactLaw::of<LinearSpring>()) {
    const double m = sphere_mass(s.radius, s.density);
    reference_duration =
        linear_contact_duration(s.contact.normal_stiffness, s.sphere_on_sphere ? 0.5 * m : m, 0.0);
  }
  ImpactResult result;
  result.hertz_duration = theory.contact_duration;
  result.hertz_peak_force = theory.peak_force;
  const double dt = reference_duration / s.steps_per_contact;
  result.time_step = dt;
  // Start 2 steps' travel before contact.
  const double gap = 2.0 * s.normal_speed * dt;
  std::vector<Vec3> positions;
  std::vector<Vec3> velocities;
  if (s.sphere_on_sphere) {
    positions = {Vec3(0, 0, 0), Vec3(0, 0, 2 * s.radius + gap)};
    velocities = {Vec3(0.5 * s.tangential_speed, 0, 0.5 * s.normal_speed),
                  Vec3(-0.5 * s.tangential_speed, 0, -0.5 * s.normal_speed)};
  } else {
    positions = {Vec3(0, 0, s.radius + gap)};
    velocities = {Vec3(s.tangential_speed, 0, -s.normal_speed)};
  }
  const Vec3 n0 = s.sphere_on_sphere ? Vec3::UnitZ() : Vec3(-Vec3::UnitZ());  // 0 → partner
  auto normal_speed_of = [&](const particles::ParticleStore& p) {
    Vec3 v(p.vx[0], p.vy[0], p.vz[0]);
    if (s.sphere_on_sphere) v -= Vec3(p.vx[1], p.vy[1], p.vz[1]);
    return v.dot(n0);  // > 0 approaching
  };
  auto overlap_of = [&](const particles::ParticleStore& p) {
    if (s.sphere_on_sphere) {
      return 2 * s.radius - Vec3(p.x[1] - p.x[0], p.y[1] - p.y[0], p.z[1] - p.z[0]).norm();
    }
    return s.radius - p.z[0];
  };
  double previous_overlap = -gap, previous_time = 0, start = -1, end = -1;
  const double v_before = s.normal_speed;
  auto observe = [&](const particles::ParticleStore& p, double t) {
    const double overlap = overlap_of(p);
    const double fn = std::abs(Vec3(p.ext_fx[0], p.ext_fy[0], p.ext_fz[0]).dot(n0));
    result.peak_force = std::max(result.peak_force, fn);
    if (previous_overlap <= 0 && overlap > 0 && start < 0) {
      start =
          previous_time + (t - previous_time) * (-previous_overlap) / (overlap - previous_overlap);
    }
    if (previous_overlap > 0 && overlap <= 0 && start >= 0 && end < 0) {
      end = previous_time + (t - previous_time) * previous_overlap / (previous_overlap - overlap);
    }
    previous_overlap = overlap;
    previous_time = t;
    // Done a few steps after separation.
    return !(end >= 0 && t > end + 3 * dt);
  };
  const long max_steps = static_cast<long>(50 * s.steps_per_contact) + 100;
  if (!s.adams_bashforth) {
    VelocityVerlet vv(model, dt, Vec3::Zero());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      vv.add_particles({positions[i]}, s.radius, s.density, velocities[i]);
    }
    vv.run(max_steps, [&](const VelocityVerlet& v) { return observe(v.particles(), v.time()); });
    const auto& p = vv.particles();
    result.restitution = -normal_speed_of(p) / v_before;
    result.velocity_after = Vec3(p.vx[0], p.vy[0], p.vz[0]);
    result.spin_after = Vec3(p.wx[0], p.wy[0], p.wz[0]);
  } else {
    flows::UniformFlow still(flows::UniformFlowParameters{});
    particles::MreModel dry;
    dry.fluid.density = 0;  // no fluid: no drag, buoyancy or added mass
    dry.forces.gravity = Vec3::Zero();
    dry.history.method = history::Method::none;
    particles::MreIntegrator engine(still, dry, dt);
    for (std::size_t i = 0; i < positions.size(); ++i) {
      particles::Release r;
      r.positions = {positions[i]};
      r.velocity_of_fluid = false;
      r.velocity = velocities[i];
      r.spin_of_fluid = false;
      r.radius = s.radius;
      r.density = s.density;
      engine.add_release(r);
    }
    engine.set_external_forces(&model);
    long steps = 0;
    engine.run(1e300, [&](const particles::MreIntegrator& m) {
      return observe(m.particles(), m.time()) && ++steps < max_steps;
    });
    const auto& p = engine.particles();
    result.restitution = -normal_speed_of(p) / v_before;
    result.velocity_after = Vec3(p.vx[0], p.vy[0], p.vz[0]);
    result.spin_after = Vec3(p.wx[0], p.wy[0], p.wz[0]);
  }
  result.contact_duration = end - start;
  return result;
}

}  // namespace riley::dem::testing

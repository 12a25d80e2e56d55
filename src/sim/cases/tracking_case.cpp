#include "sim/cases/tracking_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>

#include "coupling/mesh_walls.hpp"
#include "particles/drag_time_scale.hpp"
#include "particles/forces/drag_laws.hpp"
#include "sim/cases/particle_case.hpp"

namespace riley::sim {

using core::NumberRule;

namespace {

// ---- [[injection]] ------------------------------------------------------------------------------
const core::TextKey injection_boundary_key{"injection[].boundary", core::required,
                                           "an inlet boundary"};
const core::ChoiceKey pattern_key{
    "injection[].pattern", core::names_of(coupling::injection_patterns.names), "grid",
    "\"grid\": points of a square grid (centred on the inlet's centroid) in a flat inlet; "
    "\"random\": uniform over the inlet's area"};
const core::NumberKey spacing_key{"injection[].spacing", core::required, NumberRule::positive(),
                                  "m", "grid spacing (required for the grid pattern)"};
const core::NumberKey rate_key{"injection[].rate", core::required, NumberRule::positive(), "1/s",
                               "particles per second, fractions carried to the next injection "
                               "(required for the random pattern)"};
const core::NumberKey wall_gap_key{"injection[].wall_gap", 0.0, NumberRule::non_negative(), "m",
                                   "least distance of an injection point from the inlet's rim"};
const core::NumberKey injection_start_key{"injection[].start", core::computed_default("time.start"),
                                          NumberRule::any(), "s",
                                          "injections at start, start + interval, … < end"};
const core::NumberKey injection_end_key{"injection[].end", core::computed_default("time.end"),
                                        NumberRule::any(), "s", "no injection at or after it"};
const core::NumberKey interval_key{"injection[].interval", 0.0, NumberRule::non_negative(), "s",
                                   "time between injections; 0: one injection at start"};
const core::ChoiceKey size_key{
    "injection[].size", core::names_of(coupling::size_distributions.names), "constant",
    "\"constant\" (radius), \"uniform\" (min_radius, max_radius), \"lognormal\" (median "
    "radius, geometric_std > 1)"};
const core::NumberKey injection_radius_key{"injection[].radius", core::required,
                                           NumberRule::positive(), "m",
                                           "a (constant) or the median radius (lognormal)"};
const core::NumberKey geometric_std_key{"injection[].geometric_std", core::required,
                                        NumberRule::positive(), "",
                                        "geometric standard deviation of a lognormal size (> 1)"};
const core::NumberKey min_radius_key{"injection[].min_radius", core::required,
                                     NumberRule::positive(), "m", "smallest radius (uniform)"};
const core::NumberKey max_radius_key{"injection[].max_radius", core::required,
                                     NumberRule::positive(), "m", "largest radius (uniform)"};
const core::NumberKey injection_density_key{"injection[].density", core::required,
                                            NumberRule::positive(), "kg/m^3", "ρ_p"};
const core::OtherKey injection_velocity_key{"injection[].velocity",
                                            core::KeyType::vector_or_table,
                                            "m/s",
                                            "\"fluid\"",
                                            "\"fluid\" or [x, y, z]",
                                            "initial velocity: the fluid's, or the vector"};
const core::IntegerKey seed_key{"injection[].seed",  1,  0,
                                1'000'000'000'000LL, "", "seed of the random pattern and sizes"};

// ---- [[particles.release]] of tracked particles ---------------------------------------------
const core::NumberKey tracked_radius_key{"particles.release[].radius", core::required,
                                         NumberRule::positive(), "m", "a"};
const core::NumberKey tracked_density_key{"particles.release[].density", core::required,
                                          NumberRule::positive(), "kg/m^3", "ρ_p"};
const core::NumberKey tracked_time_key{"particles.release[].time",
                                       core::computed_default("time.start"), NumberRule::any(), "s",
                                       "release time"};
const core::ChoiceKey motion_key{
    "particles.release[].motion",
    {"free", "fixed"},
    "free",
    "\"free\": the particles move (released with the fluid's velocity); \"fixed\": held at "
    "rest where they are (a packed bed, a filter), their forces computed every step and, in a "
    "two-way run, fed back to the fluid"};

// ---- [boundaries], particles.walls, [output] ----------------------------------------------------
const core::ChoiceKey role_key{
    "boundaries.<name>", core::names_of(coupling::boundary_roles.names), core::required,
    "the role of every named boundary of the mesh: a particle whose centre leaves through an "
    "inlet or outlet has exited there, through a wall it is deposited there"};
const core::ChoiceKey walls_key{
    "particles.walls",
    {"deposit", "contact"},
    "deposit",
    "\"deposit\": a particle is captured when its centre reaches a wall; \"contact\": the "
    "mesh's wall boundaries are DEM walls with the contact law and material of [dem] (then "
    "required)"};
const core::IntegerKey counts_key{"output.counts",
                                  10,
                                  0,
                                  1'000'000'000,
                                  "particle steps",
                                  "steps between rows of fates.csv (0: first and last only)"};
const core::IntegerKey tracked_vtp_key{"output.vtp",
                                       100,
                                       0,
                                       1'000'000'000,
                                       "particle steps",
                                       "steps between particle VTP files (particles.pvd; 0: none)"};

coupling::InjectionSpec read_injection(io::CaseFile& c, std::size_t index, double start,
                                       double end) {
  coupling::InjectionSpec s;
  s.where = c.where(injection_boundary_key.at(index).key);
  s.boundary = c.get(injection_boundary_key.at(index));
  s.pattern = c.get(pattern_key.at(index), coupling::injection_patterns);
  if (s.pattern == coupling::InjectionPattern::grid) {
    s.spacing = c.get(spacing_key.at(index));
  } else {
    s.rate = c.get(rate_key.at(index));
  }
  s.wall_gap = c.get(wall_gap_key.at(index));
  s.start_time = c.get(injection_start_key.at(index), start);
  s.end_time = c.get(injection_end_key.at(index), end);
  s.interval = c.get(interval_key.at(index));
  s.size.distribution = c.get(size_key.at(index), coupling::size_distributions);
  switch (s.size.distribution) {
    case coupling::SizeDistribution::constant:
    case coupling::SizeDistribution::lognormal:
      s.size.radius = c.get(injection_radius_key.at(index));
      if (s.size.distribution == coupling::SizeDistribution::lognormal) {
        s.size.geometric_std = c.get(geometric_std_key.at(index));
        if (s.size.geometric_std <= 1) c.fail(geometric_std_key.at(index).key, "must be > 1");
      }
      break;
    case coupling::SizeDistribution::uniform:
      s.size.min_radius = c.get(min_radius_key.at(index));
      s.size.max_radius = c.get(max_radius_key.at(index));
      if (s.size.max_radius < s.size.min_radius)
        c.fail(max_radius_key.at(index).key, "must be >= min_radius");
      s.size.radius = s.size.max_radius;
      break;
  }
  s.density = c.get(injection_density_key.at(index));
  read_fluid_or_vector(c, injection_velocity_key.at(index), s.velocity_of_fluid, s.velocity);
  s.seed = static_cast<std::uint64_t>(c.get(seed_key.at(index)));
  return s;
}

std::vector<particles::Release> read_point_releases(io::CaseFile& c, double start) {
  std::vector<particles::Release> releases;
  for (std::size_t r = 0; r < c.table_count("particles.release"); ++r) {
    particles::Release release;
    release.positions = release_positions(c, r);
    release.radius = c.get(tracked_radius_key.at(r));
    release.density = c.get(tracked_density_key.at(r));
    release.time = c.get(tracked_time_key.at(r), start);
    if (c.get(motion_key.at(r)) == "fixed") {
      release.fixed = true;
      release.velocity_of_fluid = false;
      release.velocity = Vec3::Zero();
      release.spin_of_fluid = false;
      release.angular_velocity = Vec3::Zero();
    }
    releases.push_back(std::move(release));
  }
  return releases;
}

// The explicit drag of the Adams–Bashforth scheme is stable only for Δt < τ_D, the drag's time
// scale at the largest slip expected (particles/drag_time_scale.hpp: τ_D = τ_p for Stokes drag),
// checked for every release: its slip at release (|v₀| + U, U the flow's velocity scale, bounds
// |v₀ − u|; 0 for "fluid") and its settling speed.
// With α_f < 1 (a dense drag law in a suspension) at the fluid fraction `fluid_fraction`.
void check_time_step(io::CaseFile& c, const particles::MreModel& model, double time_step,
                     const std::vector<particles::Release>& releases, double flow_speed,
                     const ParticleStepSource& source, double fluid_fraction = 1.0) {
  particles::ReleaseDragLimit limit;
  limit.time_scale = std::numeric_limits<double>::infinity();
  for (const particles::Release& r : releases) {
    if (r.fixed) continue;  // its velocity is not integrated
    const particles::ReleaseDragLimit l =
        particles::release_drag_limit(model, r, flow_speed, fluid_fraction);
    if (l.time_scale < limit.time_scale) limit = l;
  }
  const double tau = limit.time_scale, radius = limit.radius, slip = limit.slip;
  if (time_step > tau) {
    const std::string where =
        fluid_fraction < 1
            ? fmt::format(" at the fluid fraction {:.3g} of the densest part of the initial "
                          "suspension (the dense drag law raises the drag there)",
                          fluid_fraction)
            : "";
    c.fail(source.key,
           fmt::format("the particle time step {} s exceeds the drag's response time {:.4g} s of "
                       "the particles of radius {} m (slip up to {:.3g} m/s){}: the explicit drag "
                       "is unstable; a particle step < {:.3g} s is needed{}",
                       time_step, tau, radius, slip, where, 0.2 * tau,
                       source.hint.empty() ? "" : " (" + source.hint + ")"));
  }
}

// The flow on the mesh does not see a [[dem.walls]] wall that moves (it would move through the
// fluid without disturbing it): refused until the mesh can move with it.
void refuse_moving_walls(const io::CaseFile& c, const DemCase& dem, std::string_view run_type) {
  for (std::size_t i = 0; i < dem.model->walls().size(); ++i) {
    const dem::RigidMotion& motion = dem.model->walls()[i].motion;
    const char* moving = motion.velocity.norm() > 0           ? "velocity"
                         : motion.angular_velocity.norm() > 0 ? "angular_velocity"
                                                              : nullptr;
    if (moving == nullptr) continue;
    const std::string key = fmt::format("dem.walls[{}].{}", i, moving);
    c.fail(key, fmt::format("a moving wall has no effect on the flow of a [simulation] type = "
                            "\"{}\" run: the fluid never sees it. Moving [[dem.walls]] are for "
                            "type = \"dem\" (particles in an analytic flow)",
                            run_type));
  }
}

}  // namespace

void check_time_step_in_suspension(io::CaseFile& c, const particles::MreModel& model,
                                   double particle_step, const coupling::ParticleTracker& tracker,
                                   const ParticleStepSource& step_source, double fluid_fraction) {
  if (!particles::uses_fluid_fraction(model.forces.drag) || !(fluid_fraction < 1)) return;
  check_time_step(c, model, particle_step, tracker.releases(), tracker.flow().scales().velocity,
                  step_source, fluid_fraction);
}

bool read_contact_walls(io::CaseFile& c) {
  const bool contact = c.get(walls_key) == "contact";
  if (contact && c.kind("dem") != io::ValueKind::table) {
    c.fail("particles.walls",
           "\"contact\" needs a [dem] table with the contact law and its parameters "
           "(young_modulus, restitution, max_impact_speed, …: docs/case-reference/dem.md)");
  }
  return contact;
}

// Walls capture the particles that reach them (deposit) or, with contact_walls, are DEM walls.
std::vector<coupling::BoundarySpec> read_boundary_roles(io::CaseFile& c, bool contact_walls) {
  std::vector<coupling::BoundarySpec> specs;
  for (const std::string& name : c.table_keys("boundaries")) {
    const std::string key = "boundaries." + name;
    coupling::BoundarySpec b;
    b.name = name;
    b.role = c.get(role_key.at(name), coupling::boundary_roles);
    b.interaction = contact_walls && b.role == coupling::BoundaryRole::wall
                        ? coupling::WallInteraction::contact
                        : coupling::WallInteraction::deposit;
    b.where = c.where(key);
    specs.push_back(std::move(b));
  }
  if (specs.empty()) {
    c.fail("boundaries",
           "give the role of every named boundary of the mesh, e.g. "
           "[boundaries] inlet = \"inlet\", outlet = \"outlet\", wall = \"wall\"");
  }
  return specs;
}

std::unique_ptr<DemCase> add_tracked_particles(io::CaseFile& c, coupling::ParticleTracker& tracker,
                                               const coupling::MeshBoundaries& boundaries,
                                               const particles::MreModel& model, double start,
                                               double end, double particle_step, bool contact_walls,
                                               std::string_view run_type,
                                               const ParticleStepSource& step_source) {
  // Point releases first, then the injections (each in time order; the store sorts by time).
  std::vector<particles::Release> all;
  std::vector<std::string> keys;  // where each release comes from, for messages
  for (std::size_t r = 0; const particles::Release& release : read_point_releases(c, start)) {
    keys.push_back(release_positions_key(c, r++));
    tracker.add_release(release, c.where(keys.back()));
    all.push_back(release);
  }
  for (std::size_t i = 0; i < c.table_count("injection"); ++i) {
    const coupling::InjectionSpec spec = read_injection(c, i, start, end);
    for (const particles::Release& r : coupling::make_injection(boundaries, spec)) {
      tracker.add_release(r, spec.where);
      all.push_back(r);
      keys.push_back(fmt::format("injection[{}]", i));
    }
  }
  if (tracker.planned_count() == 0) {
    c.fail("injection", "no particles: add an [[injection]] or a [[particles.release]]");
  }
  check_time_step(c, model, particle_step, all, tracker.flow().scales().velocity, step_source);
  // [dem]: particle–particle contacts (dem.particle_contacts), [[dem.walls]] and, with
  // particles.walls = "contact", the mesh's walls; the materials of [[dem.materials]] releases,
  // analytic particles, flux surfaces and wear as in a dem run.
  std::unique_ptr<DemCase> dem = read_dem_case(c, model);
  if (dem) {
    refuse_moving_walls(c, *dem, run_type);
    if (contact_walls) coupling::add_contact_walls(boundaries, *dem->model, 0);
    set_dem_particles(*dem, all, keys);
    tracker.set_contacts(dem->model.get(), dem->model->settings().particle_contacts);
  }
  return dem;
}

TrackingOutputSettings read_tracking_outputs(io::CaseFile& c) {
  return TrackingOutputSettings{c.get(counts_key), c.get(tracked_vtp_key)};
}

const core::KeyGroup& tracking_key_group() {
  static const core::KeyGroup group = [] {
    core::KeyGroup g{"tracking",
                     "Particles in a flow on a mesh: [boundaries], particles.walls, "
                     "[[particles.release]] (optional) and [output]",
                     {role_key.spec(), walls_key.spec()}};
    for (core::KeySpec& k : lattice_key_specs()) g.keys.push_back(std::move(k));
    for (const core::KeySpec& k :
         {tracked_radius_key.spec(), tracked_density_key.spec(), tracked_time_key.spec(),
          motion_key.spec(), counts_key.spec(), tracked_vtp_key.spec()}) {
      g.keys.push_back(k);
    }
    return g;
  }();
  return group;
}

const core::KeyGroup& injection_key_group() {
  static const core::KeyGroup group{
      "injection",
      "[[injection]] (any number): particles released through a named inlet; every point is "
      "moved into the domain along the inlet's normal by the particle's radius",
      {injection_boundary_key.spec(), pattern_key.spec(), spacing_key.spec(), rate_key.spec(),
       wall_gap_key.spec(), injection_start_key.spec(), injection_end_key.spec(),
       interval_key.spec(), size_key.spec(), injection_radius_key.spec(), geometric_std_key.spec(),
       min_radius_key.spec(), max_radius_key.spec(), injection_density_key.spec(),
       injection_velocity_key.spec(), seed_key.spec()}};
  return group;
}

}  // namespace riley::sim

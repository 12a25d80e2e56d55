#include "sim/cases/tracking_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>

#include "sim/cases/named_choice.hpp"
#include "sim/cases/particle_case.hpp"
#include "coupling/mesh_walls.hpp"
#include "particles/drag_time_scale.hpp"

namespace riley::sim {

using io::NumberRule;

namespace {

constexpr std::array<std::string_view, 3> kRoles{"inlet", "outlet", "wall"};  // BoundaryRole order

coupling::InjectionSpec read_injection(io::CaseFile& c, std::size_t index, double start,
                                       double end) {
  const std::string key = fmt::format("injection[{}]", index);
  coupling::InjectionSpec s;
  s.where = c.where(key + ".boundary");
  s.boundary = c.text(key + ".boundary");
  constexpr std::array<std::string_view, 2> kPatterns{"grid", "random"};
  s.pattern = read_choice(c, key + ".pattern", coupling::InjectionPattern::grid, kPatterns);
  if (s.pattern == coupling::InjectionPattern::grid) {
    s.spacing = c.number(key + ".spacing", NumberRule::positive(), "m");
  } else {
    s.rate = c.number(key + ".rate", NumberRule::positive(), "1/s");
  }
  s.wall_gap = c.number(key + ".wall_gap", 0.0, NumberRule::non_negative(), "m");
  s.start_time = c.number(key + ".start", start, NumberRule::any(), "s");
  s.end_time = c.number(key + ".end", end, NumberRule::any(), "s");
  s.interval = c.number(key + ".interval", 0.0, NumberRule::non_negative(), "s");
  constexpr std::array<std::string_view, 3> kSizes{"constant", "uniform", "lognormal"};
  s.size.distribution = read_choice(c, key + ".size", coupling::SizeDistribution::constant, kSizes);
  switch (s.size.distribution) {
    case coupling::SizeDistribution::constant:
    case coupling::SizeDistribution::lognormal:
      s.size.radius = c.number(key + ".radius", NumberRule::positive(), "m");
      if (s.size.distribution == coupling::SizeDistribution::lognormal) {
        s.size.geometric_std = c.number(key + ".geometric_std", NumberRule::positive());
        if (s.size.geometric_std <= 1) c.fail(key + ".geometric_std", "must be > 1");
      }
      break;
    case coupling::SizeDistribution::uniform:
      s.size.min_radius = c.number(key + ".min_radius", NumberRule::positive(), "m");
      s.size.max_radius = c.number(key + ".max_radius", NumberRule::positive(), "m");
      if (s.size.max_radius < s.size.min_radius)
        c.fail(key + ".max_radius", "must be >= min_radius");
      s.size.radius = s.size.max_radius;
      break;
  }
  s.density = c.number(key + ".density", NumberRule::positive(), "kg/m^3");
  if (c.kind(key + ".velocity") == io::ValueKind::array) {
    s.velocity_of_fluid = false;
    s.velocity = c.vector3(key + ".velocity", NumberRule::any(), "m/s");
  } else {
    constexpr std::array<std::string_view, 1> kFluid{"fluid"};
    c.choice(key + ".velocity", "fluid", kFluid);
  }
  s.seed = static_cast<std::uint64_t>(c.integer(key + ".seed", 1, 0, 1'000'000'000'000LL));
  return s;
}

std::vector<particles::Release> read_point_releases(io::CaseFile& c, double start) {
  std::vector<particles::Release> releases;
  for (std::size_t r = 0; r < c.table_count("particles.release"); ++r) {
    const std::string key = fmt::format("particles.release[{}]", r);
    particles::Release release;
    const bool has_positions = c.has(key + ".positions");
    if (has_positions == c.has(key + ".lattice")) {
      c.fail(key, "give either `positions = [[x, y, z], ...]` or a `lattice` (not both)");
    }
    release.positions = has_positions ? c.vector3_list(key + ".positions", NumberRule::any(), "m")
                                      : lattice_points(c, key + ".lattice");
    release.radius = c.number(key + ".radius", NumberRule::positive(), "m");
    release.density = c.number(key + ".density", NumberRule::positive(), "kg/m^3");
    release.time = c.number(key + ".time", start, NumberRule::any(), "s");
    releases.push_back(std::move(release));
  }
  return releases;
}

// The explicit drag of the Adams–Bashforth scheme is stable only for Δt < τ_D, the drag's time
// scale at the largest slip expected (particles/drag_time_scale.hpp: τ_D = τ_p for Stokes drag),
// checked for every release: its slip at release (|v₀| + U, U the flow's velocity scale, bounds
// |v₀ − u|; 0 for "fluid") and its settling speed.
void check_time_step(io::CaseFile& c, const particles::MreModel& model, double time_step,
                     const std::vector<particles::Release>& releases, double flow_speed,
                     const ParticleStepSource& source) {
  particles::ReleaseDragLimit limit;
  limit.time_scale = std::numeric_limits<double>::infinity();
  for (const particles::Release& r : releases) {
    const particles::ReleaseDragLimit l = particles::release_drag_limit(model, r, flow_speed);
    if (l.time_scale < limit.time_scale) limit = l;
  }
  const double tau = limit.time_scale, radius = limit.radius, slip = limit.slip;
  if (time_step > tau) {
    c.fail(source.key,
           fmt::format("the particle time step {} s exceeds the drag's response time {:.4g} s of "
                       "the particles of radius {} m (slip up to {:.3g} m/s): the explicit drag "
                       "is unstable; a particle step < {:.3g} s is needed{}",
                       time_step, tau, radius, slip, 0.2 * tau,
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

bool read_contact_walls(io::CaseFile& c) {
  constexpr std::array<std::string_view, 2> kWalls{"deposit", "contact"};
  const bool contact = c.choice("particles.walls", "deposit", kWalls) == "contact";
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
    b.role = read_choice(c, key, coupling::BoundaryRole::wall, kRoles);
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
    const std::string key = fmt::format("particles.release[{}]", r++);
    keys.push_back(c.has(key + ".positions") ? key + ".positions" : key + ".lattice");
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

}  // namespace riley::sim

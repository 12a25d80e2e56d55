#include "sim/cases/dem_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <numeric>
#include <utility>

#include "sim/cases/named_choice.hpp"
#include "core/error.hpp"
#include "core/log.hpp"

namespace riley::sim {

using io::NumberRule;

namespace {

dem::Material read_material(io::CaseFile& c, const std::string& key, const std::string& name,
                            const dem::Material* fallback) {
  dem::Material m;
  m.name = name;
  m.young_modulus = fallback ? c.number(key + ".young_modulus", fallback->young_modulus,
                                        NumberRule::positive(), "Pa")
                             : c.number(key + ".young_modulus", NumberRule::positive(), "Pa");
  m.poisson_ratio = c.number(key + ".poisson_ratio", fallback ? fallback->poisson_ratio : 0.3,
                             NumberRule::between(0.0, 0.4999), "");
  return m;
}

dem::PairProperties read_pair(io::CaseFile& c, const std::string& key,
                              const dem::PairProperties& fallback) {
  dem::PairProperties p;
  p.restitution =
      c.number(key + ".restitution", fallback.restitution, NumberRule::between(0.01, 1.0));
  p.friction = c.number(key + ".friction", fallback.friction, NumberRule::non_negative());
  p.rolling_friction =
      c.number(key + ".rolling_friction", fallback.rolling_friction, NumberRule::non_negative());
  return p;
}

int material_index(io::CaseFile& c, const std::string& key, const dem::MaterialTable& table,
                   int fallback) {
  if (!c.has(key)) {
    (void)c.text(key, table.material(fallback).name);  // records the default
    return fallback;
  }
  const std::string name = c.text(key);
  const int m = table.find(name);
  if (m < 0) {
    std::vector<std::string> names;
    for (int i = 0; i < table.size(); ++i) names.push_back(table.material(i).name);
    c.fail(key, fmt::format("unknown material '{}' (materials: {})", name, fmt::join(names, ", ")));
  }
  return m;
}

void read_motion(io::CaseFile& c, const std::string& key, dem::Wall& w, const Vec3& centre) {
  w.motion.velocity = c.vector3(key + ".velocity", Vec3::Zero(), NumberRule::any(), "m/s");
  w.motion.angular_velocity =
      c.vector3(key + ".angular_velocity", Vec3::Zero(), NumberRule::any(), "rad/s");
  w.motion.center = c.vector3(key + ".center", centre, NumberRule::any(), "m");
}

dem::Wall read_wall(io::CaseFile& c, const std::string& key, const dem::MaterialTable& table) {
  constexpr std::array<std::string_view, 3> kTypes{"plane", "cylinder", "mesh"};
  const std::string type = c.choice(key + ".type", kTypes);
  dem::Wall w;
  if (type == "plane") {
    const Vec3 point = c.vector3(key + ".point", NumberRule::any(), "m");
    const Vec3 normal = c.vector3(key + ".normal", NumberRule::any(), "");
    if (!(normal.norm() > 0)) c.fail(key + ".normal", "the normal must not be zero");
    w = dem::Wall::plane(point, normal);
    read_motion(c, key, w, point);
  } else if (type == "cylinder") {
    const Vec3 point = c.vector3(key + ".point", NumberRule::any(), "m");
    const Vec3 axis = c.vector3(key + ".axis", NumberRule::any(), "");
    if (!(axis.norm() > 0)) c.fail(key + ".axis", "the axis must not be zero");
    const double radius = c.number(key + ".radius", NumberRule::positive(), "m");
    w = dem::Wall::cylinder(point, axis, radius, c.flag(key + ".inside", true));
    if (c.has(key + ".axial_min"))
      w.axial_min = c.number(key + ".axial_min", NumberRule::any(), "m");
    if (c.has(key + ".axial_max"))
      w.axial_max = c.number(key + ".axial_max", NumberRule::any(), "m");
    read_motion(c, key, w, point);
  } else {
    const std::filesystem::path file = c.file_path(key + ".file");
    const std::string boundary = c.text(key + ".boundary", "");
    try {
      w = dem::Wall::triangles(
          std::make_shared<dem::TriangleSurface>(dem::TriangleSurface::from_gmsh(file, boundary)));
    } catch (const core::InputError& e) {
      c.fail(key + ".file", e.what());
    }
    w.record_wear = c.flag(key + ".wear", false);
    read_motion(c, key, w, Vec3::Zero());
  }
  w.material = material_index(c, key + ".material", table, 0);
  return w;
}

}  // namespace

std::unique_ptr<DemCase> read_dem_case(io::CaseFile& c, const particles::MreModel& model) {
  if (c.kind("dem") != io::ValueKind::table) return nullptr;
  auto dem = std::make_unique<DemCase>();

  // Materials: [dem] itself is the particles' default material "default"; more in
  // [[dem.materials]], pair properties in [[dem.pairs]].
  dem::MaterialTable table;
  const dem::Material base = read_material(c, "dem", "default", nullptr);
  const dem::PairProperties base_pair = read_pair(c, "dem", dem::PairProperties{});
  table.add(base, base_pair);
  for (std::size_t i = 0; i < c.table_count("dem.materials"); ++i) {
    const std::string key = fmt::format("dem.materials[{}]", i);
    const std::string name = c.text(key + ".name");
    if (table.find(name) >= 0)
      c.fail(key + ".name", fmt::format("material '{}' is defined twice", name));
    table.add(read_material(c, key, name, &base), base_pair);
  }
  for (std::size_t i = 0; i < c.table_count("dem.pairs"); ++i) {
    const std::string key = fmt::format("dem.pairs[{}]", i);
    const int a = material_index(c, key + ".first", table, 0);
    const int b = material_index(c, key + ".second", table, 0);
    table.set_pair(a, b, read_pair(c, key, base_pair));
  }

  dem::ContactModelSettings settings;
  settings.contact.law =
      read_choice(c, "dem.contact", dem::ContactLaw::hertz_mindlin, dem::contact_law_names);
  settings.contact.tangential_damping = c.flag("dem.tangential_damping", true);
  if (settings.contact.law == dem::ContactLaw::linear) {
    settings.contact.normal_stiffness =
        c.number("dem.normal_stiffness", NumberRule::positive(), "N/m");
    settings.contact.tangential_stiffness_ratio =
        c.number("dem.tangential_stiffness_ratio", 2.0 / 7.0, NumberRule::positive());
  }
  settings.particle_contacts = c.flag("dem.particle_contacts", true);
  settings.skin = c.number("dem.skin", 0.0, NumberRule::non_negative(), "m");
  // The engine treats the added mass implicitly: the contact sees m_p + m_f/2 (Eq. A.2).
  settings.added_mass_density = model.forces.added_mass ? 0.5 * model.fluid.density : 0.0;

  dem->max_impact_speed = c.number("dem.max_impact_speed", NumberRule::positive(), "m/s");
  dem->rule.steps_per_contact =
      static_cast<int>(c.integer("dem.steps_per_contact", 20, 15, 100000));
  dem->rule.safety_factor = c.number("dem.safety_factor", 0.8, NumberRule::between(0.01, 1.0));
  dem->overlap_tolerance = c.number("dem.overlap_tolerance", 0.01, NumberRule::between(0.0, 1.0));
  dem->summary_every = c.integer("dem.output.summary", 100, 1, 1'000'000'000);

  // Materials of the releases: [[dem.materials]] releases = [indices of [[particles.release]]].
  const std::size_t releases = c.table_count("particles.release");
  dem->release_materials.assign(releases, 0);
  for (std::size_t i = 0; i < c.table_count("dem.materials"); ++i) {
    const std::string key = fmt::format("dem.materials[{}].releases", i);
    if (!c.has(key)) continue;
    for (long long r : c.integer_list(key, 0, static_cast<long long>(releases) - 1)) {
      dem->release_materials[static_cast<std::size_t>(r)] = static_cast<int>(i) + 1;
    }
  }

  // Analytic particles (thesis §A.4.1).
  if (c.has("dem.analytic_particles")) {
    dem->analytic_ids = c.integer_list("dem.analytic_particles", 0, 1LL << 62);
  }
  dem->analytic_every = c.integer("dem.analytic_every", 0, 0, 1'000'000'000);

  // Walls and flux surfaces need the materials, then the model.
  std::vector<dem::Wall> walls;
  for (std::size_t i = 0; i < c.table_count("dem.walls"); ++i) {
    const std::string key = fmt::format("dem.walls[{}]", i);
    walls.push_back(read_wall(c, key, table));
    walls.back().name = c.text(key + ".name", fmt::format("wall{}", i));
  }
  for (std::size_t i = 0; i < c.table_count("dem.flux"); ++i) {
    const std::string key = fmt::format("dem.flux[{}]", i);
    const std::string name = c.text(key + ".name", fmt::format("flux{}", i));
    constexpr std::array<std::string_view, 2> kTypes{"rectangle", "mesh"};
    const std::string type = c.choice(key + ".type", "rectangle", kTypes);
    if (type == "rectangle") {
      const Vec3 centre = c.vector3(key + ".center", NumberRule::any(), "m");
      const Vec3 u = c.vector3(key + ".half_u", NumberRule::any(), "m");
      const Vec3 v = c.vector3(key + ".half_v", NumberRule::any(), "m");
      if (!(u.cross(v).norm() > 0))
        c.fail(key + ".half_v", "half_u and half_v must not be parallel");
      dem->fluxes.add_surface(name, dem::rectangle_surface(centre, u, v));
    } else {
      const std::filesystem::path file = c.file_path(key + ".file");
      try {
        dem->fluxes.add_surface(
            name, std::make_shared<dem::TriangleSurface>(
                      dem::TriangleSurface::from_gmsh(file, c.text(key + ".boundary", ""))));
      } catch (const core::InputError& e) {
        c.fail(key + ".file", e.what());
      }
    }
  }
  try {
    dem->model = std::make_unique<dem::ContactModel>(table, settings);
  } catch (const std::invalid_argument& e) {
    c.fail("dem.restitution", e.what());
  }
  for (dem::Wall& w : walls) dem->model->add_wall(std::move(w));
  return dem;
}

void set_dem_particles(DemCase& dem, const std::vector<particles::Release>& releases,
                       const std::vector<std::string>& release_keys) {
  // Store order of the integrator: releases stably sorted by time.
  std::vector<std::size_t> order(releases.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return releases[a].time < releases[b].time;
  });
  std::vector<int> materials;
  for (std::size_t r : order) {
    const int m = r < dem.release_materials.size() ? dem.release_materials[r] : 0;
    materials.insert(materials.end(), releases[r].positions.size(), m);
  }
  std::vector<std::uint8_t> analytic(materials.size(), 0);
  for (long long id : dem.analytic_ids) {
    if (id >= 0 && static_cast<std::size_t>(id) < analytic.size())
      analytic[static_cast<std::size_t>(id)] = 1;
  }
  if (dem.analytic_every > 0) {
    for (std::size_t i = 0; i < analytic.size();
         i += static_cast<std::size_t>(dem.analytic_every)) {
      analytic[i] = 1;
    }
  }
  dem.store_releases.clear();
  for (std::size_t r : order) {
    dem.store_releases.emplace_back(r < release_keys.size() ? release_keys[r] : "particles.release",
                                    releases[r].positions.size());
  }
  dem.model->set_particle_materials(std::move(materials));
  dem.model->set_analytic_particles(std::move(analytic));
}

namespace {

// The key of the release that placed store index `index` (store order of set_dem_particles).
std::string release_key_of(const DemCase& dem, std::size_t index) {
  for (const auto& [key, count] : dem.store_releases) {
    if (index < count) return key;
    index -= count;
  }
  return "particles.release";
}

}  // namespace

void check_dem_start(const DemCase& dem, const particles::MreIntegrator& integrator,
                     const io::CaseFile& c, double time_step, std::string_view step_key) {
  const particles::ParticleStore& s = integrator.particles();
  for (long long id : dem.analytic_ids) {
    if (id < 0 || static_cast<std::size_t>(id) >= s.size()) {
      c.fail("dem.analytic_particles",
             fmt::format("there is no particle {} (ids 0 to {})", id, s.size() - 1));
    }
  }
  // Overlaps among the particles present at the start (later releases are placed when due).
  const dem::ContactModel::Overlap o = dem.model->largest_overlap(
      s, integrator.active_count(), integrator.time(), dem.overlap_tolerance);
  if (o.relative > dem.overlap_tolerance) {
    std::size_t index = 0;
    while (index < s.size() && s.id[index] != o.particle) ++index;
    const std::string key = release_key_of(dem, index);
    const std::string partner =
        o.partner >= 0
            ? fmt::format("particle {}", o.partner)
            : fmt::format("wall '{}'",
                          dem.model->walls()[static_cast<std::size_t>(-1 - o.partner)].name);
    c.fail(key, fmt::format("{}: {} initial overlap{} above dem.overlap_tolerance = {} × radius; "
                            "the largest is {:.4g} m ({:.3g} × radius) between particle {} and "
                            "{}: move the particles apart (or raise dem.overlap_tolerance)",
                            key, o.count_above, o.count_above == 1 ? "" : "s",
                            dem.overlap_tolerance, o.overlap, o.relative, o.particle, partner));
  }
  // Time step (thesis §A.2): at least 15 steps per shortest contact, the recommended step a
  // warning.
  const double tc = dem.model->shortest_contact_duration(s, s.size(), dem.max_impact_speed);
  const double limit = tc / 15;
  // "time.step", or the particle step of a coupled run: time.step / particles.substeps.
  const std::string step_name = step_key == "time.step"
                                    ? std::string(step_key)
                                    : fmt::format("the particle step (time.step / {})", step_key);
  if (time_step > limit) {
    c.fail(step_key,
           fmt::format("{} = {} s is above the Hertz limit: the shortest contact at "
                       "dem.max_impact_speed = {} m/s lasts {:.4g} s, and thesis §A.2 needs at "
                       "least 15 steps per contact (a step ≤ {:.4g} s)",
                       step_name, time_step, dem.max_impact_speed, tc, limit));
  }
  const double recommended = dem::dem_time_step(tc, dem.rule);
  if (time_step > recommended * (1 + 1e-9)) {
    core::warn(
        "{} = {} s resolves the shortest contact ({:.4g} s at {} m/s) with "
        "{:.1f} "
        "steps; dem.steps_per_contact = {} with safety factor {} asks for {:.4g} s",
        step_name, time_step, tc, dem.max_impact_speed, tc / time_step, dem.rule.steps_per_contact,
        dem.rule.safety_factor, recommended);
  }
}

}  // namespace riley::sim

#include "sim/cases/dem_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <numeric>
#include <utility>

#include "core/error.hpp"
#include "core/log.hpp"

namespace riley::sim {

using core::NumberRule;

namespace {

// ---- [dem]: the contact law and the default material "default" ---------------------------------
const dem::ContactSettings kContact{};
const dem::ContactModelSettings kModel{};
const DemCase kDem{};
const core::ChoiceKey contact_key{
    "dem.contact", core::names_of(dem::ContactLaws::names), std::string(kContact.law.name()),
    "contact law (dem/contact_laws/: one file per law): \"hertz_mindlin\" (Hertz normal force "
    "with damping from the restitution; Mindlin–Deresiewicz tangential spring with Coulomb limit "
    "and history; Thornton, Cummins & Cleary 2013) or \"linear\" (spring–dashpot)"};
const core::NumberKey young_key{"dem.young_modulus", core::required, NumberRule::positive(), "Pa",
                                "E of the particles' material \"default\""};
const core::NumberKey poisson_key{"dem.poisson_ratio", 0.3, NumberRule::between(0.0, 0.4999), "",
                                  "ν of \"default\""};
const dem::PairProperties kPair{};
const core::NumberKey restitution_key{
    "dem.restitution", kPair.restitution, NumberRule::between(0.01, 1.0), "",
    "coefficient of normal restitution e of every material pair not in [[dem.pairs]]"};
const core::NumberKey friction_key{"dem.friction", kPair.friction, NumberRule::non_negative(), "",
                                   "Coulomb sliding friction μ, same default rule"};
const core::NumberKey rolling_key{
    "dem.rolling_friction", kPair.rolling_friction, NumberRule::non_negative(), "",
    "rolling resistance μ_r: torque −μ_r R* F_n ω_rel/|ω_rel|; 0: none"};
const core::FlagKey tangential_damping_key{
    "dem.tangential_damping", kContact.tangential_damping,
    "tangential dashpot with the normal damping ratio (Tsuji et al. 1992); false: none"};
const core::FlagKey particle_contacts_key{
    "dem.particle_contacts", kModel.particle_contacts,
    "ξ_C of thesis Eq. (A.1): false switches particle–particle contacts off (walls only)"};
const core::NumberKey skin_key{"dem.skin", core::computed_default("0.2 × the largest radius"),
                               NumberRule::non_negative(), "m",
                               "Verlet skin of the neighbour list (0: the default)"};
const core::NumberKey max_impact_key{
    "dem.max_impact_speed", core::required, NumberRule::positive(), "m/s",
    "largest expected impact (normal relative) speed: the shortest Hertz contact for the "
    "time-step checks (thesis §A.2)"};
const core::IntegerKey steps_per_contact_key{"dem.steps_per_contact",
                                             kDem.rule.steps_per_contact,
                                             15,
                                             100000,
                                             "",
                                             "N: recommended steps per shortest contact"};
const core::NumberKey safety_key{"dem.safety_factor", kDem.rule.safety_factor,
                                 NumberRule::between(0.01, 1.0), "",
                                 "recommended step = t_c / N × factor"};
const core::NumberKey overlap_key{"dem.overlap_tolerance", kDem.overlap_tolerance,
                                  NumberRule::between(0.0, 1.0), "× radius",
                                  "initial overlaps allowed, relative to the smaller radius"};
const core::IntegerListKey analytic_key{
    "dem.analytic_particles", 0, 1LL << 62,
    "store indices of the \"analytic\" particles whose impacts are recorded (thesis §A.4.1): "
    "releases in time order (stable), positions in order",
    "none"};
const core::IntegerKey analytic_every_key{"dem.analytic_every",
                                          kDem.analytic_every,
                                          0,
                                          1'000'000'000,
                                          "",
                                          "also every N-th particle is analytic (0: none)"};
const core::IntegerKey summary_key{
    "dem.output.summary",
    kDem.summary_every,
    1,
    1'000'000'000,
    "particle steps",
    "steps between rows of dem.csv and fluxes.csv (and the last step)"};

// ---- [[dem.materials]], [[dem.pairs]] -----------------------------------------------------------
const core::TextKey material_name_key{"dem.materials[].name", core::required,
                                      "material name (unique, not \"default\")"};
const core::NumberKey material_young_key{"dem.materials[].young_modulus",
                                         core::computed_default("dem.young_modulus"),
                                         NumberRule::positive(), "Pa", "E"};
const core::NumberKey material_poisson_key{"dem.materials[].poisson_ratio",
                                           core::computed_default("dem.poisson_ratio"),
                                           NumberRule::between(0.0, 0.4999), "", "ν"};
const core::IntegerListKey material_releases_key{
    "dem.materials[].releases", 0, 1'000'000'000,
    "indices (from 0, in file order) of the [[particles.release]] tables made of this material",
    "none"};
const core::TextKey pair_first_key{"dem.pairs[].first", "default", "a material of the pair"};
const core::TextKey pair_second_key{"dem.pairs[].second", "default",
                                    "the other material (order irrelevant)"};
const core::NumberKey pair_restitution_key{"dem.pairs[].restitution",
                                           core::computed_default("dem.restitution"),
                                           NumberRule::between(0.01, 1.0), "", "e of the pair"};
const core::NumberKey pair_friction_key{"dem.pairs[].friction",
                                        core::computed_default("dem.friction"),
                                        NumberRule::non_negative(), "", "μ of the pair"};
const core::NumberKey pair_rolling_key{"dem.pairs[].rolling_friction",
                                       core::computed_default("dem.rolling_friction"),
                                       NumberRule::non_negative(), "", "μ_r of the pair"};

// ---- [[dem.walls]] ------------------------------------------------------------------------------
const core::TextKey wall_name_key{"dem.walls[].name", core::computed_default("\"wall<i>\""),
                                  "name in outputs (impact partner, wear file)"};
const core::ChoiceKey wall_type_key{
    "dem.walls[].type", {"plane", "cylinder", "mesh"}, core::required, "the wall's geometry"};
const core::TextKey wall_material_key{"dem.walls[].material", "default",
                                      "material of the wall (a [[dem.materials]] name)"};
const core::VectorKey wall_velocity_key{
    "dem.walls[].velocity", Vec3::Zero(), NumberRule::any(), "m/s",
    "translation velocity V of the prescribed rigid motion (dem runs only: the flow of a "
    "frozen_flow or coupled run does not see a moving wall)"};
const core::VectorKey wall_spin_key{
    "dem.walls[].angular_velocity", Vec3::Zero(), NumberRule::any(), "rad/s",
    "angular velocity Ω about center (moving with V): x(t) = c0 + V t + R(Ω t)(X − c0) (dem "
    "runs only)"};
const core::VectorKey wall_center_key{"dem.walls[].center",
                                      core::computed_default("point (plane, cylinder), [0, 0, 0]"),
                                      NumberRule::any(), "m", "c0, the rotation centre at t = 0"};
const core::VectorKey wall_point_key{"dem.walls[].point", core::required, NumberRule::any(), "m",
                                     "plane: a point of the plane; cylinder: a point of the axis"};
const core::VectorKey wall_normal_key{
    "dem.walls[].normal", core::required, NumberRule::any(), "",
    "plane: normal (normalized on input, ≠ 0) pointing to the particles' side"};
const core::VectorKey wall_axis_key{"dem.walls[].axis", core::required, NumberRule::any(), "",
                                    "cylinder: axis direction (≠ 0)"};
const core::NumberKey wall_radius_key{"dem.walls[].radius", core::required, NumberRule::positive(),
                                      "m", "cylinder: R_c"};
const core::FlagKey wall_inside_key{"dem.walls[].inside", true,
                                    "cylinder: particles inside (drum, pipe); false: outside"};
const core::NumberKey wall_axial_min_key{"dem.walls[].axial_min",
                                         core::computed_default("unbounded"), NumberRule::any(),
                                         "m", "cylinder: extent along the axis from point"};
const core::NumberKey wall_axial_max_key{"dem.walls[].axial_max",
                                         core::computed_default("unbounded"), NumberRule::any(),
                                         "m", "cylinder: extent along the axis from point"};
const core::FileKey wall_file_key{
    "dem.walls[].file",
    "mesh: gmsh .msh file (relative to the case file): a surface mesh, or a volume mesh with "
    "boundary"};
const core::TextKey wall_boundary_key{"dem.walls[].boundary", "",
                                      "mesh: physical group of faces; \"\" for a surface mesh"};
const core::FlagKey wall_wear_key{
    "dem.walls[].wear", false,
    "mesh: accumulate impact wear (thesis Eq. A.3) and write wear_<name>.vtu"};

// ---- [[dem.flux]]
// ---------------------------------------------------------------------------------
const core::TextKey flux_name_key{"dem.flux[].name", core::computed_default("\"flux<i>\""),
                                  "name in fluxes.csv / fluxes.h5"};
const core::ChoiceKey flux_type_key{
    "dem.flux[].type", {"rectangle", "mesh"}, "rectangle", "the surface's geometry"};
const core::VectorKey flux_center_key{"dem.flux[].center", core::required, NumberRule::any(), "m",
                                      "rectangle: centre c"};
const core::VectorKey flux_u_key{"dem.flux[].half_u", core::required, NumberRule::any(), "m",
                                 "rectangle: edge half-vector u"};
const core::VectorKey flux_v_key{"dem.flux[].half_v", core::required, NumberRule::any(), "m",
                                 "rectangle: edge half-vector v (not parallel to u); normal u × v"};
const core::FileKey flux_file_key{"dem.flux[].file",
                                  "mesh: gmsh .msh file; normal by the right-hand rule of each "
                                  "triangle"};
const core::TextKey flux_boundary_key{"dem.flux[].boundary", "",
                                      "mesh: physical group of faces; \"\": all triangles"};

dem::Material read_base_material(io::CaseFile& c) {
  dem::Material m;
  m.name = "default";
  m.young_modulus = c.get(young_key);
  m.poisson_ratio = c.get(poisson_key);
  return m;
}

dem::Material read_material(io::CaseFile& c, std::size_t i, const std::string& name,
                            const dem::Material& base) {
  dem::Material m;
  m.name = name;
  m.young_modulus = c.get(material_young_key.at(i), base.young_modulus);
  m.poisson_ratio = c.get(material_poisson_key.at(i), base.poisson_ratio);
  return m;
}

dem::PairProperties read_base_pair(io::CaseFile& c) {
  dem::PairProperties p;
  p.restitution = c.get(restitution_key);
  p.friction = c.get(friction_key);
  p.rolling_friction = c.get(rolling_key);
  return p;
}

dem::PairProperties read_pair(io::CaseFile& c, std::size_t i, const dem::PairProperties& base) {
  dem::PairProperties p;
  p.restitution = c.get(pair_restitution_key.at(i), base.restitution);
  p.friction = c.get(pair_friction_key.at(i), base.friction);
  p.rolling_friction = c.get(pair_rolling_key.at(i), base.rolling_friction);
  return p;
}

int material_index(io::CaseFile& c, const core::TextKey& key, const dem::MaterialTable& table) {
  const std::string name = c.get(key);
  const int m = table.find(name);
  if (m < 0) {
    std::vector<std::string> names;
    for (int i = 0; i < table.size(); ++i) names.push_back(table.material(i).name);
    c.fail(key.key,
           fmt::format("unknown material '{}' (materials: {})", name, fmt::join(names, ", ")));
  }
  return m;
}

void read_motion(io::CaseFile& c, std::size_t i, dem::Wall& w, const Vec3& centre) {
  w.motion.velocity = c.get(wall_velocity_key.at(i));
  w.motion.angular_velocity = c.get(wall_spin_key.at(i));
  w.motion.center = c.get(wall_center_key.at(i), centre);
}

dem::Wall read_wall(io::CaseFile& c, std::size_t i, const dem::MaterialTable& table) {
  const std::string type = c.get(wall_type_key.at(i));
  dem::Wall w;
  if (type == "plane") {
    const Vec3 point = c.get(wall_point_key.at(i));
    const Vec3 normal = c.get(wall_normal_key.at(i));
    if (!(normal.norm() > 0)) c.fail(wall_normal_key.at(i).key, "the normal must not be zero");
    w = dem::Wall::plane(point, normal);
    read_motion(c, i, w, point);
  } else if (type == "cylinder") {
    const Vec3 point = c.get(wall_point_key.at(i));
    const Vec3 axis = c.get(wall_axis_key.at(i));
    if (!(axis.norm() > 0)) c.fail(wall_axis_key.at(i).key, "the axis must not be zero");
    const double radius = c.get(wall_radius_key.at(i));
    w = dem::Wall::cylinder(point, axis, radius, c.get(wall_inside_key.at(i)));
    if (const auto lo = c.get_optional(wall_axial_min_key.at(i))) w.axial_min = *lo;
    if (const auto hi = c.get_optional(wall_axial_max_key.at(i))) w.axial_max = *hi;
    read_motion(c, i, w, point);
  } else {
    const std::filesystem::path file = c.get(wall_file_key.at(i));
    const std::string boundary = c.get(wall_boundary_key.at(i));
    try {
      w = dem::Wall::triangles(
          std::make_shared<dem::TriangleSurface>(dem::TriangleSurface::from_gmsh(file, boundary)));
    } catch (const core::InputError& e) {
      c.fail(wall_file_key.at(i).key, e.what());
    }
    w.record_wear = c.get(wall_wear_key.at(i));
    read_motion(c, i, w, Vec3::Zero());
  }
  w.material = material_index(c, wall_material_key.at(i), table);
  return w;
}

void read_flux(io::CaseFile& c, std::size_t i, dem::FluxCounter& fluxes) {
  const std::string name = c.get(flux_name_key.at(i), fmt::format("flux{}", i));
  const std::string type = c.get(flux_type_key.at(i));
  if (type == "rectangle") {
    const Vec3 centre = c.get(flux_center_key.at(i));
    const Vec3 u = c.get(flux_u_key.at(i));
    const Vec3 v = c.get(flux_v_key.at(i));
    if (!(u.cross(v).norm() > 0)) {
      c.fail(flux_v_key.at(i).key, "half_u and half_v must not be parallel");
    }
    fluxes.add_surface(name, dem::rectangle_surface(centre, u, v));
  } else {
    const std::filesystem::path file = c.get(flux_file_key.at(i));
    try {
      fluxes.add_surface(
          name, std::make_shared<dem::TriangleSurface>(
                    dem::TriangleSurface::from_gmsh(file, c.get(flux_boundary_key.at(i)))));
    } catch (const core::InputError& e) {
      c.fail(flux_file_key.at(i).key, e.what());
    }
  }
}

}  // namespace

const core::KeyGroup& dem_key_group() {
  static const core::KeyGroup group = [] {
    core::KeyGroup g{
        "dem",
        "[dem]: discrete-element contacts between the particles and with walls (thesis App. A), "
        "the default material \"default\" and the DEM records",
        {contact_key.spec(), young_key.spec(), poisson_key.spec(), restitution_key.spec(),
         friction_key.spec(), rolling_key.spec(), tangential_damping_key.spec()}};
    dem::ContactLaws::for_each([&](auto law) {
      for (core::KeySpec& k : decltype(law)::parameter_keys()) g.keys.push_back(std::move(k));
    });
    for (const core::KeySpec& k :
         {particle_contacts_key.spec(), skin_key.spec(), max_impact_key.spec(),
          steps_per_contact_key.spec(), safety_key.spec(), overlap_key.spec(), analytic_key.spec(),
          analytic_every_key.spec(), summary_key.spec()}) {
      g.keys.push_back(k);
    }
    return g;
  }();
  return group;
}

const core::KeyGroup& dem_materials_key_group() {
  static const core::KeyGroup group{
      "dem_materials",
      "[[dem.materials]] (further materials; particles use \"default\" unless their release is "
      "listed) and [[dem.pairs]] (properties of a material pair)",
      {material_name_key.spec(), material_young_key.spec(), material_poisson_key.spec(),
       material_releases_key.spec(), pair_first_key.spec(), pair_second_key.spec(),
       pair_restitution_key.spec(), pair_friction_key.spec(), pair_rolling_key.spec()}};
  return group;
}

const core::KeyGroup& dem_walls_key_group() {
  static const core::KeyGroup group{
      "dem_walls",
      "[[dem.walls]]: walls of the contact model (a plane, a cylinder or a triangulated mesh)",
      {wall_name_key.spec(), wall_type_key.spec(), wall_material_key.spec(),
       wall_velocity_key.spec(), wall_spin_key.spec(), wall_center_key.spec(),
       wall_point_key.spec(), wall_normal_key.spec(), wall_axis_key.spec(), wall_radius_key.spec(),
       wall_inside_key.spec(), wall_axial_min_key.spec(), wall_axial_max_key.spec(),
       wall_file_key.spec(), wall_boundary_key.spec(), wall_wear_key.spec()}};
  return group;
}

const core::KeyGroup& dem_flux_key_group() {
  static const core::KeyGroup group{
      "dem_flux",
      "[[dem.flux]]: flux surfaces (thesis §A.4.2) that count the particles crossing them, +1 "
      "along the normal, −1 against it",
      {flux_name_key.spec(), flux_type_key.spec(), flux_center_key.spec(), flux_u_key.spec(),
       flux_v_key.spec(), flux_file_key.spec(), flux_boundary_key.spec()}};
  return group;
}

std::vector<const core::KeyGroup*> dem_key_groups() {
  return {&dem_key_group(), &dem_materials_key_group(), &dem_walls_key_group(),
          &dem_flux_key_group()};
}

std::unique_ptr<DemCase> read_dem_case(io::CaseFile& c, const particles::MreModel& model) {
  if (c.kind("dem") != io::ValueKind::table) return nullptr;
  auto dem = std::make_unique<DemCase>();

  // Materials: [dem] itself is the particles' default material "default"; more in
  // [[dem.materials]], pair properties in [[dem.pairs]].
  dem::MaterialTable table;
  const dem::Material base = read_base_material(c);
  const dem::PairProperties base_pair = read_base_pair(c);
  table.add(base, base_pair);
  for (std::size_t i = 0; i < c.table_count("dem.materials"); ++i) {
    const std::string name = c.get(material_name_key.at(i));
    if (table.find(name) >= 0)
      c.fail(material_name_key.at(i).key, fmt::format("material '{}' is defined twice", name));
    table.add(read_material(c, i, name, base), base_pair);
  }
  for (std::size_t i = 0; i < c.table_count("dem.pairs"); ++i) {
    const int a = material_index(c, pair_first_key.at(i), table);
    const int b = material_index(c, pair_second_key.at(i), table);
    table.set_pair(a, b, read_pair(c, i, base_pair));
  }

  dem::ContactModelSettings settings;
  settings.contact.law = c.get_model<dem::ContactLaws>(contact_key, "contact law");
  settings.contact.tangential_damping = c.get(tangential_damping_key);
  settings.contact.law.visit(
      [&](auto law) { decltype(law)::read_parameters(c, settings.contact); });
  settings.particle_contacts = c.get(particle_contacts_key);
  settings.skin = c.get(skin_key, 0.0);
  // The engine treats the added mass implicitly: the contact sees m_p + m_f/2 (Eq. A.2).
  settings.added_mass_density = model.forces.added_mass ? 0.5 * model.fluid.density : 0.0;

  dem->max_impact_speed = c.get(max_impact_key);
  dem->rule.steps_per_contact = static_cast<int>(c.get(steps_per_contact_key));
  dem->rule.safety_factor = c.get(safety_key);
  dem->overlap_tolerance = c.get(overlap_key);
  dem->summary_every = c.get(summary_key);

  // Materials of the releases: [[dem.materials]] releases = [indices of [[particles.release]]].
  const std::size_t releases = c.table_count("particles.release");
  dem->release_materials.assign(releases, 0);
  for (std::size_t i = 0; i < c.table_count("dem.materials"); ++i) {
    core::IntegerListKey key = material_releases_key.at(i);
    if (!c.has(key.key)) continue;
    key.max = static_cast<long long>(releases) - 1;
    for (long long r : c.get(key)) {
      dem->release_materials[static_cast<std::size_t>(r)] = static_cast<int>(i) + 1;
    }
  }

  // Analytic particles (thesis §A.4.1).
  if (c.has(analytic_key.key)) dem->analytic_ids = c.get(analytic_key);
  dem->analytic_every = c.get(analytic_every_key);

  // Walls and flux surfaces need the materials, then the model.
  std::vector<dem::Wall> walls;
  for (std::size_t i = 0; i < c.table_count("dem.walls"); ++i) {
    walls.push_back(read_wall(c, i, table));
    walls.back().name = c.get(wall_name_key.at(i), fmt::format("wall{}", i));
  }
  for (std::size_t i = 0; i < c.table_count("dem.flux"); ++i) read_flux(c, i, dem->fluxes);
  try {
    dem->model = std::make_unique<dem::ContactModel>(table, settings);
  } catch (const std::invalid_argument& e) {
    c.fail(restitution_key.key, e.what());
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

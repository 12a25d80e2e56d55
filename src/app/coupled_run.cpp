// The frozen-flow runner: particles tracked through a stored fluid solution on a mesh (thesis
// §4.6: the T-junction workflow), walls capturing the particles or, with particles.walls =
// "contact" and [dem], DEM contact walls. Outputs (all in the output directory):
//   fates.csv          t,injected,inside,lost,exited:<boundary>...,deposited:<boundary>...
//                      (every output.counts steps and at the end)
//   particles.csv      one row per particle at the end: id,status,boundary,t,x,y,z,vx,vy,vz,
//                      radius,x0,y0,z0 (crossing point and time for exited/deposited particles,
//                      last position for the others; x0.. the release point)
//   particles.pvd      index of particles/particles_NNNNNNNN.vtp (moving particles)
//   case.resolved.toml the case with every default filled in
#include "app/coupled_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include "app/dem_case.hpp"
#include "app/named_choice.hpp"
#include "app/particle_case.hpp"
#include "app/runners.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "core/timer.hpp"
#include "coupling/injection.hpp"
#include "coupling/mesh_boundaries.hpp"
#include "coupling/mesh_flow.hpp"
#include "coupling/mesh_walls.hpp"
#include "coupling/nodal_flow_state.hpp"
#include "coupling/particle_tracker.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/box_mesh.hpp"
#include "mesh/gmsh_reader.hpp"
#include "recovery/method.hpp"
#include "recovery/recovery.hpp"

namespace riley::app {

using io::NumberRule;

namespace {

constexpr std::array<std::string_view, 3> kRoles{"inlet", "outlet", "wall"};  // BoundaryRole order

// [mesh] file = "x.msh" (gmsh 4.1) or [mesh.box] (a box of tetrahedra; boundaries x_min … z_max).
mesh::Mesh read_mesh(io::CaseFile& c) {
  const bool has_file = c.has("mesh.file");
  const bool has_box = c.has("mesh.box");
  if (has_file == has_box) c.fail("mesh", "give either mesh.file (a gmsh .msh) or [mesh.box]");
  if (has_file) {
    const std::filesystem::path path = c.directory() / c.text("mesh.file");
    try {
      return mesh::read_gmsh(path);
    } catch (const core::InputError& e) {
      c.fail("mesh.file", e.what());
    } catch (const std::exception& e) {
      c.fail("mesh.file", e.what());
    }
  }
  mesh::BoxSpec spec;
  const std::vector<long long> cells = c.integer_list("mesh.box.cells", 1, 1000);
  if (cells.size() != 3) c.fail("mesh.box.cells", "expected 3 counts [nx, ny, nz]");
  spec.cells = {static_cast<int>(cells[0]), static_cast<int>(cells[1]), static_cast<int>(cells[2])};
  spec.lower = c.vector3("mesh.box.lower", Vec3::Zero(), NumberRule::any(), "m");
  spec.upper = c.vector3("mesh.box.upper", Vec3::Ones(), NumberRule::any(), "m");
  if ((spec.upper.array() <= spec.lower.array()).any()) {
    c.fail("mesh.box.upper", "each component must be > lower");
  }
  spec.jitter = c.number("mesh.box.jitter", 0.0, NumberRule::between(0.0, 0.3));
  spec.seed = static_cast<std::uint64_t>(c.integer("mesh.box.seed", 1, 0, 1'000'000'000));
  return mesh::make_box_mesh(spec);
}

// [boundaries] <name> = "inlet" | "outlet" | "wall", one entry per named boundary of the mesh.
// Walls capture the particles that reach them (deposit) or, with contact_walls, are DEM walls.
std::vector<coupling::BoundarySpec> read_boundaries(io::CaseFile& c, bool contact_walls) {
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

// The velocity of a stored solution (VTU of `riley run` fluid cases): its points must be the
// mesh's nodes.
std::vector<double> read_stored_velocity(io::CaseFile& c, const mesh::Mesh& mesh) {
  const std::filesystem::path path = c.directory() / c.text("flow.file");
  const std::string array = c.text("flow.velocity", "velocity");
  io::VtkFileContents vtu;
  try {
    vtu = io::read_vtk_xml(path);
  } catch (const std::exception& e) {
    c.fail("flow.file", e.what());
  }
  const auto nodes = static_cast<std::size_t>(mesh.node_count());
  if (vtu.point_count != nodes) {
    c.fail("flow.file", fmt::format("the stored flow has {} points and the mesh {} nodes: a flow "
                                    "from another mesh",
                                    vtu.point_count, nodes));
  }
  double extent = 0;
  for (mesh::Index n = 0; n < mesh.node_count(); ++n)
    extent = std::max(extent, mesh.node(n).norm());
  for (std::size_t n = 0; n < nodes; ++n) {
    const Vec3 stored(vtu.points[3 * n], vtu.points[3 * n + 1], vtu.points[3 * n + 2]);
    if ((stored - mesh.node(static_cast<mesh::Index>(n))).norm() >
        1e-9 * std::max(extent, 1e-300)) {
      c.fail("flow.file", fmt::format("point {} of the stored flow is not node {} of the mesh: a "
                                      "flow from another mesh (or another node order)",
                                      n, n));
    }
  }
  for (const io::DataArray& d : vtu.point_data) {
    if (d.name != array) continue;
    const auto* values = std::get_if<std::vector<double>>(&d.values);
    if (values == nullptr || d.components != 3) {
      c.fail("flow.velocity",
             fmt::format("point data '{}' is not a 3-component float array", array));
    }
    return *values;
  }
  std::string known;
  for (const io::DataArray& d : vtu.point_data) known += (known.empty() ? "" : ", ") + d.name;
  c.fail("flow.velocity", fmt::format("{} has no point data '{}' (it has: {})", path.string(),
                                      array, known.empty() ? "none" : known));
}

// The fluid state at the nodes: a stored velocity with recovered derivatives, or the nodal
// values of an analytic flow ([fluid.flow], for verification).
coupling::NodalFlowState read_flow_state(io::CaseFile& c, const mesh::Mesh& mesh,
                                         const particles::MreModel& model) {
  const bool has_file = c.has("flow.file");
  const bool has_analytic = c.has("fluid.flow");
  if (has_file == has_analytic) {
    c.fail("flow", "give either flow.file (a stored solution) or an analytic [fluid.flow]");
  }
  const bool laplacian = model.forces.faxen;
  if (has_analytic) {
    const std::unique_ptr<flows::FlowField> analytic = read_flow(c, model.fluid);
    return coupling::sample_flow_state(*analytic, mesh, 0.0, laplacian);
  }
  const std::vector<double> velocity = read_stored_velocity(c, mesh);
  std::vector<std::string_view> names;
  for (const auto& info : recovery::recovery_methods()) names.push_back(info.name);
  const std::string method = c.choice("flow.recovery", "ppr", names);
  auto recovery =
      recovery::make_recovery(recovery::parse_method(method, c.where("flow.recovery")), mesh);
  return coupling::recover_flow_state(*recovery, velocity, 0.0, laplacian);
}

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
    release.positions = c.vector3_list(key + ".positions", NumberRule::any(), "m");
    release.radius = c.number(key + ".radius", NumberRule::positive(), "m");
    release.density = c.number(key + ".density", NumberRule::positive(), "kg/m^3");
    release.time = c.number(key + ".time", start, NumberRule::any(), "s");
    releases.push_back(std::move(release));
  }
  return releases;
}

// The explicit drag of the Adams–Bashforth scheme is stable only for Δt < τ_p.
void check_time_step(io::CaseFile& c, const particles::MreModel& model, double time_step,
                     double smallest_radius, double density_of_smallest) {
  const double tau_p = particles::response_time(smallest_radius, density_of_smallest, model.fluid);
  if (time_step > tau_p) {
    c.fail("time.step", fmt::format("{} s exceeds the response time τ_p = {:.4g} s of the smallest "
                                    "particles (radius {} m): the explicit drag is unstable; use "
                                    "time.step < {:.3g} s",
                                    time_step, tau_p, smallest_radius, 0.2 * tau_p));
  }
}

std::string_view status_name(particles::ParticleStatus s) {
  switch (s) {
    case particles::ParticleStatus::active:
    case particles::ParticleStatus::outside:
      return "inside";
    case particles::ParticleStatus::exited:
      return "exited";
    case particles::ParticleStatus::deposited:
      return "deposited";
    case particles::ParticleStatus::lost:
      return "lost";
  }
  return "?";
}

class FrozenFlowOutputs {
 public:
  FrozenFlowOutputs(const std::filesystem::path& dir, const coupling::MeshBoundaries& boundaries)
      : dir_(dir),
        fates_(dir / "fates.csv", header(boundaries)),
        pvd_(dir / "particles.pvd"),
        vtp_dir_(dir / "particles") {
    std::filesystem::create_directories(vtp_dir_);
  }

  void write_counts(const coupling::ParticleTracker& t) {
    const coupling::FateCounts c = t.counts();
    fates_.field(t.time());
    fates_.field(static_cast<long long>(c.injected));
    fates_.field(static_cast<long long>(c.inside));
    fates_.field(static_cast<long long>(c.lost));
    for (std::size_t n : c.exited) fates_.field(static_cast<long long>(n));
    for (std::size_t n : c.deposited) fates_.field(static_cast<long long>(n));
    fates_.end_row();
    fates_.commit();
  }

  void write_vtp(const coupling::ParticleTracker& t, long step) {
    const particles::ParticleStore& s = t.integrator().particles();
    io::PolyData data;
    std::vector<double> velocity, radius;
    std::vector<std::int64_t> id;
    for (std::size_t p = 0; p < t.integrator().active_count(); ++p) {
      if (!s.moving(p)) continue;
      for (double v : {s.x[p], s.y[p], s.z[p]}) data.points.push_back(v);
      for (double v : {s.vx[p], s.vy[p], s.vz[p]}) velocity.push_back(v);
      radius.push_back(s.radius[p]);
      id.push_back(s.id[p]);
    }
    data.point_data.push_back({"id", 1, std::move(id)});
    data.point_data.push_back({"velocity", 3, std::move(velocity)});
    data.point_data.push_back({"radius", 1, std::move(radius)});
    const std::filesystem::path file = vtp_dir_ / fmt::format("particles_{:08d}.vtp", step);
    io::write_vtp(file, data);
    pvd_.add(t.time(), file);
  }

  // One row per released particle.
  void write_particles(const coupling::ParticleTracker& t) {
    io::CsvSeries out(dir_ / "particles.csv",
                      "id,status,boundary,t,x,y,z,vx,vy,vz,radius,x0,y0,z0");
    const particles::ParticleStore& s = t.integrator().particles();
    std::map<std::size_t, const coupling::FateRecord*> record_of;
    for (const coupling::FateRecord& r : t.fates().records()) record_of[r.index] = &r;
    // Release points in store order: the integrator sorts the releases by time (stably).
    std::vector<particles::Release> releases = t.releases();
    std::stable_sort(releases.begin(), releases.end(),
                     [](const auto& a, const auto& b) { return a.time < b.time; });
    std::vector<Vec3> start;
    for (const particles::Release& r : releases) {
      for (const Vec3& x : r.positions) start.push_back(x);
    }
    for (std::size_t p = 0; p < t.integrator().active_count(); ++p) {
      const auto it = record_of.find(p);
      const coupling::FateRecord* r = it == record_of.end() ? nullptr : it->second;
      out.field(static_cast<long long>(s.id[p]));
      out.field(status_name(s.status_of(p)));
      const int b = t.fates().boundary_of(p);
      out.field(b >= 0 ? std::string_view(t.boundaries().specs()[static_cast<std::size_t>(b)].name)
                       : std::string_view(""));
      out.field(r != nullptr ? r->time : t.time());
      const Vec3 x = r != nullptr ? r->position : Vec3(s.x[p], s.y[p], s.z[p]);
      const Vec3 v = r != nullptr ? r->velocity : Vec3(s.vx[p], s.vy[p], s.vz[p]);
      for (int d = 0; d < 3; ++d) out.field(x[d]);
      for (int d = 0; d < 3; ++d) out.field(v[d]);
      out.field(s.radius[p]);
      const Vec3 x0 = p < start.size() ? start[p] : Vec3::Constant(std::nan(""));
      for (int d = 0; d < 3; ++d) out.field(x0[d]);
      out.end_row();
    }
    out.commit();
  }

 private:
  static std::string header(const coupling::MeshBoundaries& b) {
    std::string h = "t,injected,inside,lost";
    for (const auto& s : b.specs()) h += ",exited:" + s.name;
    for (const auto& s : b.specs()) h += ",deposited:" + s.name;
    return h;
  }

  std::filesystem::path dir_;
  io::CsvSeries fates_;
  io::PvdSeries pvd_;
  std::filesystem::path vtp_dir_;
};

}  // namespace

int run_frozen_flow_case(io::CaseFile& c, const RunContext& context) {
  const double start = c.number("time.start", 0.0, NumberRule::any(), "s");
  const double end = c.number("time.end", NumberRule::any(), "s");
  const double dt = c.number("time.step", NumberRule::positive(), "s");
  if (end <= start) c.fail("time.end", "must be later than time.start");
  const long step_count = static_cast<long>(std::ceil((end - start) / dt - 1e-9));

  particles::MreModel model;
  model.fluid.density = c.number("fluid.density", NumberRule::positive(), "kg/m^3");
  model.fluid.kinematic_viscosity = c.number("fluid.viscosity", NumberRule::positive(), "m^2/s");
  model.forces = read_forces(c);
  model.history = read_history(c, dt);

  const mesh::Mesh mesh = read_mesh(c);
  // particles.walls: "deposit" (a particle reaching a wall stays there) or "contact" (the mesh's
  // walls are DEM walls with the contact law of [dem], thesis App. A).
  constexpr std::array<std::string_view, 2> kWalls{"deposit", "contact"};
  const bool contact_walls = c.choice("particles.walls", "deposit", kWalls) == "contact";
  if (contact_walls && c.kind("dem") != io::ValueKind::table) {
    c.fail("particles.walls",
           "\"contact\" needs a [dem] table with the contact law and its parameters "
           "(young_modulus, restitution, max_impact_speed, …: docs/case-reference/dem.md)");
  }
  const coupling::MeshBoundaries boundaries(mesh, read_boundaries(c, contact_walls));
  const coupling::NodalFlowState state = read_flow_state(c, mesh, model);
  coupling::MeshFlow flow(mesh);
  flow.set_steady(state);

  std::unique_ptr<DemCase> dem;  // contacts; declared first: it outlives the tracker
  coupling::ParticleTracker tracker(boundaries, flow, model, dt, start);
  // Point releases first, then the injections (each in time order; the store sorts by time).
  std::vector<particles::Release> all;
  for (std::size_t r = 0; const particles::Release& release : read_point_releases(c, start)) {
    tracker.add_release(release, c.where(fmt::format("particles.release[{}].positions", r++)));
    all.push_back(release);
  }
  for (std::size_t i = 0; i < c.table_count("injection"); ++i) {
    const coupling::InjectionSpec spec = read_injection(c, i, start, end);
    for (const particles::Release& r : coupling::make_injection(boundaries, spec)) {
      tracker.add_release(r, spec.where);
      all.push_back(r);
    }
  }
  if (tracker.planned_count() == 0) {
    c.fail("injection", "no particles: add an [[injection]] or a [[particles.release]]");
  }
  double smallest = std::numeric_limits<double>::infinity(), density = 0;
  for (const particles::Release& r : all) {
    const double a = r.radii.empty() ? r.radius : *std::min_element(r.radii.begin(), r.radii.end());
    if (a < smallest) {
      smallest = a;
      density = r.density;
    }
  }
  check_time_step(c, model, dt, smallest, density);
  // [dem]: particle–particle contacts (dem.particle_contacts) and, with particles.walls =
  // "contact", the mesh's walls; all particles have the default material of [dem].
  {
    ParticleCase particle_case;
    particle_case.model = model;
    particle_case.releases = all;
    dem = read_dem_case(c, particle_case);
  }
  if (dem) {
    if (contact_walls) coupling::add_contact_walls(boundaries, *dem->model, 0);
    tracker.set_contacts(dem->model.get(), dem->model->settings().particle_contacts);
  }
  const long counts_every = c.integer("output.counts", 10, 0, 1'000'000'000);
  const long vtp_every = c.integer("output.vtp", 100, 0, 1'000'000'000);
  c.reject_unknown_keys();

  core::info("riley: {} particles through a frozen flow on {} elements, {} steps of {} s",
             tracker.planned_count(), mesh.element_count(), step_count, dt);
  tracker.prepare();
  // Initial overlaps and a time step above the Hertz limit are refused before any output.
  if (dem) check_dem_start(*dem, tracker.integrator(), c, dt);
  prepare_output(c, context);
  FrozenFlowOutputs outputs(context.output_directory, boundaries);
  core::install_interrupt_handler();
  core::ProgressLine progress(start, end, !context.quiet);
  core::WallTimer timer;
  double particle_steps = 0;
  outputs.write_counts(tracker);
  if (vtp_every > 0) outputs.write_vtp(tracker, 0);
  tracker.run(std::numeric_limits<double>::infinity(), [&](const coupling::ParticleTracker& t) {
    const long step = t.integrator().step_count();
    particle_steps += static_cast<double>(t.counts().inside);
    const bool done = step >= step_count || core::interrupt_requested();
    if (done || (counts_every > 0 && step % counts_every == 0)) outputs.write_counts(t);
    if (vtp_every > 0 && (done || step % vtp_every == 0)) outputs.write_vtp(t, step);
    progress.update(t.time(), step);
    return !done;
  });
  progress.finish();
  outputs.write_particles(tracker);
  const coupling::FateCounts counts = tracker.counts();
  const double wall = timer.seconds();
  core::info(
      "riley: {} particles injected: {} inside, {} exited, {} deposited, {} lost; {:.3g} "
      "particle-steps/s",
      counts.injected, counts.inside, counts.total_exited(), counts.total_deposited(), counts.lost,
      wall > 0 ? particle_steps / wall : 0.0);
  core::info("riley: results in {}/", context.output_directory.string());
  if (core::interrupt_requested()) return 128 + core::interrupt_signal();
  return 0;
}

int run_coupled_case(io::CaseFile& c, const RunContext&) {
  c.fail("simulation.type",
         "type = \"coupled\" (fluid and particles advanced together, thesis Algorithm 5) is not "
         "available yet; solve the flow with type = \"fluid\" and track the particles through the "
         "stored solution with type = \"frozen_flow\"");
}

}  // namespace riley::app

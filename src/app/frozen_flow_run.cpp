// The frozen-flow runner ([simulation] type = "frozen_flow"): particles tracked through a stored
// fluid solution on a mesh (thesis §4.6: the T-junction workflow — solve the flow once, then many
// particle runs), walls capturing the particles or, with particles.walls = "contact" and [dem],
// DEM contact walls. Outputs (all in the output directory): those of app/tracking_outputs.hpp
// (fates.csv every output.counts steps and at the end, particles.csv, particles.pvd) and
// case.resolved.toml, the case with every default filled in.
#include "app/coupled_run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "app/particle_case.hpp"
#include "app/runners.hpp"
#include "app/tracking_case.hpp"
#include "app/tracking_outputs.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "core/timer.hpp"
#include "coupling/mesh_boundaries.hpp"
#include "coupling/mesh_flow.hpp"
#include "coupling/nodal_flow_state.hpp"
#include "coupling/particle_tracker.hpp"
#include "fem/fluid_case.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/box_mesh.hpp"
#include "recovery/method.hpp"
#include "recovery/recovery.hpp"

namespace riley::app {

using io::NumberRule;

namespace {

// [mesh] file = "x.msh" (gmsh 4.1) or [mesh.box] (a box of tetrahedra; boundaries x_min … z_max).
mesh::Mesh read_mesh(io::CaseFile& c) {
  const bool has_file = c.has("mesh.file");
  const bool has_box = c.has("mesh.box");
  if (has_file == has_box) c.fail("mesh", "give either mesh.file (a gmsh .msh) or [mesh.box]");
  if (has_file) {
    return fem::read_case_mesh(c, c.file_path("mesh.file"));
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

// The velocity of a stored solution (VTU of `riley run` fluid cases): its points must be the
// mesh's nodes.
std::vector<double> read_stored_velocity(io::CaseFile& c, const mesh::Mesh& mesh) {
  const std::filesystem::path path = c.file_path("flow.file");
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
  const bool contact_walls = read_contact_walls(c);
  const coupling::MeshBoundaries boundaries(mesh, read_boundary_roles(c, contact_walls));
  const coupling::NodalFlowState state = read_flow_state(c, mesh, model);
  coupling::MeshFlow flow(mesh);
  flow.set_steady(state);

  std::unique_ptr<DemCase> dem;  // contacts; declared first: it outlives the tracker
  coupling::ParticleTracker tracker(boundaries, flow, model, dt, start);
  dem = add_tracked_particles(c, tracker, boundaries, model, start, end, dt, contact_walls);
  const long counts_every = c.integer("output.counts", 10, 0, 1'000'000'000);
  const long vtp_every = c.integer("output.vtp", 100, 0, 1'000'000'000);
  c.reject_unknown_keys();

  core::info("riley: {} particles through a frozen flow on {} elements, {} steps of {} s",
             tracker.planned_count(), mesh.element_count(), step_count, dt);
  tracker.prepare();
  // Initial overlaps and a time step above the Hertz limit are refused before any output.
  if (dem) check_dem_start(*dem, tracker.integrator(), c, dt);
  prepare_output(c, context);
  TrackingOutputs outputs(context.output_directory, boundaries);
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
  const double wall = timer.seconds();  // the time loop (with its outputs), not the final write
  outputs.write_particles(tracker);
  const coupling::FateCounts counts = tracker.counts();
  core::info(
      "riley: {} particles injected: {} inside, {} exited, {} deposited, {} lost; time loop "
      "{:.3g} s wall, {:.3g} particle-steps/s",
      counts.injected, counts.inside, counts.total_exited(), counts.total_deposited(), counts.lost,
      wall, wall > 0 ? particle_steps / wall : 0.0);
  core::info("riley: results in {}/", context.output_directory.string());
  if (core::interrupt_requested()) return 128 + core::interrupt_signal();
  return 0;
}

}  // namespace riley::app

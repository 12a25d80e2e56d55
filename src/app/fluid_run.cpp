// The runner of [simulation] type = "fluid". Outputs (all in the output directory):
//   fluid.pvd           index of fluid/fluid_NNNNNNNN.vtu (velocity, pressure; binary VTU)
//   forces.csv          t,boundary,fx,fy,fz — force of the fluid on each [[output.forces]]
//                       boundary (N; N/m in 2D), from the reactions of the discrete equations
//   probes.csv          t,probe,x,y,z,ux,uy,uz,p at each [[output.probes]] point
//   solver.csv          per step: Picard iterations, residuals, linear iterations, times
//   case.resolved.toml  the case with every default filled in
// A failed step (diverging Picard iterations, a failed linear solve) stops the run with exit
// status 2; the outputs written so far stay, and last_good.vtu holds the last converged state.
#include "app/fluid_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "app/runners.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "core/timer.hpp"
#include "fem/fluid_case.hpp"
#include "fem/fluid_output.hpp"
#include "fem/fluid_solver.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh/point_locator.hpp"

namespace riley::app {

namespace {

struct LocatedProbe {
  fem::ProbeSpec spec;
  mesh::PointLocation location;
};

class FluidOutputs {
 public:
  FluidOutputs(const std::filesystem::path& dir, const fem::FluidCase& fc,
               std::vector<LocatedProbe> probes)
      : dir_(dir),
        spec_(fc.output),
        probes_(std::move(probes)),
        pvd_(dir / "fluid.pvd"),
        forces_(dir / "forces.csv", "t,boundary,fx,fy,fz"),
        probe_csv_(dir / "probes.csv", "t,probe,x,y,z,ux,uy,uz,p"),
        solver_csv_(dir / "solver.csv",
                    "t,step,picard_iterations,converged,first_residual,last_residual,"
                    "linear_iterations,assembly_s,setup_s,solve_s") {
    std::filesystem::create_directories(dir / "fluid");
  }

  void write_fields(const fem::FluidSolver& solver, long step) {
    const auto file = dir_ / "fluid" / fmt::format("fluid_{:08d}.vtu", step);
    io::write_vtu(file, fem::fluid_grid(solver));
    pvd_.add(solver.time(), file);
    last_fields_ = step;
  }

  void write_last_good(const fem::FluidSolver& solver) {
    io::write_vtu(dir_ / "last_good.vtu", fem::fluid_grid(solver));
  }

  void write_series(const fem::FluidSolver& solver) {
    const double t = solver.time();
    for (const std::string& boundary : spec_.force_boundaries) {
      const Vec3 f = solver.boundary_force(boundary);
      forces_.field(t);
      forces_.field(boundary);
      for (int i = 0; i < 3; ++i) forces_.field(f[i]);
      forces_.end_row();
    }
    forces_.commit();
    for (const LocatedProbe& p : probes_) {
      const fem::PointSample s = fem::sample_at(solver, p.location);
      probe_csv_.field(t);
      probe_csv_.field(p.spec.name);
      for (int i = 0; i < 3; ++i) probe_csv_.field(p.spec.position[i]);
      for (int i = 0; i < 3; ++i) probe_csv_.field(s.velocity[i]);
      probe_csv_.field(s.pressure);
      probe_csv_.end_row();
    }
    probe_csv_.commit();
  }

  void write_solver_row(double t, long step, const fem::PicardReport& r) {
    solver_csv_.field(t);
    solver_csv_.field(static_cast<long long>(step));
    solver_csv_.field(static_cast<long long>(r.iterations));
    solver_csv_.field(static_cast<long long>(r.converged ? 1 : 0));
    solver_csv_.field(r.residuals.empty() ? 0.0 : r.residuals.front());
    solver_csv_.field(r.residuals.empty() ? 0.0 : r.residuals.back());
    solver_csv_.field(static_cast<long long>(r.linear_iterations));
    solver_csv_.field(r.assembly_seconds);
    solver_csv_.field(r.setup_seconds);
    solver_csv_.field(r.solve_seconds);
    solver_csv_.end_row();
    solver_csv_.commit();
  }

  long last_fields() const { return last_fields_; }

 private:
  std::filesystem::path dir_;
  fem::FluidOutputSpec spec_;
  std::vector<LocatedProbe> probes_;
  io::PvdSeries pvd_;
  io::CsvSeries forces_, probe_csv_, solver_csv_;
  long last_fields_ = -1;
};

}  // namespace

int run_fluid_case(io::CaseFile& c, const RunContext& context) {
  fem::FluidCase fc = fem::read_fluid_case(c);
  c.reject_unknown_keys();

  // Everything that can be wrong with the input is checked before any output is written.
  const mesh::Mesh mesh = mesh::read_gmsh(fc.mesh_file, fc.mesh_options);
  const std::vector<fem::BoundaryCondition> conditions = fem::resolve_boundaries(c, fc, mesh);
  for (std::size_t k = 0; k < fc.output.force_boundaries.size(); ++k) {
    const std::string& name = fc.output.force_boundaries[k];
    const std::string key = fmt::format("output.forces[{}].boundary", k);
    const auto it =
        std::find_if(conditions.begin(), conditions.end(),
                     [&](const fem::BoundaryCondition& bc) { return bc.boundary == name; });
    if (it == conditions.end())
      c.fail(key, "no boundary named '" + name + "' in [fluid.boundaries]");
    if (it->type != fem::BoundaryType::no_slip && it->type != fem::BoundaryType::velocity) {
      c.fail(key, "forces are computed on velocity or no_slip boundaries (reactions); '" + name +
                      "' is of type " + std::string(fem::to_string(it->type)));
    }
  }
  std::vector<LocatedProbe> probes;
  if (!fc.output.probes.empty()) {
    const mesh::PointLocator locator(mesh);
    for (std::size_t k = 0; k < fc.output.probes.size(); ++k) {
      LocatedProbe p{fc.output.probes[k], locator.locate(fc.output.probes[k].position)};
      if (!p.location.found()) {
        c.fail(fmt::format("output.probes[{}].position", k), "the probe is outside the mesh");
      }
      probes.push_back(p);
    }
  }
  fem::FluidSolver solver(mesh, fc.settings, conditions);
  solver.set_time(fc.start_time);
  solver.set_initial_velocity(fc.initial_velocity);
  if (fc.initial_pressure) solver.set_initial_pressure(*fc.initial_pressure);

  core::info(
      "riley: fluid on {} ({} nodes, {} {}), {} unknowns; {} {}, {}",
      fc.mesh_file.filename().string(), mesh.node_count(), mesh.element_count(),
      mesh.dimension == 2 ? "triangles" : "tetrahedra", solver.unknown_count(),
      fc.settings.stabilization == fem::Stabilization::asgs ? "ASGS" : "OSS",
      fc.settings.steady ? "steady" : fmt::format("{} steps of {} s", fc.step_count, fc.time_step),
      solver.linear_solver_description());

  prepare_output(c, context);
  FluidOutputs outputs(context.output_directory, fc, std::move(probes));
  core::install_interrupt_handler();
  core::WallTimer timer;
  long picard_total = 0, linear_total = 0;

  // The solver keeps its last converged state when a step fails: that state is written out.
  auto fail = [&](const core::SolverError& e, long step, double failed_time) {
    outputs.write_last_good(solver);
    throw core::SolverError(
        fmt::format("step {} (t = {} s): {}; the last converged state (t = {} s) "
                    "is in {}/last_good.vtu",
                    step, failed_time, e.what(), solver.time(), context.output_directory.string()));
  };

  if (fc.settings.steady) {
    fem::PicardReport report;
    try {
      report = solver.solve_steady();
    } catch (const core::SolverError& e) {
      fail(e, 0, solver.time());
    }
    picard_total += report.iterations;
    linear_total += report.linear_iterations;
    outputs.write_solver_row(solver.time(), 0, report);
    outputs.write_series(solver);
    outputs.write_fields(solver, 0);
  } else {
    outputs.write_fields(solver, 0);
    core::ProgressLine progress(fc.start_time, fc.end_time, !context.quiet);
    for (long step = 1; step <= fc.step_count; ++step) {
      const double dt = std::min(fc.time_step, fc.end_time - solver.time());
      fem::PicardReport report;
      try {
        report = solver.advance(dt);
      } catch (const core::SolverError& e) {
        progress.finish();
        fail(e, step, solver.time() + dt);
      }
      picard_total += report.iterations;
      linear_total += report.linear_iterations;
      outputs.write_solver_row(solver.time(), step, report);
      if (step % fc.output.forces_every == 0 || step == fc.step_count) outputs.write_series(solver);
      const bool last = step == fc.step_count || core::interrupt_requested();
      if (last || (fc.output.every > 0 && step % fc.output.every == 0)) {
        outputs.write_fields(solver, step);
      }
      progress.update(solver.time(), step);
      if (core::interrupt_requested()) break;
    }
    progress.finish();
  }
  core::info("riley: {} at t = {} s in {:.3g} s wall: {} Picard iterations, {} linear iterations",
             core::interrupt_requested() ? "interrupted" : "done", solver.time(), timer.seconds(),
             picard_total, linear_total);
  core::info("riley: results in {}/", context.output_directory.string());
  if (core::interrupt_requested()) return 128 + core::interrupt_signal();
  return 0;
}

}  // namespace riley::app

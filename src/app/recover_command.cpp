#include "app/recover_command.hpp"

#include <omp.h>

#include <filesystem>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/timer.hpp"
#include "fem/fluid_output.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh/quality.hpp"
#include "recovery/error_norms.hpp"
#include "recovery/recovery.hpp"
#include "recovery/test_fields.hpp"
#include "recovery/velocity_derivatives.hpp"

namespace riley::app {
int run_recover_command(const RecoverOptions& options) {
  // Check every option before reading the mesh.
  const recovery::TestField field = recovery::parse_test_field(options.field, "--field");
  const recovery::Method method = recovery::parse_method(options.method, "--method");
  if (options.output.empty())
    throw core::InputError("--output", "an output file OUT.vtu is required");
  if (std::filesystem::path(options.output).extension() != ".vtu") {
    throw core::InputError("--output",
                           "the output must be a .vtu file, got \"" + options.output + "\"");
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);
  if (options.quiet) core::set_verbosity(core::Verbosity::quiet);

  const mesh::Mesh m = mesh::read_gmsh(options.mesh_file);
  if (m.dimension != 3) {
    throw core::InputError(options.mesh_file,
                           "riley recover needs a 3D mesh of tetrahedra (the test fields are 3D)");
  }
  core::info("mesh {}:\n{}", options.mesh_file,
             mesh::format_quality_report(mesh::quality_report(m), m.dimension));

  const recovery::NodalTestField exact = recovery::evaluate_at_nodes(field, m.coordinates);
  core::WallTimer timer;
  const auto recovery = recovery::make_recovery(method, m);
  const double setup = timer.seconds();
  timer.restart();
  const recovery::VelocityDerivatives d =
      recovery::recover_velocity_derivatives(*recovery, exact.velocity, true);
  const double pass = timer.seconds();

  const std::vector<double> volumes = mesh::nodal_volumes(m);
  const auto convective = recovery::relative_errors(d.convective, exact.convective, 3, volumes);
  const auto laplacian = recovery::relative_errors(d.laplacian, exact.laplacian, 3, volumes);
  const auto gradient = recovery::relative_errors(d.gradient, exact.gradient, 9, volumes);
  const recovery::RecoveryReport report = recovery->report();
  core::info("{}", report.summary());
  if (report.fallback_nodes > 0) {
    core::warn("ppr fell back to the standard method at {} of {} nodes", report.fallback_nodes,
               report.nodes);
  }
  core::info("setup {:.3f} s, recovery pass (gradient + Laplacian) {:.3f} s", setup, pass);
  core::info("field \"{}\", errors (thesis Eq. 4.92-4.94):  E2  E_max", recovery::to_string(field));
  core::info("  velocity gradient   {:.4e}  {:.4e}", gradient.e2, gradient.e_max);
  core::info("  convective term     {:.4e}  {:.4e}", convective.e2, convective.e_max);
  core::info("  velocity Laplacian  {:.4e}  {:.4e}", laplacian.e2, laplacian.e_max);

  io::UnstructuredGrid grid = fem::mesh_grid(m);
  grid.point_data.push_back({"velocity", 3, exact.velocity});
  grid.point_data.push_back({"velocity_gradient", 9, d.gradient});
  grid.point_data.push_back({"convective_term", 3, d.convective});
  grid.point_data.push_back({"velocity_laplacian", 3, d.laplacian});
  grid.point_data.push_back({"vorticity", 3, d.vorticity});
  grid.point_data.push_back({"convective_term_exact", 3, exact.convective});
  grid.point_data.push_back({"velocity_laplacian_exact", 3, exact.laplacian});
  io::write_vtu(options.output, grid);
  core::info("wrote {}", options.output);
  return 0;
}

}  // namespace riley::app

#include "recovery/convergence_study.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "mesh/box_mesh.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh/gmsh_runner.hpp"
#include "recovery/velocity_derivatives.hpp"

namespace riley::recovery {

std::string_view to_string(MeshFamily family) {
  switch (family) {
    case MeshFamily::irregular:
      return "irregular";
    case MeshFamily::regular_conformal:
      return "regular_conformal";
    case MeshFamily::regular_nonconformal:
      return "regular_nonconformal";
  }
  return "unknown";
}

MeshFamily parse_mesh_family(std::string_view name) {
  for (const MeshFamily f :
       {MeshFamily::irregular, MeshFamily::regular_conformal, MeshFamily::regular_nonconformal}) {
    if (to_string(f) == name) return f;
  }
  throw core::InputError(
      "--family",
      "unknown mesh family \"" + std::string(name) +
          "\" (expected \"irregular\", \"regular_conformal\" or \"regular_nonconformal\")");
}

mesh::Mesh make_study_mesh(MeshFamily family, int n, const std::filesystem::path& geo_file,
                           const std::filesystem::path& work_directory) {
  if (family == MeshFamily::irregular) {
    std::filesystem::create_directories(work_directory);
    const auto msh = work_directory / ("cube_L4_n" + std::to_string(n) + ".msh");
    if (!std::filesystem::exists(msh)) {
      mesh::GmshJob job;
      job.geo_file = geo_file;
      job.msh_file = msh;
      job.numbers = {{"L", 4.0}, {"n", static_cast<double>(n)}};
      job.threads = 1;  // deterministic meshes
      mesh::run_gmsh(job);
    }
    return mesh::read_gmsh(msh);
  }
  mesh::BoxSpec spec;
  spec.cells = {n, n, n};
  spec.upper = Vec3(4, 4, 4);
  spec.split = family == MeshFamily::regular_conformal ? mesh::BoxSplit::kuhn_six
                                                       : mesh::BoxSplit::five_uniform;
  return mesh::make_box_mesh(spec);
}

double mean_element_size(const mesh::Mesh& mesh) {
  double volume = 0.0;
  for (const double v : mesh.element_volumes) volume += v;
  const double mean = volume / mesh.element_count();
  return mesh.dimension == 3 ? std::cbrt(6.0 * std::sqrt(2.0) * mean)
                             : std::sqrt(4.0 * mean / std::sqrt(3.0));
}

LevelResult run_study_level(const mesh::Mesh& mesh, int n, TestField field,
                            std::span<const Method> methods, const RecoveryOptions& options) {
  LevelResult level;
  level.n = n;
  level.nodes = mesh.node_count();
  level.elements = mesh.element_count();
  level.h = mean_element_size(mesh);
  const NodalTestField exact = evaluate_at_nodes(field, mesh.coordinates);
  const std::vector<double> volumes = mesh::nodal_volumes(mesh);
  for (const Method method : methods) {
    MethodResult result;
    result.method = method;
    core::WallTimer timer;
    const auto recovery = make_recovery(method, mesh, options);
    result.setup_seconds = timer.seconds();
    timer.restart();
    const VelocityDerivatives d = recover_velocity_derivatives(*recovery, exact.velocity, true);
    result.pass_seconds = timer.seconds();
    result.gradient = relative_errors(d.gradient, exact.gradient, 9, volumes);
    result.convective = relative_errors(d.convective, exact.convective, 3, volumes);
    result.laplacian = relative_errors(d.laplacian, exact.laplacian, 3, volumes);
    result.report = recovery->report();
    level.methods.push_back(result);
  }
  return level;
}

double observed_order(double error_coarse, double error_fine, double h_coarse, double h_fine) {
  return std::log(error_coarse / error_fine) / std::log(h_coarse / h_fine);
}

}  // namespace riley::recovery

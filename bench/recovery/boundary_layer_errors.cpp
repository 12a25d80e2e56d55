// Where the recovery error sits: E₂ (thesis Eq. 4.92) of the Laplacian and the convective term
// split into the nodes within 1.5 cells of the boundary of [0, 4]³ and the interior nodes, each
// relative to the norm of the exact field over all nodes (so the two parts add in quadrature).
// With --jitter F the interior nodes of the regular families are displaced at random by up to
// F cells (mesh::BoxSpec::jitter), to test whether an effect survives small perturbations.
//   boundary_layer_errors FAMILY FIELD METHOD [--jitter F] n1 n2 ...
//   e.g. boundary_layer_errors regular_nonconformal ethier ffc 8 16 32
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "mesh/box_mesh.hpp"
#include "mesh/mesh.hpp"
#include "recovery/convergence_study.hpp"
#include "recovery/velocity_derivatives.hpp"

using namespace riley;
using namespace riley::recovery;

namespace {

struct SplitError {
  double all = 0.0, boundary_layer = 0.0, interior = 0.0;
};

// Volume-weighted relative L² error, split by `interior[a]`.
SplitError split_error(std::span<const double> approximate, std::span<const double> exact,
                       std::span<const double> volumes, const std::vector<bool>& interior) {
  double error[2] = {0.0, 0.0}, norm = 0.0;
  for (std::size_t a = 0; a < volumes.size(); ++a) {
    for (int c = 0; c < 3; ++c) {
      const double e = approximate[3 * a + c] - exact[3 * a + c];
      error[interior[a] ? 1 : 0] += volumes[a] * e * e;
      norm += volumes[a] * exact[3 * a + c] * exact[3 * a + c];
    }
  }
  return {std::sqrt((error[0] + error[1]) / norm), std::sqrt(error[0] / norm),
          std::sqrt(error[1] / norm)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    fmt::print(stderr,
               "usage: boundary_layer_errors FAMILY FIELD METHOD [--jitter F] n1 [n2 ...]\n");
    return 2;
  }
  try {
    const MeshFamily family = parse_mesh_family(argv[1]);
    const TestField field = parse_test_field(argv[2]);
    const Method method = parse_method(argv[3]);
    const char* source = std::getenv("RILEY_SOURCE_DIR");
    const std::filesystem::path geo =
        std::filesystem::path(source != nullptr ? source : RILEY_SOURCE_DIR_DEFAULT) /
        "examples/recovery/cube.geo";
    const auto work = std::filesystem::temp_directory_path() / "riley_boundary_layer_errors";
    int first_level = 4;
    double jitter = 0.0;
    if (std::string(argv[4]) == "--jitter" && argc > 6) {
      jitter = std::stod(argv[5]);
      first_level = 6;
    }
    fmt::print("n,quantity,e2_all,e2_boundary_layer,e2_interior\n");
    for (int k = first_level; k < argc; ++k) {
      const int n = std::stoi(argv[k]);
      mesh::BoxSpec spec;
      spec.cells = {n, n, n};
      spec.upper = Vec3(4.0, 4.0, 4.0);
      spec.split = family == MeshFamily::regular_conformal ? mesh::BoxSplit::kuhn_six
                                                           : mesh::BoxSplit::five_uniform;
      spec.jitter = jitter;
      const mesh::Mesh m = jitter > 0.0 && family != MeshFamily::irregular
                               ? mesh::make_box_mesh(spec)
                               : make_study_mesh(family, n, geo, work);
      const NodalTestField exact = evaluate_at_nodes(field, m.coordinates);
      const auto recovery = make_recovery(method, m);
      const VelocityDerivatives d = recover_velocity_derivatives(*recovery, exact.velocity, true);
      const std::vector<double> volumes = mesh::nodal_volumes(m);
      const double layer = 1.5 * 4.0 / n;
      std::vector<bool> interior(static_cast<std::size_t>(m.node_count()));
      for (mesh::Index a = 0; a < m.node_count(); ++a) {
        const Vec3 x = m.node(a);
        const double distance = std::min({x[0], x[1], x[2], 4.0 - x[0], 4.0 - x[1], 4.0 - x[2]});
        interior[static_cast<std::size_t>(a)] = distance > layer;
      }
      for (const auto& [name, approximate, exact_values] :
           {std::tuple{"laplacian", &d.laplacian, &exact.laplacian},
            std::tuple{"convective", &d.convective, &exact.convective}}) {
        const SplitError e = split_error(*approximate, *exact_values, volumes, interior);
        fmt::print("{},{},{:.4e},{:.4e},{:.4e}\n", n, name, e.all, e.boundary_layer, e.interior);
      }
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "boundary_layer_errors: {}\n", e.what());
    return 1;
  }
  return 0;
}

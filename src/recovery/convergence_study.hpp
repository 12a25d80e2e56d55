#pragma once
// The recovery study of thesis §4.4.2: nodal values of an analytic field on the cube [0, 4]³,
// recovered with each method on three mesh families, errors E₂ and E_max (Eq. 4.92–4.94) of the
// convective term u·∇u, the Laplacian Δu and the gradient, orders from successive levels.
// Used by the verification tests (coarse levels) and by bench/recovery/recovery_study (all).
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "mesh/mesh.hpp"
#include "recovery/error_norms.hpp"
#include "recovery/recovery.hpp"
#include "recovery/test_fields.hpp"

namespace riley::recovery {

enum class MeshFamily {
  irregular,          // gmsh (HXT) unstructured tetrahedra, size 4/n (examples/recovery/cube.geo)
  regular_conformal,  // n³ cubes, Kuhn cut into 6 tetrahedra each (mesh::BoxSplit::kuhn_six)
  regular_nonconformal,  // n³ cubes, the same 5-tetrahedra cut in each
                         // (mesh::BoxSplit::five_uniform)
};

std::string_view to_string(MeshFamily family);
MeshFamily parse_mesh_family(std::string_view name);

// The level-n mesh of a family on [0, 4]³. Irregular meshes are made by gmsh from `geo_file`
// (cube.geo) into `work_directory` (reused when already there).
mesh::Mesh make_study_mesh(MeshFamily family, int n, const std::filesystem::path& geo_file,
                           const std::filesystem::path& work_directory);

// Mesh size h: the edge of the regular tetrahedron with the mean element volume (the thesis'
// measure of mesh size, §4.9), (6√2 |Ω|/N_e)^{1/3}.
double mean_element_size(const mesh::Mesh& mesh);

struct MethodResult {
  Method method = Method::standard;
  ErrorNorms gradient;
  ErrorNorms convective;
  ErrorNorms laplacian;
  RecoveryReport report;
  double setup_seconds = 0.0;
  double pass_seconds = 0.0;  // gradient + Laplacian
};

struct LevelResult {
  int n = 0;
  Index nodes = 0;
  Index elements = 0;
  double h = 0.0;
  std::vector<MethodResult> methods;
};

LevelResult run_study_level(const mesh::Mesh& mesh, int n, TestField field,
                            std::span<const Method> methods, const RecoveryOptions& options = {});

// Observed order log(e_coarse/e_fine)/log(h_coarse/h_fine).
double observed_order(double error_coarse, double error_fine, double h_coarse, double h_fine);

}  // namespace riley::recovery

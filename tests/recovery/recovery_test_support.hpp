#pragma once
// Meshes and nodal fields shared by the recovery tests.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mesh/box_mesh.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh/gmsh_runner.hpp"
#include "recovery/convergence_study.hpp"

namespace riley::recovery::support {

inline std::filesystem::path scratch_directory() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("riley_test_recovery_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path source_dir() {
  const char* dir = std::getenv("RILEY_SOURCE_DIR");
  return dir != nullptr ? std::filesystem::path(dir) : std::filesystem::path(RILEY_TEST_SOURCE_DIR);
}

inline std::filesystem::path cube_geo() {
  return source_dir() / "examples" / "recovery" / "cube.geo";
}

// A level of a study family on [0, 4]³ (irregular meshes come from gmsh, cached per process).
inline mesh::Mesh study_mesh(MeshFamily family, int n) {
  return make_study_mesh(family, n, cube_geo(), scratch_directory());
}

// Nodal values of f (3 components per node) on the mesh nodes.
inline std::vector<double> nodal_field(const mesh::Mesh& m,
                                       const std::function<Vec3(const Vec3&)>& f) {
  std::vector<double> values(3 * static_cast<std::size_t>(m.node_count()));
  for (mesh::Index a = 0; a < m.node_count(); ++a) {
    const Vec3 v = f(m.node(a));
    for (int i = 0; i < 3; ++i) values[3 * a + i] = v[i];
  }
  return values;
}

}  // namespace riley::recovery::support

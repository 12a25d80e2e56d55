#pragma once
// Helpers shared by the mesh tests: a scratch directory per test process, text files, and
// meshes made on the fly by gmsh from the .geo files of examples/recovery/.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>

#include "mesh/gmsh_runner.hpp"

namespace riley::mesh::testing {

inline std::filesystem::path scratch_directory() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("riley_test_mesh_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_text(const std::string& name, std::string_view text) {
  const auto path = scratch_directory() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::filesystem::path source_dir() {
  const char* dir = std::getenv("RILEY_SOURCE_DIR");
  return dir != nullptr ? std::filesystem::path(dir) : std::filesystem::path(RILEY_TEST_SOURCE_DIR);
}

// Meshes examples/recovery/<geo> with gmsh into the scratch directory (cached per process).
inline std::filesystem::path gmsh_mesh(const std::string& geo,
                                       const std::map<std::string, double>& numbers,
                                       int dimension = 3) {
  std::string name = geo;
  for (const auto& [k, v] : numbers) name += "_" + k + std::to_string(v);
  name += ".msh";
  const auto out = scratch_directory() / name;
  if (!std::filesystem::exists(out)) {
    GmshJob job;
    job.geo_file = source_dir() / "examples" / "recovery" / geo;
    job.msh_file = out;
    job.dimension = dimension;
    job.numbers = numbers;
    run_gmsh(job);
  }
  return out;
}

}  // namespace riley::mesh::testing

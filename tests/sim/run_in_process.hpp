#pragma once
// Running a case in-process through the simulation core (sim::run_case, the path `riley run`
// takes), and reading what it wrote.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/case_file.hpp"
#include "sim/run_case.hpp"

namespace riley::test {

#ifdef RILEY_TEST_SOURCE_DIR
// The source tree (examples, docs): $RILEY_SOURCE_DIR, or where the test was built from.
inline std::filesystem::path source_directory() {
  const char* dir = std::getenv("RILEY_SOURCE_DIR");
  return dir != nullptr ? std::filesystem::path(dir) : std::filesystem::path(RILEY_TEST_SOURCE_DIR);
}
#endif

// The scratch directory of this test program (created, kept).
inline std::filesystem::path sim_directory() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("riley_sim_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// A fresh directory `name` in it for one run's outputs (emptied).
inline std::filesystem::path sim_scratch(const std::string& name) {
  const std::filesystem::path dir = sim_directory() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

// [boundaries] of a box mesh (mesh.box or examples/recovery/cube.geo) with every face a wall.
inline std::string box_walls() {
  std::string text = "[boundaries]\n";
  for (const char* face : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"}) {
    text += std::string(face) + " = \"wall\"\n";
  }
  return text;
}

// Runs the case `text` with its outputs in `out`; returns the exit status.
inline int run_in_process(const std::string& text, const std::filesystem::path& out,
                          std::vector<std::string> overrides = {}) {
  overrides.push_back("output.directory=\"" + out.string() + "\"");
  io::CaseFile c = io::CaseFile::parse(text, "case.toml", overrides);
  return sim::run_case(c, sim::RunSettings{true, 0});
}

// A CSV file as columns by header name.
inline std::map<std::string, std::vector<std::string>> read_columns(
    const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream s(line); std::getline(s, line, ',');) names.push_back(line);
  std::map<std::string, std::vector<std::string>> columns;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string field;
    for (std::size_t k = 0; k < names.size() && std::getline(s, field, ','); ++k) {
      columns[names[k]].push_back(field);
    }
  }
  return columns;
}

inline std::vector<double> numbers(const std::vector<std::string>& fields) {
  std::vector<double> x;
  for (const std::string& f : fields) x.push_back(std::stod(f));
  return x;
}

}  // namespace riley::test

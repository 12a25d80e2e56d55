#include "mesh/gmsh_runner.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace riley::mesh {
namespace {

// Single-quoted for /bin/sh, with embedded single quotes escaped.
std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

const char* algorithm_option(GmshAlgorithm3D algorithm) {
  switch (algorithm) {
    case GmshAlgorithm3D::hxt:
      return "hxt";
    case GmshAlgorithm3D::delaunay:
      return "del3d";
    case GmshAlgorithm3D::frontal:
      return "front3d";
  }
  return "hxt";
}

}  // namespace

bool gmsh_available() {
  return std::system("gmsh --version > /dev/null 2>&1") == 0;
}

namespace {

void run_command(const std::string& command, const std::filesystem::path& input,
                 const std::filesystem::path& output, const std::filesystem::path& log) {
  std::filesystem::remove(output);
  const int status = std::system(command.c_str());
  if (status != 0 || !std::filesystem::exists(output)) {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    throw core::SolverError(fmt::format("gmsh failed (status {}) on {}: {}\n{}", status,
                                        input.string(), command, text.str()));
  }
}

}  // namespace

void convert_msh(const std::filesystem::path& input, const std::filesystem::path& output,
                 MshEncoding encoding) {
  if (!std::filesystem::exists(input))
    throw core::InputError(input.string(), "the mesh file does not exist");
  const std::filesystem::path log = output.string() + ".log";
  const std::string command =
      fmt::format("gmsh {} -save -format msh41{} -v 2 -o {} > {} 2>&1", shell_quote(input.string()),
                  encoding == MshEncoding::binary ? " -bin" : "", shell_quote(output.string()),
                  shell_quote(log.string()));
  run_command(command, input, output, log);
}

void run_gmsh(const GmshJob& job) {
  if (!std::filesystem::exists(job.geo_file)) {
    throw core::InputError(job.geo_file.string(), "the .geo file does not exist");
  }
  std::string command = fmt::format("gmsh {} -{} -format msh41 -v 2",
                                    shell_quote(job.geo_file.string()), job.dimension);
  if (job.dimension == 3) command += fmt::format(" -algo {}", algorithm_option(job.algorithm));
  if (job.encoding == MshEncoding::binary) command += " -bin";
  if (job.characteristic_length_factor != 1.0)
    command += fmt::format(" -clscale {}", job.characteristic_length_factor);
  command += fmt::format(" -nt {}", job.threads);
  for (const auto& [name, value] : job.numbers) {
    command += fmt::format(" -setnumber {} {}", shell_quote(name), value);
  }
  const std::filesystem::path log = job.msh_file.string() + ".log";
  command += fmt::format(" -o {} > {} 2>&1", shell_quote(job.msh_file.string()),
                         shell_quote(log.string()));
  run_command(command, job.geo_file, job.msh_file, log);
}

}  // namespace riley::mesh

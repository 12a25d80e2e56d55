#pragma once
// Runs the gmsh program (gmsh 4.x command line) to mesh a .geo file: for tests that create
// meshes on the fly in a temporary directory, and for the mesh scripts of the examples.
#include <filesystem>
#include <map>
#include <string>

namespace riley::mesh {

enum class GmshAlgorithm3D {
  hxt,       // gmsh -algo hxt: parallel Delaunay (fast, recommended for large meshes)
  delaunay,  // gmsh -algo del3d
  frontal    // gmsh -algo front3d
};

enum class MshEncoding { ascii, binary };

struct GmshJob {
  std::filesystem::path geo_file;
  std::filesystem::path msh_file;
  int dimension = 3;                                 // -2 or -3
  GmshAlgorithm3D algorithm = GmshAlgorithm3D::hxt;  // used when dimension = 3
  MshEncoding encoding = MshEncoding::ascii;
  std::map<std::string, double> numbers;      // -setnumber NAME VALUE (geo parameters)
  double characteristic_length_factor = 1.0;  // -clscale
  int threads = 1;                            // -nt
};

// True when a `gmsh` executable is on the PATH.
bool gmsh_available();

// Runs gmsh and checks that it produced the .msh file (MSH 4.1). Throws core::SolverError with
// gmsh's exit status and the log file path when gmsh fails.
void run_gmsh(const GmshJob& job);

// Re-writes an existing .msh file (as MSH 4.1, ASCII or binary) without re-meshing.
void convert_msh(const std::filesystem::path& input, const std::filesystem::path& output,
                 MshEncoding encoding);

}  // namespace riley::mesh

#pragma once
// `riley recover MESH.msh --field sines|ethier --method NAME --output OUT.vtu`: sets the nodal
// values of an analytic velocity field on a gmsh mesh (thesis Eq. 4.95 "sines", or
// Ethier–Steinman at t = 0), recovers its derivatives with the named method (thesis §4.4) and
// writes the point fields velocity, velocity_gradient (9 components, row i = ∂u_i/∂x_j),
// convective_term (u·∇u), velocity_laplacian, vorticity, and the exact convective term and
// Laplacian for comparison, to a .vtu file. The errors E₂ and E_max (thesis Eq. 4.92–4.94) and
// the method's report go to stderr.
#include <string>

namespace riley::app {

struct RecoverOptions {
  std::string mesh_file;        // gmsh MSH 4.1, tetrahedra
  std::string field = "sines";  // "sines" or "ethier"
  std::string method = "ppr";   // "standard", "l2", "ppr", "ffc"
  std::string output;           // the .vtu file to write
  bool quiet = false;           // no report on stderr
  int threads = 0;              // OpenMP threads (0: OpenMP's default)
};

// Returns 0 on success. Bad input (unknown field or method, a bad mesh, an output that is not
// .vtu) throws core::InputError; a failed solve throws core::SolverError.
int run_recover_command(const RecoverOptions& options);

}  // namespace riley::app

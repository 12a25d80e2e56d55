#pragma once
// Reading a fluid case ([simulation] type = "fluid") from a case file: every key through the
// typed io::CaseFile accessors, with its default, unit and rule. The keys are documented in
// docs/case-reference/fluid.md. Values that need the mesh (boundary names, parabolic inlet
// profiles) are checked by resolve_boundaries() once the mesh is read.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fem/fluid_settings.hpp"
#include "io/case_file.hpp"
#include "mesh/mesh.hpp"
#include "mesh/mesh_builder.hpp"

namespace riley::fem {

// A velocity inlet given as a profile over the boundary, resolved against the mesh.
enum class VelocityProfile { uniform, parabolic, circular };

struct BoundarySpec {
  std::string name;
  std::string key;  // "fluid.boundaries.<name>", for messages
  BoundaryType type = BoundaryType::no_slip;
  VectorExpression value = constant_vector(0, 0, 0);  // constant or expression
  VelocityProfile profile = VelocityProfile::uniform;
  double max_velocity = 0.0;      // parabolic/circular: the peak speed (m/s)
  std::optional<Vec3> direction;  // parabolic/circular: the flow direction (default: inward)
};

struct ProbeSpec {
  std::string name;
  Vec3 position = Vec3::Zero();
};

struct FluidOutputSpec {
  long every = 0;         // VTU every N steps (0: the first and last state only)
  long forces_every = 1;  // forces.csv and probes.csv every N steps
  std::vector<std::string> force_boundaries;
  std::vector<ProbeSpec> probes;
};

struct FluidCase {
  std::filesystem::path mesh_file;
  mesh::BuildOptions mesh_options;
  FluidSettings settings;
  std::vector<BoundarySpec> boundaries;
  VectorExpression initial_velocity = constant_vector(0, 0, 0);
  std::optional<Expression> initial_pressure;
  // fluid.initial.fields: a .vtu of an earlier run to start from (replaces the two above).
  std::optional<std::filesystem::path> initial_fields;
  double start_time = 0.0;
  double end_time = 0.0;
  double time_step = 0.0;
  long step_count = 0;  // 0 in steady mode (one solve)
  FluidOutputSpec output;
};

FluidCase read_fluid_case(io::CaseFile& c);

// The declared keys (docs/case-reference/fluid.md, `riley keys`).
const core::FileKey& mesh_file_key();  // also the mesh of frozen_flow runs
const core::KeyGroup& fluid_key_group();
const core::KeyGroup& fluid_solver_key_group();
const core::KeyGroup& fluid_boundary_key_group();
const core::KeyGroup& fluid_output_key_group();

class FluidSolver;
// Sets the solver's initial state from the case: the expressions of [fluid.initial], or the
// fields file (errors name the key fluid.initial.fields and the file), and logs where it came
// from.
void set_case_initial_state(const io::CaseFile& c, const FluidCase& fc, FluidSolver& solver);

// Reads the gmsh file `path` given by the case key mesh.file; an unreadable or invalid mesh is
// an error that names the case file's key as well as the mesh file (and its line).
mesh::Mesh read_case_mesh(const io::CaseFile& c, const std::filesystem::path& path,
                          const mesh::BuildOptions& options = {});

// Checks the boundary names against the mesh (errors at the key's place in the case file; every
// named boundary of the mesh needs a condition) and turns profiles into expressions.
std::vector<BoundaryCondition> resolve_boundaries(const io::CaseFile& c, const FluidCase& fc,
                                                  const mesh::Mesh& mesh);

}  // namespace riley::fem

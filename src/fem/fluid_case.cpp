#include "fem/fluid_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/log.hpp"
#include "fem/fluid_solver.hpp"
#include "fem/fluid_state_file.hpp"
#include "fem/linear_solver.hpp"
#include "io/run_keys.hpp"
#include "mesh/gmsh_reader.hpp"

namespace riley::fem {
namespace {

using core::NumberRule;
using io::ValueKind;

constexpr core::NamedChoices<Stabilization, 2> kStabilizations{"stabilization", {"asgs", "oss"}};
constexpr core::NamedChoices<ProjectionMass, 2> kProjections{"projection",
                                                             {"consistent", "lumped"}};
constexpr core::NamedChoices<ViscousResidual, 2> kViscousResiduals{"viscous residual",
                                                                   {"dropped", "projected_stress"}};
constexpr core::NamedChoices<Predictor, 2> kPredictors{"predictor",
                                                       {"previous", "constant_acceleration"}};
constexpr core::NamedChoices<VelocityProfile, 3> kProfiles{"profile",
                                                           {"uniform", "parabolic", "circular"}};
constexpr core::NamedChoices<mesh::ElementSizeDefinition, 2> kElementSizes{
    "element size", {"longest_edge", "equal_volume_regular_simplex"}};

const FluidSettings kSettings{};

// ---- [mesh] -----------------------------------------------------------------------------------
const core::ChoiceKey element_size_key{
    "mesh.element_size", core::names_of(kElementSizes.names), "longest_edge",
    "the element size h of the stabilization parameters τ₁, τ₂ (thesis Eq. 4.40–4.41): the "
    "longest edge, or the edge of the regular simplex with the element's area/volume"};

// ---- [fluid] ------------------------------------------------------------------------------------
const core::ChoiceKey rheology_key{
    "fluid.rheology", core::names_of(rheology_models.names), "newtonian",
    "the viscosity model (thesis Eq. 4.103–4.106); the particle forces of coupled runs need "
    "\"newtonian\""};
const core::NumberKey consistency_key{"fluid.consistency", core::required, NumberRule::positive(),
                                      "Pa s^n",
                                      "K in μ_eff = K γ̇ⁿ⁻¹ (+ τ₀/γ̇) (power_law, herschel_bulkley)"};
const core::NumberKey flow_index_key{"fluid.flow_index", core::required,
                                     NumberRule::between(0.05, 3.0), "",
                                     "n (< 1: shear thinning) (power_law, herschel_bulkley)"};
const core::NumberKey regularization_key{
    "fluid.regularization_rate", 1e-3, NumberRule::positive(), "1/s",
    "γ̇₀ (Eq. 4.106): below it the viscosity is μ_eff(γ̇₀) (power_law, herschel_bulkley)"};
const core::NumberKey yield_key{"fluid.yield_stress", core::required, NumberRule::non_negative(),
                                "Pa", "τ₀ (herschel_bulkley)"};
const core::OtherKey body_force_key{
    "fluid.body_force",
    core::KeyType::vector_or_table,
    "m/s^2",
    "[0, 0, 0]",
    "[fx, fy, fz] or {x = \"…\", y = \"…\", z = \"…\"}",
    "f per unit mass: a vector or a table of expressions in x, y, z, t"};

// ---- [fluid.solver] -----------------------------------------------------------------------------
const core::ChoiceKey stabilization_key{
    "fluid.solver.stabilization", core::names_of(kStabilizations.names), "asgs",
    "\"asgs\" (algebraic subgrid scales) or \"oss\" (orthogonal subscales, thesis Eq. 4.47)"};
const core::ChoiceKey projection_key{"fluid.solver.projection", core::names_of(kProjections.names),
                                     "consistent",
                                     "mass matrix of the L² projection Π of the OSS method"};
const core::ChoiceKey viscous_key{
    "fluid.solver.viscous_residual", core::names_of(kViscousResiduals.names), "projected_stress",
    "the viscous term of the ASGS residual on P1 elements: ∇·Π(2ν∇ˢu_h) from the previous "
    "iterate, or dropped (the plain method)"};
const core::FlagKey dynamic_key{
    "fluid.solver.dynamic_subscales", kSettings.dynamic_subscales,
    "tracks the time derivative of the subscales (thesis §4.3); needs steady = false"};
const core::ChoiceKey predictor_key{
    "fluid.solver.predictor", core::names_of(kPredictors.names), "previous",
    "the first Picard iterate of a step: u^n, or u^n + Δt u̇^n (the converged step is the same; "
    "docs/benchmarks/fluid.md, \"Predictor\")"};
const core::FlagKey steady_key{"fluid.solver.steady", kSettings.steady,
                               "solve the steady equations once instead of stepping in time"};
const core::NumberKey picard_tolerance_key{
    "fluid.solver.picard_tolerance", kSettings.picard_tolerance, NumberRule::between(1e-14, 0.5),
    "", "Picard stop: ‖R_i‖ ≤ tol ‖R_0‖ or ‖δu‖ ≤ tol ‖u‖"};
const core::IntegerKey max_picard_key{
    "fluid.solver.max_picard_iterations",          kSettings.max_picard_iterations, 1, 10000, "",
    "Picard iterations per step (or steady solve)"};
const core::IntegerKey anderson_key{
    "fluid.solver.anderson_depth",
    kSettings.anderson_depth,
    0,
    20,
    "",
    "Anderson acceleration of the Picard iterations: the previous increments mixed in (0: none)"};
const core::FlagKey fail_key{
    "fluid.solver.fail_if_not_converged", kSettings.fail_if_not_converged,
    "true: a step that reaches max_picard_iterations stops the run; false: a warning"};
const core::NumberKey bossak_key{
    "fluid.solver.bossak_alpha", -0.3, NumberRule::between(-0.5, 0.0), "",
    "α_B of the Bossak scheme; γ = ½ − α_B keeps it second order; the first step is backward "
    "Euler"};
const core::TextKey petsc_key{
    "fluid.solver.petsc_options", kDefaultFluidSolverOptions,
    "PETSc options of the linear solver (KSP/PC) as on a PETSc command line, for this solver "
    "only; -mat_type aij|baij chooses the storage (default: baij with PETSc's ILU)"};

// ---- [fluid.boundaries.NAME] --------------------------------------------------------------------
const core::ChoiceKey boundary_type_key{
    "fluid.boundaries.<name>.type", core::names_of(boundary_types.names), "no_slip",
    "u = u_D, u = 0, traction-free σ·n = 0, σ·n = t (Eq. 4.15c), u·n = 0, or the do-nothing "
    "ν ∂u/∂n − p n = 0 (Heywood, Rannacher & Turek 1996; Schäfer–Turek)"};
const core::ChoiceKey profile_key{
    "fluid.boundaries.<name>.profile", core::names_of(kProfiles.names), "uniform",
    "velocity only: value, or U 4s(1−s) (2D) / U 16 s(1−s) r(1−r) (3D) over a plane "
    "rectangular inlet, or U (1 − (r/R)²) over a circular one"};
const core::OtherKey boundary_value_key{
    "fluid.boundaries.<name>.value",
    core::KeyType::vector_or_table,
    "m/s or Pa",
    "required for a uniform velocity; [0, 0, 0] for traction",
    "[x, y, z] or {x = \"…\", …}",
    "velocity (m/s) or traction (Pa): a vector or expressions in x, y, z, t (missing: 0)"};
const core::NumberKey max_velocity_key{"fluid.boundaries.<name>.max_velocity", core::required,
                                       NumberRule::any(), "m/s",
                                       "U, the peak speed of a parabolic or circular profile"};
const core::VectorKey direction_key{"fluid.boundaries.<name>.direction",
                                    core::computed_default("the inward normal"), NumberRule::any(),
                                    "", "flow direction of a profile (normalized; not zero)"};

// ---- [fluid.initial]
// -----------------------------------------------------------------------------
const core::OtherKey initial_velocity_key{
    "fluid.initial.velocity",      core::KeyType::vector_or_table, "m/s", "[0, 0, 0]",
    "[x, y, z] or {x = \"…\", …}", "initial velocity u(x, t₀)"};
const core::OtherKey initial_pressure_key{"fluid.initial.pressure",
                                          core::KeyType::number_or_string,
                                          "Pa",
                                          "none (0)",
                                          "a number or an expression",
                                          "initial pressure, a start value for the iterations"};
const core::FileKey initial_fields_key{
    "fluid.initial.fields",
    "start from the fields of an earlier run (a .vtu of Riley, relative to the case file) "
    "instead of velocity and pressure: copied on the same mesh, P1-interpolated on another"};

// ---- [output] of the fluid ----------------------------------------------------------------------
const core::IntegerKey every_key{"output.every",
                                 0,
                                 0,
                                 std::numeric_limits<int>::max(),
                                 "steps",
                                 "VTU fields every N steps (0: the first and last state only)"};
const core::IntegerKey forces_every_key{
    "output.forces_every",
    1,
    1,
    std::numeric_limits<int>::max(),
    "steps",
    "rows of forces.csv and probes.csv every N steps (and at the last step)"};
const core::TextKey force_boundary_key{
    "output.forces[].boundary", core::required,
    "a velocity or no_slip boundary: the force of the fluid on it (N; N/m in 2D) to forces.csv"};
const core::TextKey probe_name_key{"output.probes[].name", core::computed_default("\"probe<i>\""),
                                   "the probe's name in probes.csv"};
const core::VectorKey probe_position_key{"output.probes[].position", core::required,
                                         NumberRule::any(), "m", "the point (inside the mesh)"};

// A vector given as [x, y, z] numbers, or as a table {x = "expr", y = "expr", z = "expr"}
// (missing components are 0; numbers are allowed in the table too).
VectorExpression read_vector(io::CaseFile& c, const core::OtherKey& k, const Vec3& fallback) {
  const std::string& key = k.key;
  if (c.kind(key) == ValueKind::table) {
    VectorExpression v;
    const char* names[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      const std::string component = key + "." + names[i];
      if (c.kind(component) == ValueKind::number) {
        v[i] = Expression::constant(c.number(component, NumberRule::any(), k.unit));
      } else {
        v[i] = Expression::parse(c.text(component, "0"), c.where(component));
      }
    }
    return v;
  }
  const Vec3 x = c.vector3(key, fallback, NumberRule::any(), k.unit);
  return constant_vector(x.x(), x.y(), x.z());
}

// A scalar given as a number or an expression string.
Expression read_scalar(io::CaseFile& c, const core::OtherKey& k) {
  if (c.kind(k.key) == ValueKind::text) return Expression::parse(c.text(k.key), c.where(k.key));
  return Expression::constant(c.number(k.key, NumberRule::any(), k.unit));
}

BoundarySpec read_boundary(io::CaseFile& c, const std::string& name) {
  BoundarySpec b;
  b.name = name;
  b.key = "fluid.boundaries." + name;
  b.type = c.get(boundary_type_key.at(name), boundary_types);
  if (b.type == BoundaryType::velocity) {
    b.profile = c.get(profile_key.at(name), kProfiles);
    if (b.profile == VelocityProfile::uniform) {
      if (!c.has(boundary_value_key.at(name).key)) {
        c.fail(b.key,
               "a velocity boundary needs 'value' (a vector [x, y, z] in m/s, or a table "
               "of expressions {x = \"...\", y = \"...\", z = \"...\"}) or a 'profile'");
      }
      core::OtherKey value = boundary_value_key.at(name);
      value.unit = "m/s";
      b.value = read_vector(c, value, Vec3::Zero());
    } else {
      b.max_velocity = c.get(max_velocity_key.at(name));
      if (c.has(direction_key.at(name).key)) {
        const Vec3 d = c.get(direction_key.at(name), Vec3::Zero());
        if (d.norm() == 0.0) c.fail(direction_key.at(name).key, "the direction must not be zero");
        b.direction = d.normalized();
      }
    }
  } else if (b.type == BoundaryType::traction) {
    core::OtherKey value = boundary_value_key.at(name);
    value.unit = "Pa";
    b.value = read_vector(c, value, Vec3::Zero());
  }
  return b;
}

}  // namespace

mesh::Mesh read_case_mesh(const io::CaseFile& c, const std::filesystem::path& path,
                          const mesh::BuildOptions& options) {
  try {
    return mesh::read_gmsh(path, options);
  } catch (const std::exception& e) {
    c.fail("mesh.file", e.what());
  }
}

void set_case_initial_state(const io::CaseFile& c, const FluidCase& fc, FluidSolver& solver) {
  if (!fc.initial_fields) {
    solver.set_initial_velocity(fc.initial_velocity);
    if (fc.initial_pressure) solver.set_initial_pressure(*fc.initial_pressure);
    return;
  }
  FluidState state;
  FluidStateTransfer transfer;
  try {
    state = read_fluid_state(*fc.initial_fields, solver.mesh(), &transfer);
  } catch (const std::exception& e) {
    c.fail("fluid.initial.fields", e.what());
  }
  solver.set_initial_state(state.velocity, state.pressure, state.acceleration);
  const std::string how =
      transfer.same_mesh
          ? std::string("the same mesh")
          : fmt::format("interpolated from {} nodes{}", transfer.file_nodes,
                        transfer.outside_nodes == 0
                            ? std::string()
                            : fmt::format("; {} nodes up to {:.3g} m outside it took the value at "
                                          "its nearest point",
                                          transfer.outside_nodes, transfer.max_outside_distance));
  core::info("riley: initial state from {} ({}; {}{})", fc.initial_fields->string(), how,
             state.acceleration.empty() ? "no acceleration: the first step is backward Euler"
                                        : "with its acceleration",
             state.pressure.empty() ? "; no pressure" : "");
}

const core::FileKey& mesh_file_key() {
  static const core::FileKey key{
      "mesh.file",
      "gmsh mesh, MSH 4.1 (ASCII or binary), relative to the case file: triangles (2D) or "
      "tetrahedra (3D), boundary faces in named physical groups (the boundaries); degenerate or "
      "inverted elements are an error (frozen_flow: or [mesh.box])"};
  return key;
}

const core::KeyGroup& fluid_key_group() {
  static const core::KeyGroup group{
      "fluid",
      "The fluid of a fluid or coupled run: [mesh], [fluid] (physics), [fluid.initial]",
      {mesh_file_key().spec(), element_size_key.spec(), rheology_key.spec(), consistency_key.spec(),
       flow_index_key.spec(), regularization_key.spec(), yield_key.spec(), body_force_key.spec(),
       initial_velocity_key.spec(), initial_pressure_key.spec(), initial_fields_key.spec()}};
  return group;
}

const core::KeyGroup& fluid_solver_key_group() {
  static const core::KeyGroup group{
      "fluid_solver",
      "[fluid.solver]: the numerical method (P1/P1 VMS, Bossak, Picard, PETSc)",
      {stabilization_key.spec(), projection_key.spec(), viscous_key.spec(), dynamic_key.spec(),
       steady_key.spec(), predictor_key.spec(), picard_tolerance_key.spec(), max_picard_key.spec(),
       anderson_key.spec(), fail_key.spec(), bossak_key.spec(), petsc_key.spec()}};
  return group;
}

const core::KeyGroup& fluid_boundary_key_group() {
  static const core::KeyGroup group{
      "fluid_boundaries",
      "[fluid.boundaries.NAME]: one table per boundary (gmsh physical group of boundary faces) "
      "of the mesh",
      {boundary_type_key.spec(), profile_key.spec(), boundary_value_key.spec(),
       max_velocity_key.spec(), direction_key.spec()}};
  return group;
}

const core::KeyGroup& fluid_output_key_group() {
  static const core::KeyGroup group{
      "fluid_output",
      "[output] of the fluid (fluid.pvd, forces.csv, probes.csv, solver.csv)",
      {every_key.spec(), forces_every_key.spec(), force_boundary_key.spec(), probe_name_key.spec(),
       probe_position_key.spec()}};
  return group;
}

FluidCase read_fluid_case(io::CaseFile& c) {
  FluidCase fc;
  fc.mesh_file = c.get(mesh_file_key());
  fc.mesh_options.element_size = c.get(element_size_key, kElementSizes);

  // Physics.
  FluidSettings& s = fc.settings;
  s.rheology.density = c.get(io::fluid_density_key());
  s.rheology.model = c.get(rheology_key, rheology_models);
  if (s.rheology.model == RheologyModel::newtonian) {
    s.rheology.viscosity = c.get(io::fluid_viscosity_key());
  } else {
    s.rheology.consistency = c.get(consistency_key);
    s.rheology.flow_index = c.get(flow_index_key);
    s.rheology.regularization_rate = c.get(regularization_key);
    if (s.rheology.model == RheologyModel::herschel_bulkley) {
      s.rheology.yield_stress = c.get(yield_key);
    }
    // ν at γ̇₀, the largest (shear thinning) viscosity: used for reports only.
    s.rheology.viscosity = s.rheology.kinematic_viscosity(s.rheology.regularization_rate);
  }
  s.body_force = read_vector(c, body_force_key, Vec3::Zero());

  // Numerical method.
  s.stabilization = c.get(stabilization_key, kStabilizations);
  s.oss_projection = c.get(projection_key, kProjections);
  s.viscous_residual = c.get(viscous_key, kViscousResiduals);
  s.dynamic_subscales = c.get(dynamic_key);
  s.predictor = c.get(predictor_key, kPredictors);
  s.steady = c.get(steady_key);
  s.picard_tolerance = c.get(picard_tolerance_key);
  s.max_picard_iterations = static_cast<int>(c.get(max_picard_key));
  s.anderson_depth = static_cast<int>(c.get(anderson_key));
  s.fail_if_not_converged = c.get(fail_key);
  s.bossak = BossakParameters::second_order(c.get(bossak_key));
  s.petsc_options = c.get(petsc_key);
  try {
    parse_petsc_options(s.petsc_options);
  } catch (const core::InputError& e) {
    c.fail(petsc_key.key, e.what());
  }
  if (s.steady && s.dynamic_subscales) {
    c.fail(dynamic_key.key, "dynamic subscales need a transient run (steady = false)");
  }

  // Boundaries.
  for (const std::string& name : c.table_keys("fluid.boundaries")) {
    fc.boundaries.push_back(read_boundary(c, name));
  }
  if (fc.boundaries.empty()) {
    c.fail("fluid.boundaries",
           "no boundary conditions: add [fluid.boundaries.<name>] tables, one "
           "per boundary (gmsh physical group) of the mesh");
  }

  // Initial state: expressions, or the fields of an earlier run (fluid_state_file.hpp).
  if (c.has(initial_fields_key.key)) {
    for (const core::OtherKey* other : {&initial_velocity_key, &initial_pressure_key}) {
      if (c.has(other->key)) {
        c.fail(other->key,
               "give either fluid.initial.fields (the fields of an earlier run) or "
               "fluid.initial.velocity/pressure, not both");
      }
    }
    fc.initial_fields = c.get(initial_fields_key);
  } else {
    // (Not read with fields: the resolved case would then hold both.)
    fc.initial_velocity = read_vector(c, initial_velocity_key, Vec3::Zero());
    if (c.has(initial_pressure_key.key)) {
      fc.initial_pressure = read_scalar(c, initial_pressure_key);
    }
  }

  // Time.
  fc.start_time = c.get(io::time_start_key());
  if (!s.steady) {
    fc.end_time = c.get(io::time_end_key());
    fc.time_step = c.get(io::time_step_key());
    if (fc.end_time <= fc.start_time) c.fail("time.end", "time.end must be after time.start");
    const double steps = (fc.end_time - fc.start_time) / fc.time_step;
    if (steps > 1e10) {
      c.fail("time.step", fmt::format("{:.3g} steps is too many (at most 1e10)", steps));
    }
    fc.step_count = static_cast<long>(std::ceil(steps - 1e-9));
  }

  // Outputs.
  fc.output.every = c.get(every_key);
  fc.output.forces_every = c.get(forces_every_key);
  for (std::size_t k = 0; k < c.table_count("output.forces"); ++k) {
    fc.output.force_boundaries.push_back(c.get(force_boundary_key.at(k)));
  }
  for (std::size_t k = 0; k < c.table_count("output.probes"); ++k) {
    ProbeSpec p;
    p.name = c.get(probe_name_key.at(k), fmt::format("probe{}", k));
    p.position = c.get(probe_position_key.at(k));
    fc.output.probes.push_back(p);
  }
  return fc;
}

namespace {

// Profiles over a planar inlet whose normal is a coordinate axis: the other coordinates are
// scaled to [0, 1] over the inlet's bounding box.
VectorExpression profile_expression(const io::CaseFile& c, const BoundarySpec& b,
                                    const mesh::Mesh& mesh, const mesh::NamedGroup& group) {
  Vec3 lower = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 upper = -lower;
  Vec3 normal = Vec3::Zero();
  for (const mesh::Index f : group.members) {
    normal += mesh.face_normal(f) * mesh.boundary_face_areas[f];
    for (const mesh::Index node : mesh.face_nodes(f)) {
      lower = lower.cwiseMin(mesh.node(node));
      upper = upper.cwiseMax(mesh.node(node));
    }
  }
  normal.normalize();
  int axis = 0;
  for (int i = 1; i < mesh.dimension; ++i) {
    if (std::abs(normal[i]) > std::abs(normal[axis])) axis = i;
  }
  if (std::abs(normal[axis]) < 1.0 - 1e-6 ||
      (upper[axis] - lower[axis]) > 1e-9 * (upper - lower).norm()) {
    c.fail(b.key + ".profile",
           "a '" + std::string(kProfiles.name(b.profile)) +
               "' profile needs a plane inlet normal to a coordinate axis (boundary '" + b.name +
               "' is not); give the velocity as expressions instead");
  }
  const Vec3 direction = b.direction.value_or(-normal);
  const char* coordinate[3] = {"x", "y", "z"};
  std::string shape;
  if (b.profile == VelocityProfile::parabolic) {
    // 2D: 4 s(1 − s); 3D: 16 s(1 − s) r(1 − r) (rectangular duct, Schäfer & Turek 1996).
    shape = "1";
    for (int i = 0; i < mesh.dimension; ++i) {
      if (i == axis) continue;
      const double lo = lower[i], width = upper[i] - lower[i];
      shape += fmt::format("*4*(({0} - ({1:.17g}))/{2:.17g})*(1 - ({0} - ({1:.17g}))/{2:.17g})",
                           coordinate[i], lo, width);
    }
  } else {
    // Circular inlet: 1 − (r/R)², centre and R from the bounding box.
    const Vec3 centre = 0.5 * (lower + upper);
    double radius = 0.0;
    std::string r2 = "0";
    for (int i = 0; i < mesh.dimension; ++i) {
      if (i == axis) continue;
      radius = std::max(radius, 0.5 * (upper[i] - lower[i]));
      r2 += fmt::format(" + ({0} - ({1:.17g}))^2", coordinate[i], centre[i]);
    }
    shape = fmt::format("max(0, 1 - ({})/{:.17g})", r2, radius * radius);
  }
  VectorExpression v;
  for (int i = 0; i < 3; ++i) {
    const double component = b.max_velocity * direction[i];
    v[i] = component == 0.0
               ? Expression::constant(0.0)
               : Expression::parse(fmt::format("{:.17g}*{}", component, shape), c.where(b.key));
  }
  return v;
}

}  // namespace

std::vector<BoundaryCondition> resolve_boundaries(const io::CaseFile& c, const FluidCase& fc,
                                                  const mesh::Mesh& mesh) {
  std::string known;
  for (const auto& group : mesh.boundaries) known += (known.empty() ? "" : ", ") + group.name;
  if (known.empty()) known = "none";
  std::vector<BoundaryCondition> conditions;
  for (const BoundarySpec& b : fc.boundaries) {
    const mesh::NamedGroup* group = mesh.find_boundary(b.name);
    if (!group) {
      c.fail(b.key, fmt::format("the mesh {} has no boundary named '{}' (its boundaries: {})",
                                fc.mesh_file.filename().string(), b.name, known));
    }
    BoundaryCondition bc{b.name, b.type, b.value};
    if (b.type == BoundaryType::velocity && b.profile != VelocityProfile::uniform) {
      bc.value = profile_expression(c, b, mesh, *group);
    }
    conditions.push_back(std::move(bc));
  }
  for (const auto& group : mesh.boundaries) {
    const bool named = std::any_of(fc.boundaries.begin(), fc.boundaries.end(),
                                   [&](const BoundarySpec& b) { return b.name == group.name; });
    if (!named) {
      c.fail("fluid.boundaries",
             fmt::format("the mesh boundary '{}' has no condition: add [fluid.boundaries.{}] with "
                         "type = {}",
                         group.name, group.name, boundary_type_choices()));
    }
  }
  return conditions;
}

}  // namespace riley::fem

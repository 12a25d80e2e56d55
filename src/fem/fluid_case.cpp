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
#include "mesh/gmsh_reader.hpp"

namespace riley::fem {
namespace {

using io::NumberRule;
using io::ValueKind;

template <class Enum, std::size_t N>
Enum read_named(io::CaseFile& c, const std::string& key, Enum fallback,
                const std::array<std::string_view, N>& names) {
  const std::string value = c.choice(key, names[static_cast<std::size_t>(fallback)], names);
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == value) return static_cast<Enum>(i);
  }
  return fallback;
}

constexpr std::array<std::string_view, 3> kRheologyNames = {"newtonian", "power_law",
                                                            "herschel_bulkley"};
constexpr std::array<std::string_view, 2> kStabilizationNames = {"asgs", "oss"};
constexpr std::array<std::string_view, 2> kProjectionNames = {"consistent", "lumped"};
constexpr std::array<std::string_view, 2> kViscousNames = {"dropped", "projected_stress"};
constexpr std::array<std::string_view, 2> kPredictorNames = {"previous", "constant_acceleration"};
constexpr std::array<std::string_view, 6> kBoundaryNames = {"velocity", "no_slip", "outflow",
                                                            "traction", "slip",    "do_nothing"};
constexpr std::array<std::string_view, 3> kProfileNames = {"uniform", "parabolic", "circular"};
constexpr std::array<std::string_view, 2> kElementSizeNames = {"longest_edge",
                                                               "equal_volume_regular_simplex"};

// A vector given as [x, y, z] numbers, or as a table {x = "expr", y = "expr", z = "expr"}
// (missing components are 0; numbers are allowed in the table too).
VectorExpression read_vector(io::CaseFile& c, const std::string& key, const Vec3& fallback,
                             std::string_view unit) {
  if (c.kind(key) == ValueKind::table) {
    VectorExpression v;
    const char* names[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      const std::string component = key + "." + names[i];
      if (c.kind(component) == ValueKind::number) {
        v[i] = Expression::constant(c.number(component, NumberRule::any(), unit));
      } else {
        v[i] = Expression::parse(c.text(component, "0"), c.where(component));
      }
    }
    return v;
  }
  const Vec3 x = c.vector3(key, fallback, NumberRule::any(), unit);
  return constant_vector(x.x(), x.y(), x.z());
}

// A scalar given as a number or an expression string.
Expression read_scalar(io::CaseFile& c, const std::string& key, std::string_view unit) {
  if (c.kind(key) == ValueKind::text) return Expression::parse(c.text(key), c.where(key));
  return Expression::constant(c.number(key, NumberRule::any(), unit));
}

BoundarySpec read_boundary(io::CaseFile& c, const std::string& name) {
  BoundarySpec b;
  b.name = name;
  b.key = "fluid.boundaries." + name;
  b.type = read_named(c, b.key + ".type", BoundaryType::no_slip, kBoundaryNames);
  if (b.type == BoundaryType::velocity) {
    b.profile = read_named(c, b.key + ".profile", VelocityProfile::uniform, kProfileNames);
    if (b.profile == VelocityProfile::uniform) {
      if (!c.has(b.key + ".value")) {
        c.fail(b.key,
               "a velocity boundary needs 'value' (a vector [x, y, z] in m/s, or a table "
               "of expressions {x = \"...\", y = \"...\", z = \"...\"}) or a 'profile'");
      }
      b.value = read_vector(c, b.key + ".value", Vec3::Zero(), "m/s");
    } else {
      b.max_velocity = c.number(b.key + ".max_velocity", NumberRule::any(), "m/s");
      if (c.has(b.key + ".direction")) {
        const Vec3 d = c.vector3(b.key + ".direction");
        if (d.norm() == 0.0) c.fail(b.key + ".direction", "the direction must not be zero");
        b.direction = d.normalized();
      }
    }
  } else if (b.type == BoundaryType::traction) {
    b.value = read_vector(c, b.key + ".value", Vec3::Zero(), "Pa");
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

FluidCase read_fluid_case(io::CaseFile& c) {
  FluidCase fc;
  fc.mesh_file = c.file_path("mesh.file");
  fc.mesh_options.element_size = read_named(
      c, "mesh.element_size", mesh::ElementSizeDefinition::longest_edge, kElementSizeNames);

  // Physics.
  FluidSettings& s = fc.settings;
  s.rheology.density = c.number("fluid.density", NumberRule::positive(), "kg/m^3");
  s.rheology.model = read_named(c, "fluid.rheology", RheologyModel::newtonian, kRheologyNames);
  if (s.rheology.model == RheologyModel::newtonian) {
    s.rheology.viscosity = c.number("fluid.viscosity", NumberRule::positive(), "m^2/s");
  } else {
    s.rheology.consistency = c.number("fluid.consistency", NumberRule::positive(), "Pa s^n");
    s.rheology.flow_index = c.number("fluid.flow_index", NumberRule::between(0.05, 3.0));
    s.rheology.regularization_rate =
        c.number("fluid.regularization_rate", 1e-3, NumberRule::positive(), "1/s");
    if (s.rheology.model == RheologyModel::herschel_bulkley) {
      s.rheology.yield_stress = c.number("fluid.yield_stress", NumberRule::non_negative(), "Pa");
    }
    // ν at γ̇₀, the largest (shear thinning) viscosity: used for reports only.
    s.rheology.viscosity = s.rheology.kinematic_viscosity(s.rheology.regularization_rate);
  }
  s.body_force = read_vector(c, "fluid.body_force", Vec3::Zero(), "m/s^2");

  // Numerical method.
  const std::string m = "fluid.solver.";
  s.stabilization = read_named(c, m + "stabilization", Stabilization::asgs, kStabilizationNames);
  s.oss_projection = read_named(c, m + "projection", ProjectionMass::consistent, kProjectionNames);
  s.viscous_residual =
      read_named(c, m + "viscous_residual", ViscousResidual::projected_stress, kViscousNames);
  s.dynamic_subscales = c.flag(m + "dynamic_subscales", false);
  s.predictor = read_named(c, m + "predictor", Predictor::previous, kPredictorNames);
  s.steady = c.flag(m + "steady", false);
  s.picard_tolerance = c.number(m + "picard_tolerance", 1e-6, NumberRule::between(1e-14, 0.5));
  s.max_picard_iterations = static_cast<int>(c.integer(m + "max_picard_iterations", 20, 1, 10000));
  s.anderson_depth = static_cast<int>(c.integer(m + "anderson_depth", 0, 0, 20));
  s.fail_if_not_converged = c.flag(m + "fail_if_not_converged", false);
  s.bossak = BossakParameters::second_order(
      c.number(m + "bossak_alpha", -0.3, NumberRule::between(-0.5, 0.0)));
  s.petsc_options = c.text(m + "petsc_options", kDefaultFluidSolverOptions);
  try {
    parse_petsc_options(s.petsc_options);
  } catch (const core::InputError& e) {
    c.fail(m + "petsc_options", e.what());
  }
  if (s.steady && s.dynamic_subscales) {
    c.fail(m + "dynamic_subscales", "dynamic subscales need a transient run (steady = false)");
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
  if (c.has("fluid.initial.fields")) {
    for (const char* other : {"fluid.initial.velocity", "fluid.initial.pressure"}) {
      if (c.has(other)) {
        c.fail(other,
               "give either fluid.initial.fields (the fields of an earlier run) or "
               "fluid.initial.velocity/pressure, not both");
      }
    }
    fc.initial_fields = c.file_path("fluid.initial.fields");
  } else {
    // (Not read with fields: the resolved case would then hold both.)
    fc.initial_velocity = read_vector(c, "fluid.initial.velocity", Vec3::Zero(), "m/s");
    if (c.has("fluid.initial.pressure"))
      fc.initial_pressure = read_scalar(c, "fluid.initial.pressure", "Pa");
  }

  // Time.
  fc.start_time = c.number("time.start", 0.0, NumberRule::any(), "s");
  if (!s.steady) {
    fc.end_time = c.number("time.end", NumberRule::any(), "s");
    fc.time_step = c.number("time.step", NumberRule::positive(), "s");
    if (fc.end_time <= fc.start_time) c.fail("time.end", "time.end must be after time.start");
    fc.step_count =
        static_cast<long>(std::ceil((fc.end_time - fc.start_time) / fc.time_step - 1e-9));
  }

  // Outputs.
  fc.output.every = c.integer("output.every", 0, 0, std::numeric_limits<int>::max());
  fc.output.forces_every = c.integer("output.forces_every", 1, 1, std::numeric_limits<int>::max());
  for (std::size_t k = 0; k < c.table_count("output.forces"); ++k) {
    fc.output.force_boundaries.push_back(c.text(fmt::format("output.forces[{}].boundary", k)));
  }
  for (std::size_t k = 0; k < c.table_count("output.probes"); ++k) {
    ProbeSpec p;
    p.name = c.text(fmt::format("output.probes[{}].name", k), fmt::format("probe{}", k));
    p.position = c.vector3(fmt::format("output.probes[{}].position", k), NumberRule::any(), "m");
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
           "a '" + std::string(kProfileNames[static_cast<int>(b.profile)]) +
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

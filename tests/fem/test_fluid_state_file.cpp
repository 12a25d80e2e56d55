// Starting a fluid run from the fields of an earlier one (fem/fluid_state_file.hpp).
//
//  - Same mesh: a run of 2N Bossak steps and a run of N steps, written to a .vtu, read back into
//    a new solver and continued for N steps end at the same state (the file holds u, p and ∂u/∂t
//    in Float64; quasi-static subscales carry no other state). Without ∂u/∂t the continuation
//    starts with backward Euler and ends measurably elsewhere, so the test sees a lost
//    acceleration.
//  - Another mesh: the transferred field is the P1 interpolant of the file's field, whose error
//    at the new nodes is O(h²) for a smooth field (h of the file's mesh) and zero for a linear
//    one. Observed on regular file meshes of 8, 16, 32 cells per side (jittered meshes make the
//    maximum norm noisy: 1.79, 1.82); the target is a jittered 37 × 37 mesh.
//  - Nodes outside the file's mesh within h_e/4 take a convex combination of the file's values;
//    a mesh of a larger domain is an error naming the file.
//  - Malformed files (no velocity, wrong shapes, NaN, no cells) are errors naming the file and
//    what was expected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "ethier_steinman.hpp"
#include "fem/fluid_output.hpp"
#include "fem/fluid_solver.hpp"
#include "fem/fluid_state_file.hpp"
#include "fluid_test_support.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/box_mesh.hpp"

namespace fem = riley::fem;
namespace fs = std::filesystem;
using riley::Vec3;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("riley_state_file_" + name);
  fs::create_directories(dir);
  return dir;
}

// ---- same mesh: a restart continues the run ----------------------------------------------

struct ForcedFlow {
  riley::mesh::Mesh mesh = fem::testing::ethier_steinman_cube(4);
  fem::testing::SeparableFlow exact =
      fem::testing::ethier_steinman(0.1, "cos(2*pi*t)", "-2*pi*sin(2*pi*t)");

  std::unique_ptr<fem::FluidSolver> solver() const {
    fem::FluidSettings settings;
    settings.rheology.viscosity = exact.nu;
    settings.rheology.density = 1.0;
    settings.body_force = exact.body_force();
    settings.picard_tolerance = 1e-9;
    settings.max_picard_iterations = 30;
    settings.petsc_options = fem::testing::kIluGmres;
    return std::make_unique<fem::FluidSolver>(
        mesh, settings,
        fem::testing::on_all_box_faces(3, fem::BoundaryType::velocity, exact.velocity()));
  }
  static void advance(fem::FluidSolver& s, double dt, int steps) {
    for (int k = 0; k < steps; ++k) ASSERT_TRUE(s.advance(dt).converged);
  }
};

double velocity_distance(const fem::FluidSolver& a, const fem::FluidSolver& b) {
  double d = 0.0, size = 0.0;
  for (riley::mesh::Index n = 0; n < a.mesh().node_count(); ++n) {
    d = std::max(d, (a.velocity(n) - b.velocity(n)).norm());
    size = std::max(size, a.velocity(n).norm());
  }
  return d / size;
}

TEST(FluidStateFile, ARestartOnTheSameMeshContinuesTheRun) {
  const ForcedFlow flow;
  const double dt = 0.025;
  auto straight = flow.solver();
  straight->set_initial_velocity(flow.exact.velocity());
  straight->set_initial_pressure(flow.exact.pressure());
  ForcedFlow::advance(*straight, dt, 10);

  auto first = flow.solver();
  first->set_initial_velocity(flow.exact.velocity());
  first->set_initial_pressure(flow.exact.pressure());
  ForcedFlow::advance(*first, dt, 5);
  const fs::path file = scratch("same") / "fields.vtu";
  riley::io::write_vtu(file, fem::fluid_grid(*first));

  fem::FluidStateTransfer transfer;
  const fem::FluidState state = fem::read_fluid_state(file, flow.mesh, &transfer);
  EXPECT_TRUE(transfer.same_mesh);
  ASSERT_EQ(state.acceleration.size(), state.velocity.size()) << "the file holds ∂u/∂t";

  auto continued = flow.solver();
  continued->set_time(first->time());
  continued->set_initial_state(state.velocity, state.pressure, state.acceleration);
  ForcedFlow::advance(*continued, dt, 5);

  auto without_acceleration = flow.solver();
  without_acceleration->set_time(first->time());
  without_acceleration->set_initial_state(state.velocity, state.pressure, {});
  ForcedFlow::advance(*without_acceleration, dt, 5);

  const double restarted = velocity_distance(*straight, *continued);
  const double backward_euler = velocity_distance(*straight, *without_acceleration);
  std::printf(
      "max |u_straight − u| / max |u| at t = %.3f: restart %.2e, restart without ∂u/∂t "
      "%.2e\n",
      continued->time(), restarted, backward_euler);
  EXPECT_NEAR(continued->time(), straight->time(), 1e-12);
  // Both runs converge every step to 1e-9 of its first residual: the same state to ~1e-9.
  EXPECT_LE(restarted, 1e-8);
  EXPECT_GE(backward_euler, 100 * std::max(restarted, 1e-8));
  fs::remove_all(file.parent_path());
}

// ---- another mesh: P1 interpolation -------------------------------------------------------

// A .vtu of `mesh` with point data velocity = (f, g, 0), pressure = f + g and acceleration =
// (g, f, 0), as fluid_grid writes them.
void write_fields(const fs::path& file, const riley::mesh::Mesh& mesh,
                  const std::function<double(const Vec3&)>& f,
                  const std::function<double(const Vec3&)>& g) {
  riley::io::UnstructuredGrid grid = fem::mesh_grid(mesh);
  std::vector<double> velocity, pressure, acceleration;
  for (riley::mesh::Index node = 0; node < mesh.node_count(); ++node) {
    const Vec3 x = mesh.node(node);
    velocity.insert(velocity.end(), {f(x), g(x), 0.0});
    pressure.push_back(f(x) + g(x));
    acceleration.insert(acceleration.end(), {g(x), f(x), 0.0});
  }
  grid.point_data.push_back({"velocity", 3, velocity});
  grid.point_data.push_back({"pressure", 1, pressure});
  grid.point_data.push_back({"acceleration", 3, acceleration});
  riley::io::write_vtu(file, grid);
}

riley::mesh::Mesh square(int cells, double lower, double upper, std::uint64_t seed,
                         double jitter = 0.15) {
  riley::mesh::BoxSpec spec;
  spec.cells = {cells, cells, 1};
  spec.lower = {lower, lower, 0.0};
  spec.upper = {upper, upper, 0.0};
  spec.split = riley::mesh::BoxSplit::alternating_diagonal;
  spec.jitter = jitter;
  spec.seed = seed;
  return riley::mesh::make_box_mesh(spec);
}

// Max over the target nodes of |transferred − exact| for the three fields.
double max_transfer_error(const fem::FluidState& s, const riley::mesh::Mesh& target,
                          const std::function<double(const Vec3&)>& f,
                          const std::function<double(const Vec3&)>& g) {
  double error = 0.0;
  for (riley::mesh::Index node = 0; node < target.node_count(); ++node) {
    const Vec3 x = target.node(node);
    const std::size_t k = static_cast<std::size_t>(node);
    error =
        std::max({error, std::abs(s.velocity[3 * k] - f(x)), std::abs(s.velocity[3 * k + 1] - g(x)),
                  std::abs(s.pressure[k] - f(x) - g(x)), std::abs(s.acceleration[3 * k] - g(x)),
                  std::abs(s.acceleration[3 * k + 1] - f(x))});
  }
  return error;
}

TEST(FluidStateFile, AnotherMeshGetsTheP1InterpolantAtOrderTwo) {
  const fs::path dir = scratch("interpolant");
  const riley::mesh::Mesh target = square(37, 0.0, 1.0, 7);
  // A linear field is moved exactly.
  auto linear_f = [](const Vec3& x) { return 1.0 + 2.0 * x.x() - 3.0 * x.y(); };
  auto linear_g = [](const Vec3& x) { return -0.5 * x.x() + x.y(); };
  write_fields(dir / "linear.vtu", square(8, 0.0, 1.0, 3), linear_f, linear_g);
  fem::FluidStateTransfer transfer;
  const fem::FluidState exact_state = fem::read_fluid_state(dir / "linear.vtu", target, &transfer);
  EXPECT_FALSE(transfer.same_mesh);
  EXPECT_EQ(transfer.outside_nodes, 0);
  EXPECT_LE(max_transfer_error(exact_state, target, linear_f, linear_g), 1e-12);

  // A smooth field: the interpolation error of the file's mesh, O(h²).
  auto f = [](const Vec3& x) { return std::sin(3.0 * x.x()) * std::cos(2.0 * x.y()); };
  auto g = [](const Vec3& x) { return std::exp(x.x() * x.y()); };
  double errors[3];
  for (int k = 0; k < 3; ++k) {
    const fs::path file = dir / ("smooth" + std::to_string(k) + ".vtu");
    write_fields(file, square(8 << k, 0.0, 1.0, 0, /*jitter=*/0.0), f, g);
    errors[k] = max_transfer_error(fem::read_fluid_state(file, target), target, f, g);
  }
  const double order = std::log2(errors[1] / errors[2]);
  std::printf("max transfer errors on 8, 16, 32 cells: %.3e %.3e %.3e; orders %.2f %.2f\n",
              errors[0], errors[1], errors[2], std::log2(errors[0] / errors[1]), order);
  EXPECT_GE(order, 1.8);
  fs::remove_all(dir);
}

TEST(FluidStateFile, NodesJustOutsideTakeTheNearestValuesAndAnotherDomainIsAnError) {
  const fs::path dir = scratch("outside");
  auto f = [](const Vec3& x) { return 1.0 + 2.0 * x.x() - 3.0 * x.y(); };
  auto g = [](const Vec3& x) { return x.x() * x.y(); };
  // File: [0, 1]² in 10 cells (h_e ≥ 0.1, so h_e/4 ≥ 0.025). Target: [−0.015, 1.015]², whose
  // boundary nodes are 0.015 (edges) to 0.021 (corners) outside.
  write_fields(dir / "unit.vtu", square(10, 0.0, 1.0, 5), f, g);
  const riley::mesh::Mesh target = square(13, -0.015, 1.015, 9);
  fem::FluidStateTransfer transfer;
  const fem::FluidState state = fem::read_fluid_state(dir / "unit.vtu", target, &transfer);
  std::printf("outside nodes: %d, at most %.4f m outside\n", transfer.outside_nodes,
              transfer.max_outside_distance);
  EXPECT_EQ(transfer.outside_nodes, 4 * 13);
  EXPECT_GE(transfer.max_outside_distance, 0.015);
  EXPECT_LE(transfer.max_outside_distance, 0.025);
  // Each value is a convex combination of the file's values: f over [0, 1]² lies in [−2, 3].
  for (riley::mesh::Index node = 0; node < target.node_count(); ++node) {
    const double u = state.velocity[3 * static_cast<std::size_t>(node)];
    EXPECT_GE(u, -2.0 - 1e-12);
    EXPECT_LE(u, 3.0 + 1e-12);
  }
  // Interior nodes are interpolated as before: f is linear, so exactly.
  for (riley::mesh::Index node = 0; node < target.node_count(); ++node) {
    const Vec3 x = target.node(node);
    if (std::min({x.x(), x.y(), 1.0 - x.x(), 1.0 - x.y()}) < 0.0) continue;
    EXPECT_NEAR(state.velocity[3 * static_cast<std::size_t>(node)], f(x), 1e-12);
  }

  // Larger domains: 0.06 outside (beyond h_e/4 ≤ 0.035, within the largest element), and 0.2
  // outside (beyond every element size).
  for (const auto& [margin, expected] :
       {std::pair{0.06, "more than a quarter of the nearest element's size"},
        std::pair{0.2, "by more than its largest element size"}}) {
    try {
      fem::read_fluid_state(dir / "unit.vtu", square(13, -margin, 1.0 + margin, 9));
      ADD_FAILURE() << "a mesh " << margin << " m larger was accepted";
    } catch (const riley::core::InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("unit.vtu"), std::string::npos) << message;
      EXPECT_NE(message.find("outside the file's mesh"), std::string::npos) << message;
      EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
  }
  fs::remove_all(dir);
}

// ---- malformed files --------------------------------------------------------------------

std::string error_of(const fs::path& file, const riley::mesh::Mesh& target) {
  try {
    fem::read_fluid_state(file, target);
  } catch (const riley::core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FluidStateFile, MalformedFilesAreErrorsThatSayWhatWasExpected) {
  const fs::path dir = scratch("malformed");
  const riley::mesh::Mesh target = square(4, 0.0, 1.0, 1);

  std::string message = error_of(dir / "absent.vtu", target);
  EXPECT_NE(message.find("absent.vtu"), std::string::npos) << message;
  EXPECT_NE(message.find("not a .vtu written by Riley"), std::string::npos) << message;

  std::ofstream(dir / "text.vtu") << "not a VTK file\n";
  message = error_of(dir / "text.vtu", target);
  EXPECT_NE(message.find("text.vtu: not a .vtu written by Riley"), std::string::npos) << message;

  riley::io::UnstructuredGrid no_velocity = fem::mesh_grid(target);
  no_velocity.point_data.push_back(
      {"pressure", 1, std::vector<double>(static_cast<std::size_t>(target.node_count()), 0.0)});
  riley::io::write_vtu(dir / "no_velocity.vtu", no_velocity);
  message = error_of(dir / "no_velocity.vtu", target);
  EXPECT_NE(message.find("no point array \"velocity\""), std::string::npos) << message;

  // A 3D file for a 2D run.
  const riley::mesh::Mesh cube = fem::testing::ethier_steinman_cube(2);
  write_fields(
      dir / "cube.vtu", square(4, 0.0, 1.0, 1), [](const Vec3&) { return 0.0; },
      [](const Vec3&) { return 0.0; });
  message = error_of(dir / "cube.vtu", cube);
  EXPECT_NE(message.find("is not a tetrahedron"), std::string::npos) << message;

  // A velocity array with one component.
  riley::io::UnstructuredGrid scalar_velocity = no_velocity;
  scalar_velocity.point_data.push_back(
      {"velocity", 1, std::vector<double>(static_cast<std::size_t>(target.node_count()), 0.0)});
  riley::io::write_vtu(dir / "scalar.vtu", scalar_velocity);
  message = error_of(dir / "scalar.vtu", target);
  EXPECT_NE(message.find("\"velocity\" must hold 3 Float64 value(s) per point"), std::string::npos)
      << message;

  // A NaN in the pressure, and a file with points but no cells.
  riley::io::UnstructuredGrid not_finite = no_velocity;
  not_finite.point_data.clear();
  std::vector<double> pressure(static_cast<std::size_t>(target.node_count()), 0.0);
  pressure[7] = std::nan("");
  not_finite.point_data.push_back({"velocity", 3, std::vector<double>(3 * pressure.size(), 0.0)});
  not_finite.point_data.push_back({"pressure", 1, pressure});
  riley::io::write_vtu(dir / "nan.vtu", not_finite);
  message = error_of(dir / "nan.vtu", target);
  EXPECT_NE(message.find("\"pressure\" holds nan at point 7: expected finite values"),
            std::string::npos)
      << message;
  riley::io::UnstructuredGrid no_cells;
  no_cells.points = target.coordinates;
  no_cells.point_data.push_back({"velocity", 3, std::vector<double>(3 * pressure.size(), 0.0)});
  riley::io::write_vtu(dir / "no_cells.vtu", no_cells);
  message = error_of(dir / "no_cells.vtu", target);
  EXPECT_NE(message.find("no_cells.vtu: the file has no cells"), std::string::npos) << message;
  fs::remove_all(dir);
}

}  // namespace

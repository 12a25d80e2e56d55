#include "sim/cases/mesh_flow_case.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <string_view>
#include <vector>

#include "fem/fluid_case.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/box_mesh.hpp"
#include "recovery/method.hpp"
#include "sim/cases/particle_case.hpp"

namespace riley::sim {

using core::NumberRule;

namespace {

std::vector<std::string> recovery_names() {
  std::vector<std::string> names;
  for (const auto& info : recovery::recovery_methods()) names.emplace_back(info.name);
  return names;
}

const core::ChoiceKey recovery_key{
    "flow.recovery", recovery_names(), "ppr",
    "recovery of ∇u, Du/Dt (and Δu with forces.faxen) from the nodal velocity (thesis §4.4)"};
const core::IntegerListKey box_cells_key{
    "mesh.box.cells", 1, 1000,
    "[nx, ny, nz]: a box of Kuhn-split tetrahedra, boundaries x_min, x_max, y_min, y_max, z_min, "
    "z_max (frozen_flow only)"};
const core::VectorKey box_lower_key{"mesh.box.lower", Vec3::Zero(), NumberRule::any(), "m",
                                    "a corner of the box"};
const core::VectorKey box_upper_key{"mesh.box.upper", Vec3::Ones(), NumberRule::any(), "m",
                                    "the opposite corner (each component > lower)"};
const core::NumberKey box_jitter_key{"mesh.box.jitter", 0.0, NumberRule::between(0.0, 0.3), "",
                                     "random displacement of the interior nodes, × a cell"};
const core::IntegerKey box_seed_key{"mesh.box.seed", 1, 0, 1'000'000'000, "", "seed of the jitter"};
const core::FileKey flow_file_key{
    "flow.file",
    "VTU with the velocity at the mesh nodes (as `riley run` fluid cases write it): "
    "its points must be the mesh's nodes in order; give it or [fluid.flow]"};
const core::TextKey flow_velocity_key{"flow.velocity", "velocity",
                                      "name of the 3-component point-data array of flow.file"};

}  // namespace

const core::KeyGroup& recovery_key_group() {
  static const core::KeyGroup group{
      "recovery", "flow.recovery: the derivatives of a mesh flow", {recovery_key.spec()}};
  return group;
}

const core::KeyGroup& tracking_mesh_key_group() {
  static const core::KeyGroup group{
      "tracking_mesh",
      "The mesh and the flow of a frozen_flow run: mesh.file or [mesh.box], flow.file or an "
      "analytic [fluid.flow]",
      {fem::mesh_file_key().spec(), box_cells_key.spec(), box_lower_key.spec(),
       box_upper_key.spec(), box_jitter_key.spec(), box_seed_key.spec(), flow_file_key.spec(),
       flow_velocity_key.spec()}};
  return group;
}

std::unique_ptr<recovery::Recovery> read_recovery(io::CaseFile& c, const mesh::Mesh& mesh) {
  const std::string method = c.get(recovery_key);
  return recovery::make_recovery(recovery::parse_method(method, c.where(recovery_key.key)), mesh);
}

mesh::Mesh read_tracking_mesh(io::CaseFile& c) {
  const bool has_file = c.has(fem::mesh_file_key().key);
  const bool has_box = c.has("mesh.box");
  if (has_file == has_box) c.fail("mesh", "give either mesh.file (a gmsh .msh) or [mesh.box]");
  if (has_file) {
    return fem::read_case_mesh(c, c.get(fem::mesh_file_key()));
  }
  mesh::BoxSpec spec;
  const std::vector<long long> cells = c.get(box_cells_key);
  if (cells.size() != 3) c.fail(box_cells_key.key, "expected 3 counts [nx, ny, nz]");
  spec.cells = {static_cast<int>(cells[0]), static_cast<int>(cells[1]), static_cast<int>(cells[2])};
  spec.lower = c.get(box_lower_key);
  spec.upper = c.get(box_upper_key);
  if ((spec.upper.array() <= spec.lower.array()).any()) {
    c.fail(box_upper_key.key, "each component must be > lower");
  }
  spec.jitter = c.get(box_jitter_key);
  spec.seed = static_cast<std::uint64_t>(c.get(box_seed_key));
  return mesh::make_box_mesh(spec);
}

namespace {

// The velocity of a stored solution (VTU of `riley run` fluid cases): its points must be the
// mesh's nodes.
std::vector<double> read_stored_velocity(io::CaseFile& c, const mesh::Mesh& mesh) {
  const std::filesystem::path path = c.get(flow_file_key);
  const std::string array = c.get(flow_velocity_key);
  io::VtkFileContents vtu;
  try {
    vtu = io::read_vtk_xml(path);
  } catch (const std::exception& e) {
    c.fail("flow.file", e.what());
  }
  const auto nodes = static_cast<std::size_t>(mesh.node_count());
  if (vtu.point_count != nodes) {
    c.fail("flow.file", fmt::format("the stored flow has {} points and the mesh {} nodes: a flow "
                                    "from another mesh",
                                    vtu.point_count, nodes));
  }
  double extent = 0;
  for (mesh::Index n = 0; n < mesh.node_count(); ++n)
    extent = std::max(extent, mesh.node(n).norm());
  for (std::size_t n = 0; n < nodes; ++n) {
    const Vec3 stored(vtu.points[3 * n], vtu.points[3 * n + 1], vtu.points[3 * n + 2]);
    if ((stored - mesh.node(static_cast<mesh::Index>(n))).norm() >
        1e-9 * std::max(extent, 1e-300)) {
      c.fail("flow.file", fmt::format("point {} of the stored flow is not node {} of the mesh: a "
                                      "flow from another mesh (or another node order)",
                                      n, n));
    }
  }
  for (const io::DataArray& d : vtu.point_data) {
    if (d.name != array) continue;
    const auto* values = std::get_if<std::vector<double>>(&d.values);
    if (values == nullptr || d.components != 3) {
      c.fail("flow.velocity",
             fmt::format("point data '{}' is not a 3-component float array", array));
    }
    return *values;
  }
  std::string known;
  for (const io::DataArray& d : vtu.point_data) known += (known.empty() ? "" : ", ") + d.name;
  c.fail("flow.velocity", fmt::format("{} has no point data '{}' (it has: {})", path.string(),
                                      array, known.empty() ? "none" : known));
}

}  // namespace

coupling::NodalFlowState read_flow_state(io::CaseFile& c, const mesh::Mesh& mesh,
                                         const particles::MreModel& model) {
  const bool has_file = c.has(flow_file_key.key);
  const bool has_analytic = c.has("fluid.flow");
  if (has_file == has_analytic) {
    c.fail("flow", "give either flow.file (a stored solution) or an analytic [fluid.flow]");
  }
  const bool laplacian = model.forces.faxen;
  if (has_analytic) {
    const std::unique_ptr<flows::FlowField> analytic = read_flow(c, model.fluid);
    return coupling::sample_flow_state(*analytic, mesh, 0.0, laplacian);
  }
  const std::vector<double> velocity = read_stored_velocity(c, mesh);
  auto recovery = read_recovery(c, mesh);
  return coupling::recover_flow_state(*recovery, velocity, 0.0, laplacian);
}

}  // namespace riley::sim

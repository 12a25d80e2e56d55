#include "fem/fluid_output.hpp"

namespace riley::fem {

io::UnstructuredGrid mesh_grid(const mesh::Mesh& m) {
  return io::simplex_grid(m.coordinates, std::span<const mesh::Index>(m.elements),
                          m.nodes_per_element());
}

io::UnstructuredGrid fluid_grid(const FluidSolver& solver) {
  const mesh::Mesh& m = solver.mesh();
  io::UnstructuredGrid grid = mesh_grid(m);
  const std::size_t nodes = static_cast<std::size_t>(m.node_count());
  std::vector<double> velocity(3 * nodes), pressure(nodes);
  for (std::size_t node = 0; node < nodes; ++node) {
    const Vec3 v = solver.velocity(static_cast<mesh::Index>(node));
    for (int i = 0; i < 3; ++i) velocity[3 * node + i] = v[i];
    pressure[node] = solver.pressure(static_cast<mesh::Index>(node));
  }
  grid.point_data.push_back({"velocity", 3, std::move(velocity)});
  grid.point_data.push_back({"pressure", 1, std::move(pressure)});
  if (solver.has_acceleration()) {
    std::vector<double> acceleration(3 * nodes);
    for (std::size_t node = 0; node < nodes; ++node) {
      const Vec3 a = solver.acceleration(static_cast<mesh::Index>(node));
      for (int i = 0; i < 3; ++i) acceleration[3 * node + i] = a[i];
    }
    grid.point_data.push_back({"acceleration", 3, std::move(acceleration)});
  }
  if (!solver.settings().rheology.is_newtonian()) {
    const auto nu = solver.element_viscosities();
    grid.cell_data.push_back({"viscosity", 1, std::vector<double>(nu.begin(), nu.end())});
  }
  return grid;
}

PointSample sample_at(const FluidSolver& solver, const mesh::PointLocation& location) {
  PointSample sample;
  const auto nodes = solver.mesh().element_nodes(location.element);
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    const double w = location.barycentric[a];
    sample.velocity += w * solver.velocity(nodes[a]);
    sample.pressure += w * solver.pressure(nodes[a]);
  }
  return sample;
}

}  // namespace riley::fem

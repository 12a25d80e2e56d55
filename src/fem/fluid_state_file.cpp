#include "fem/fluid_state_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/mesh_builder.hpp"
#include "mesh/point_locator.hpp"

namespace riley::fem {

namespace {

using mesh::Index;

const io::DataArray* find_array(const std::vector<io::DataArray>& arrays, const std::string& name) {
  for (const io::DataArray& a : arrays)
    if (a.name == name) return &a;
  return nullptr;
}

// The point array `name` with `components` doubles per point, or nullptr when absent.
const std::vector<double>* point_array(const io::VtkFileContents& f, const std::string& where,
                                       const std::string& name, int components) {
  const io::DataArray* a = find_array(f.point_data, name);
  if (a == nullptr) return nullptr;
  const auto* values = std::get_if<std::vector<double>>(&a->values);
  if (values == nullptr || a->components != components ||
      values->size() != f.point_count * static_cast<std::size_t>(components)) {
    throw core::InputError(
        where, fmt::format("point array \"{}\" must hold {} Float64 value(s) per point for {} "
                           "points",
                           name, components, f.point_count));
  }
  for (std::size_t k = 0; k < values->size(); ++k) {
    if (!std::isfinite((*values)[k])) {
      throw core::InputError(where, fmt::format("point array \"{}\" holds {} at point {}: "
                                                "expected finite values",
                                                name, (*values)[k], k / components));
    }
  }
  return values;
}

const std::vector<std::int64_t>& integer_array(const io::VtkFileContents& f,
                                               const std::string& where, const std::string& name) {
  const io::DataArray* a = find_array(f.other_arrays, name);
  const auto* values = a ? std::get_if<std::vector<std::int64_t>>(&a->values) : nullptr;
  if (values == nullptr) {
    throw core::InputError(where, fmt::format("no Int64 cell array \"{}\"", name));
  }
  return *values;
}

// The file's cells as simplices of `dimension` (all triangles or all tetrahedra).
std::vector<Index> simplices(const io::VtkFileContents& f, const std::string& where,
                             int dimension) {
  const io::DataArray* types_array = find_array(f.other_arrays, "types");
  const auto* types =
      types_array ? std::get_if<std::vector<std::uint8_t>>(&types_array->values) : nullptr;
  const auto& connectivity = integer_array(f, where, "connectivity");
  const auto& offsets = integer_array(f, where, "offsets");
  const auto wanted = static_cast<std::uint8_t>(dimension == 2 ? io::CellType::triangle
                                                               : io::CellType::tetrahedron);
  const int n = dimension + 1;
  if (f.cell_count == 0) throw core::InputError(where, "the file has no cells");
  if (types == nullptr || types->size() != f.cell_count) {
    throw core::InputError(where, "no UInt8 cell array \"types\" with one entry per cell");
  }
  for (std::size_t e = 0; e < f.cell_count; ++e) {
    if ((*types)[e] != wanted) {
      throw core::InputError(
          where, fmt::format("cell {} is not a {} (VTK type {}, found {}): the file's mesh must "
                             "be of the run's dimension ({}D)",
                             e, dimension == 2 ? "triangle" : "tetrahedron",
                             static_cast<int>(wanted), static_cast<int>((*types)[e]), dimension));
    }
  }
  bool consistent = offsets.size() == f.cell_count &&
                    connectivity.size() == f.cell_count * static_cast<std::size_t>(n);
  for (std::size_t e = 0; consistent && e < f.cell_count; ++e) {
    consistent = offsets[e] == static_cast<std::int64_t>(e + 1) * n;
  }
  if (!consistent) {
    throw core::InputError(where, fmt::format("the cell arrays connectivity and offsets do not "
                                              "describe {} cells of {} points each",
                                              f.cell_count, n));
  }
  std::vector<Index> elements(connectivity.size());
  for (std::size_t k = 0; k < connectivity.size(); ++k) {
    if (connectivity[k] < 0 || connectivity[k] >= static_cast<std::int64_t>(f.point_count)) {
      throw core::InputError(where, fmt::format("cell {} refers to point {}, not in the file",
                                                k / n, connectivity[k]));
    }
    elements[k] = static_cast<Index>(connectivity[k]);
  }
  return elements;
}

double extent_of(const std::vector<double>& coordinates) {
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::max()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (std::size_t k = 0; k < coordinates.size(); ++k) {
    lo[k % 3] = std::min(lo[k % 3], coordinates[k]);
    hi[k % 3] = std::max(hi[k % 3], coordinates[k]);
  }
  return std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

bool same_points(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  const double tolerance = 1e-12 * extent_of(a);
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::abs(a[k] - b[k]) > tolerance) return false;
  return true;
}

// The boundary nodes of a mesh in a uniform grid of cells, for nearest-node queries of the few
// points that lie outside the mesh (see the header).
class BoundaryNodeGrid {
 public:
  explicit BoundaryNodeGrid(const mesh::Mesh& m) : mesh_(m) {
    double size = 0.0;
    for (Index f = 0; f < m.boundary_face_count(); ++f) {
      for (const Index node : m.face_nodes(f)) nodes_.push_back(node);
      size += m.element_sizes[m.boundary_face_element[f]];
    }
    std::sort(nodes_.begin(), nodes_.end());
    nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
    cell_ = size / std::max<Index>(1, m.boundary_face_count());
    for (const Index node : nodes_) cells_[key(cell_of(m.node(node)))].push_back(node);
  }

  // The boundary node nearest to `x` (exact: rings of cells are searched until no closer node
  // can exist), or -1 when there is none within `radius`.
  Index nearest(const Vec3& x, double radius) const {
    const long max_ring = static_cast<long>(std::ceil(radius / cell_)) + 1;
    const std::array<long, 3> c = cell_of(x);
    Index best = -1;
    double best_distance = std::numeric_limits<double>::max();
    const long span = mesh_.dimension == 3 ? 1 : 0;
    for (long ring = 0;; ++ring) {
      for (long i = -ring; i <= ring; ++i) {
        for (long j = -ring; j <= ring; ++j) {
          for (long k = -ring * span; k <= ring * span; ++k) {
            if (std::max({std::abs(i), std::abs(j), std::abs(k)}) != ring) continue;
            const auto it = cells_.find(key({c[0] + i, c[1] + j, c[2] + k}));
            if (it == cells_.end()) continue;
            for (const Index node : it->second) {
              const double d = (mesh_.node(node) - x).norm();
              if (d < best_distance) best_distance = d, best = node;
            }
          }
        }
      }
      // Every node in rings > `ring` is at least ring·cell away.
      if (best >= 0 && best_distance <= static_cast<double>(ring) * cell_) {
        return best_distance <= radius ? best : -1;
      }
      if (ring >= max_ring) return best_distance <= radius ? best : -1;
    }
  }

 private:
  std::array<long, 3> cell_of(const Vec3& x) const {
    return {static_cast<long>(std::floor(x.x() / cell_)),
            static_cast<long>(std::floor(x.y() / cell_)),
            static_cast<long>(std::floor(x.z() / cell_))};
  }
  static std::uint64_t key(const std::array<long, 3>& c) {
    const auto part = [](long v) { return static_cast<std::uint64_t>(v + (1L << 20)) & 0x1FFFFF; };
    return (part(c[0]) << 42) | (part(c[1]) << 21) | part(c[2]);
  }

  const mesh::Mesh& mesh_;
  std::vector<Index> nodes_;
  double cell_ = 1.0;
  std::unordered_map<std::uint64_t, std::vector<Index>> cells_;
};

// For a point outside the mesh: the element around the nearest boundary node whose nearest point
// (barycentric coordinates clamped to ≥ 0 and renormalized) is closest, and that distance; no
// element (found() false) when no boundary node lies within `radius`.
mesh::PointLocation nearest_location(const mesh::Mesh& m, const mesh::PointLocator& locator,
                                     const BoundaryNodeGrid& grid, const Vec3& x, double radius,
                                     double& distance) {
  mesh::PointLocation best;
  distance = std::numeric_limits<double>::max();
  const Index node = grid.nearest(x, radius);
  if (node < 0) return best;
  for (const Index e : m.node_elements.row(node)) {
    std::array<double, 4> lambda = locator.barycentric(e, x);
    const auto nodes = m.element_nodes(e);
    double sum = 0.0;
    for (std::size_t a = 0; a < nodes.size(); ++a) sum += lambda[a] = std::max(0.0, lambda[a]);
    Vec3 nearest = Vec3::Zero();
    for (std::size_t a = 0; a < nodes.size(); ++a) {
      lambda[a] /= sum;
      nearest += lambda[a] * m.node(nodes[a]);
    }
    const double d = (nearest - x).norm();
    if (d < distance) distance = d, best.element = e, best.barycentric = lambda;
  }
  return best;
}

}  // namespace

FluidState read_fluid_state(const std::filesystem::path& file, const mesh::Mesh& target,
                            FluidStateTransfer* transfer) {
  const std::string where = file.string();
  io::VtkFileContents f;
  try {
    f = io::read_vtk_xml(file);
  } catch (const std::exception& e) {
    throw core::InputError(where, fmt::format("not a .vtu written by Riley ({})", e.what()));
  }
  if (f.type != "UnstructuredGrid") {
    throw core::InputError(where, fmt::format("a VTK {} file; expected an UnstructuredGrid "
                                              "(.vtu) of fluid fields",
                                              f.type.empty() ? "unknown" : f.type));
  }
  if (f.points.size() != 3 * f.point_count) {
    throw core::InputError(where, "the Points array does not match NumberOfPoints");
  }
  const std::vector<double>* velocity = point_array(f, where, "velocity", 3);
  if (velocity == nullptr) {
    throw core::InputError(where,
                           "no point array \"velocity\" (3 components): expected the "
                           "fields of a Riley fluid run");
  }
  const std::vector<double>* pressure = point_array(f, where, "pressure", 1);
  const std::vector<double>* acceleration = point_array(f, where, "acceleration", 3);
  std::vector<Index> elements = simplices(f, where, target.dimension);

  FluidStateTransfer report;
  report.file_nodes = static_cast<Index>(f.point_count);
  FluidState state;
  if (same_points(f.points, target.coordinates)) {
    report.same_mesh = true;
    state.velocity = *velocity;
    if (pressure) state.pressure = *pressure;
    if (acceleration) state.acceleration = *acceleration;
    if (transfer) *transfer = report;
    return state;
  }

  mesh::MeshInput input;
  input.dimension = target.dimension;
  input.coordinates = f.points;
  input.elements = std::move(elements);
  input.source = where;
  const mesh::Mesh source = mesh::build_mesh(std::move(input));
  const mesh::PointLocator locator(source);
  std::vector<mesh::PointLocation> locations;
  locator.locate_all(target.coordinates, {}, locations);

  // Nodes outside: a boundary node of the file's mesh within the largest element size, then
  // its closest element, within a quarter of that element's size.
  const double search_radius =
      *std::max_element(source.element_sizes.begin(), source.element_sizes.end());
  std::unique_ptr<BoundaryNodeGrid> grid;
  for (std::size_t node = 0; node < locations.size(); ++node) {
    if (locations[node].found()) continue;
    if (!grid) grid = std::make_unique<BoundaryNodeGrid>(source);
    const Vec3 x = target.node(static_cast<Index>(node));
    double distance = 0.0;
    locations[node] = nearest_location(source, locator, *grid, x, search_radius, distance);
    if (!locations[node].found()) {
      throw core::InputError(
          where, fmt::format("node {} of the mesh, at ({:.6g}, {:.6g}, {:.6g}) m, is outside the "
                             "file's mesh by more than its largest element size ({:.3g} m): the "
                             "two meshes must cover the same domain",
                             node, x.x(), x.y(), x.z(), search_radius));
    }
    const double allowed = 0.25 * source.element_sizes[locations[node].element];
    if (distance > allowed) {
      throw core::InputError(
          where, fmt::format("node {} of the mesh, at ({:.6g}, {:.6g}, {:.6g}) m, is {:.3g} m "
                             "outside the file's mesh (more than a quarter of the nearest "
                             "element's size, {:.3g} m): the two meshes must cover the same domain",
                             node, x.x(), x.y(), x.z(), distance, allowed));
    }
    report.outside_nodes += 1;
    report.max_outside_distance = std::max(report.max_outside_distance, distance);
  }

  // P1 interpolation: Σ_a N_a(x) φ_a over the nodes of the host element.
  auto interpolate = [&](const std::vector<double>& values, int components) {
    std::vector<double> out(locations.size() * components, 0.0);
    for (std::size_t node = 0; node < locations.size(); ++node) {
      const auto nodes = source.element_nodes(locations[node].element);
      for (std::size_t a = 0; a < nodes.size(); ++a) {
        const double w = locations[node].barycentric[a];
        for (int i = 0; i < components; ++i) {
          out[node * components + i] +=
              w * values[static_cast<std::size_t>(nodes[a]) * components + i];
        }
      }
    }
    return out;
  };
  state.velocity = interpolate(*velocity, 3);
  if (pressure) state.pressure = interpolate(*pressure, 1);
  if (acceleration) state.acceleration = interpolate(*acceleration, 3);
  if (transfer) *transfer = report;
  return state;
}

}  // namespace riley::fem

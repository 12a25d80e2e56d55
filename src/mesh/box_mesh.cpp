#include "mesh/box_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <random>

#include "core/error.hpp"
#include "mesh/simplex_geometry.hpp"

namespace riley::mesh {

int dimension_of(BoxSplit split) {
  return split == BoxSplit::right_diagonal || split == BoxSplit::alternating_diagonal ? 2 : 3;
}

namespace {

// Corner c of a cell (bits x, y, z) → node index.
struct Grid {
  std::array<int, 3> cells;
  int dimension;
  Index node(int i, int j, int k) const {
    return static_cast<Index>((static_cast<long long>(k) * (cells[1] + 1) + j) * (cells[0] + 1) +
                              i);
  }
  Index corner(int i, int j, int k, int c) const {
    return node(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
  }
};

// Kuhn cut: for each permutation of the axes, the path 0 → e_p0 → e_p0 + e_p1 → (1,1,1).
constexpr int kuhn[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                            {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
// Five-tetrahedra cut: the central tetrahedron on the even corners (0, 3, 5, 6) and one corner
// tetrahedron at each odd corner with its three (even) neighbours. The mirrored cut swaps the
// roles of even and odd corners (corner c ↦ c xor 1).
constexpr int five[5][4] = {{0, 3, 5, 6}, {1, 0, 3, 5}, {2, 0, 3, 6}, {4, 0, 5, 6}, {7, 3, 5, 6}};

void add_boundary_faces(const Grid& g, MeshInput& input) {
  const char* names[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  const int sides = 2 * g.dimension;
  input.boundaries.resize(static_cast<std::size_t>(sides));
  for (int s = 0; s < sides; ++s) input.boundaries[s].name = names[s];
  // Every exterior face of a box mesh lies on one side: list the simplex faces on each side.
  const int per_element = g.dimension + 1;
  const auto element_count = static_cast<Index>(input.elements.size() / per_element);
  for (Index e = 0; e < element_count; ++e) {
    for (int skip = 0; skip < per_element; ++skip) {
      std::array<Index, 3> face{};
      int n = 0;
      for (int k = 0; k < per_element; ++k) {
        if (k != skip) face[n++] = input.elements[e * per_element + k];
      }
      for (int axis = 0; axis < g.dimension; ++axis) {
        for (int side = 0; side < 2; ++side) {
          const double target = side == 0 ? 0.0 : static_cast<double>(g.cells[axis]);
          bool on_side = true;
          for (int m = 0; m < n; ++m) {
            // Grid coordinates are recovered from the node index (exact integers).
            long long id = face[m];
            const long long i = id % (g.cells[0] + 1);
            id /= (g.cells[0] + 1);
            const long long j = id % (g.cells[1] + 1);
            const long long k = id / (g.cells[1] + 1);
            const long long coordinate = axis == 0 ? i : axis == 1 ? j : k;
            on_side = on_side && static_cast<double>(coordinate) == target;
          }
          if (on_side) {
            auto& faces = input.boundaries[2 * axis + side].faces;
            faces.insert(faces.end(), face.begin(), face.begin() + n);
          }
        }
      }
    }
  }
}

}  // namespace

MeshInput box_mesh_input(const BoxSpec& spec) {
  const int d = dimension_of(spec.split);
  for (int c = 0; c < d; ++c) {
    if (spec.cells[c] < 1)
      throw core::InputError("box mesh", "every direction needs at least one cell");
    if (!(spec.upper[c] > spec.lower[c]))
      throw core::InputError("box mesh", "upper corner must exceed lower corner");
  }
  if (spec.jitter < 0.0 || spec.jitter >= 0.5) {
    throw core::InputError("box mesh",
                           fmt::format("jitter must be in [0, 0.5), found {}", spec.jitter));
  }
  Grid g{{spec.cells[0], spec.cells[1], d == 3 ? spec.cells[2] : 0}, d};
  MeshInput input;
  input.dimension = d;
  input.source = "box mesh";

  const int nk = d == 3 ? g.cells[2] : 0;
  const Vec3 h((spec.upper.x() - spec.lower.x()) / g.cells[0],
               (spec.upper.y() - spec.lower.y()) / g.cells[1],
               d == 3 ? (spec.upper.z() - spec.lower.z()) / g.cells[2] : 0.0);
  std::mt19937_64 random(spec.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int k = 0; k <= nk; ++k) {
    for (int j = 0; j <= g.cells[1]; ++j) {
      for (int i = 0; i <= g.cells[0]; ++i) {
        Vec3 x(spec.lower.x() + i * h.x(), spec.lower.y() + j * h.y(),
               d == 3 ? spec.lower.z() + k * h.z() : 0.0);
        if (i == g.cells[0]) x.x() = spec.upper.x();  // exact upper sides
        if (j == g.cells[1]) x.y() = spec.upper.y();
        if (d == 3 && k == nk) x.z() = spec.upper.z();
        const bool interior =
            i > 0 && i < g.cells[0] && j > 0 && j < g.cells[1] && (d == 2 || (k > 0 && k < nk));
        if (spec.jitter > 0.0 && interior) {
          for (int c = 0; c < d; ++c) x[c] += spec.jitter * h[c] * uniform(random);
        }
        input.coordinates.insert(input.coordinates.end(), {x.x(), x.y(), x.z()});
      }
    }
  }

  auto add = [&](std::initializer_list<Index> nodes) {
    input.elements.insert(input.elements.end(), nodes);
  };
  if (d == 2) {
    for (int j = 0; j < g.cells[1]; ++j) {
      for (int i = 0; i < g.cells[0]; ++i) {
        const Index a = g.node(i, j, 0), b = g.node(i + 1, j, 0), c = g.node(i + 1, j + 1, 0),
                    e = g.node(i, j + 1, 0);
        const bool flip = spec.split == BoxSplit::alternating_diagonal && (i + j) % 2 == 1;
        if (flip) {
          add({a, b, e});
          add({b, c, e});
        } else {
          add({a, b, c});
          add({a, c, e});
        }
      }
    }
  } else {
    for (int k = 0; k < g.cells[2]; ++k) {
      for (int j = 0; j < g.cells[1]; ++j) {
        for (int i = 0; i < g.cells[0]; ++i) {
          if (spec.split == BoxSplit::kuhn_six) {
            for (const auto& t : kuhn) {
              add({g.corner(i, j, k, t[0]), g.corner(i, j, k, t[1]), g.corner(i, j, k, t[2]),
                   g.corner(i, j, k, t[3])});
            }
          } else {
            const int mirror =
                spec.split == BoxSplit::five_alternating && (i + j + k) % 2 == 1 ? 1 : 0;
            for (const auto& t : five) {
              add({g.corner(i, j, k, t[0] ^ mirror), g.corner(i, j, k, t[1] ^ mirror),
                   g.corner(i, j, k, t[2] ^ mirror), g.corner(i, j, k, t[3] ^ mirror)});
            }
          }
        }
      }
    }
  }

  // Orient every element positively (the cut tables do not fix the orientation).
  const int per_element = d + 1;
  const auto element_count = static_cast<Index>(input.elements.size() / per_element);
  auto x = [&](Index n) {
    return Vec3(input.coordinates[3 * n], input.coordinates[3 * n + 1],
                input.coordinates[3 * n + 2]);
  };
  for (Index e = 0; e < element_count; ++e) {
    Index* nodes = input.elements.data() + static_cast<std::size_t>(e) * per_element;
    const double volume =
        d == 2 ? signed_triangle_area(x(nodes[0]), x(nodes[1]), x(nodes[2]))
               : signed_tetrahedron_volume(x(nodes[0]), x(nodes[1]), x(nodes[2]), x(nodes[3]));
    if (volume < 0.0) std::swap(nodes[1], nodes[2]);
  }

  add_boundary_faces(g, input);
  RawGroup region;
  region.name = "box";
  region.elements.resize(static_cast<std::size_t>(element_count));
  for (Index e = 0; e < element_count; ++e) region.elements[e] = e;
  input.regions.push_back(std::move(region));
  return input;
}

Mesh make_box_mesh(const BoxSpec& spec, const BuildOptions& options) {
  return build_mesh(box_mesh_input(spec), options);
}

}  // namespace riley::mesh

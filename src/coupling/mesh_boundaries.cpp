#include "coupling/mesh_boundaries.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <limits>

#include "core/error.hpp"

namespace riley::coupling {

using mesh::Index;

MeshBoundaries::MeshBoundaries(const mesh::Mesh& mesh, std::vector<BoundarySpec> specs)
    : mesh_(mesh), specs_(std::move(specs)) {
  std::vector<std::string> known;
  for (const mesh::NamedGroup& g : mesh.boundaries) known.push_back(g.name);
  face_boundary_.assign(static_cast<std::size_t>(mesh.boundary_face_count()), -1);
  for (std::size_t b = 0; b < specs_.size(); ++b) {
    const BoundarySpec& spec = specs_[b];
    const std::string where = spec.where.empty() ? spec.name : spec.where;
    const mesh::NamedGroup* group = mesh.find_boundary(spec.name);
    if (group == nullptr) {
      throw core::InputError(
          where, fmt::format("the mesh has no boundary named '{}' (its boundaries: {})", spec.name,
                             fmt::join(known, ", ")));
    }
    for (std::size_t other = 0; other < b; ++other) {
      if (specs_[other].name == spec.name) {
        throw core::InputError(where, fmt::format("boundary '{}' is given twice", spec.name));
      }
    }
    for (const Index f : group->members) {
      int& owner = face_boundary_[static_cast<std::size_t>(f)];
      if (owner < 0) owner = static_cast<int>(b);
    }
  }
  std::vector<std::string> missing;
  for (const mesh::NamedGroup& g : mesh.boundaries) {
    if (find(g.name) < 0) missing.push_back(g.name);
  }
  if (!missing.empty()) {
    const std::string where = specs_.empty() ? std::string() : specs_.front().where;
    throw core::InputError(where,
                           fmt::format("the mesh boundar{} {} ha{} no particle role: give each "
                                       "boundary of the mesh a role (inlet, outlet or wall)",
                                       missing.size() == 1 ? "y" : "ies", fmt::join(missing, ", "),
                                       missing.size() == 1 ? "s" : "ve"));
  }
  // Exterior faces are sorted by (element, local face): a CSR by element.
  first_face_of_element_.assign(static_cast<std::size_t>(mesh.element_count()) + 1, 0);
  for (Index f = 0; f < mesh.boundary_face_count(); ++f) {
    ++first_face_of_element_[static_cast<std::size_t>(mesh.boundary_face_element[f]) + 1];
  }
  for (std::size_t e = 0; e + 1 < first_face_of_element_.size(); ++e) {
    first_face_of_element_[e + 1] += first_face_of_element_[e];
  }
}

int MeshBoundaries::find(std::string_view name) const {
  for (std::size_t b = 0; b < specs_.size(); ++b) {
    if (specs_[b].name == name) return static_cast<int>(b);
  }
  return -1;
}

std::vector<int> MeshBoundaries::with_role(BoundaryRole role) const {
  std::vector<int> out;
  for (std::size_t b = 0; b < specs_.size(); ++b) {
    if (specs_[b].role == role) out.push_back(static_cast<int>(b));
  }
  return out;
}

Index MeshBoundaries::exterior_face(Index e, int local) const {
  const auto lo = first_face_of_element_[static_cast<std::size_t>(e)];
  const auto hi = first_face_of_element_[static_cast<std::size_t>(e) + 1];
  for (Index f = lo; f < hi; ++f) {
    if (mesh_.boundary_face_local[f] == local) return f;
  }
  return -1;
}

BoundaryCrossing MeshBoundaries::find_crossing(Index start, const Vec3& from,
                                               const Vec3& to) const {
  const int per_element = mesh_.nodes_per_element();
  // Barycentric coordinates are affine along the segment: λ_k(s) = λ_k(from) + s (λ_k(to) −
  // λ_k(from)). In each element the segment leaves at the smallest s where a decreasing λ_k
  // reaches 0, through the face opposite node k.
  auto barycentric = [&](Index e, const Vec3& p) {
    std::array<double, 4> lambda{};
    const Vec3 offset = p - mesh_.node(mesh_.element_nodes(e)[0]);
    double sum = 0;
    for (int k = 1; k < per_element; ++k) {
      lambda[k] = mesh_.shape_gradient(e, k).dot(offset);
      sum += lambda[k];
    }
    lambda[0] = 1.0 - sum;
    return lambda;
  };
  BoundaryCrossing result;
  Index e = start;
  const int max_steps = 100000;
  double entry_s = 0;  // where the segment entered e
  for (int step = 0; step < max_steps && e >= 0; ++step) {
    const auto a = barycentric(e, from);
    const auto b = barycentric(e, to);
    double exit_s = std::numeric_limits<double>::infinity();
    int exit_face = -1;
    for (int k = 0; k < per_element; ++k) {
      const double decrease = a[k] - b[k];
      if (decrease > 0 && b[k] < 0) {
        // Faces the segment crossed before it entered e (round-off near an edge) are skipped.
        const double s = std::max(a[k] / decrease, entry_s);
        if (s < exit_s) {
          exit_s = s;
          exit_face = k;
        }
      }
    }
    if (exit_face < 0) {  // no coordinate ends negative: `to` is in e
      result.kind = BoundaryCrossing::Kind::inside;
      result.element = e;
      result.point = to;
      return result;
    }
    const Index next =
        mesh_.element_neighbours[static_cast<std::size_t>(e) * per_element + exit_face];
    if (next < 0) {
      result.kind = BoundaryCrossing::Kind::crossed;
      result.element = e;
      result.face = exterior_face(e, exit_face);
      result.boundary = result.face >= 0 ? boundary_of_face(result.face) : -1;
      result.point = from + std::clamp(exit_s, 0.0, 1.0) * (to - from);
      return result;
    }
    e = next;
    entry_s = exit_s;
  }
  return result;  // unresolved
}

}  // namespace riley::coupling

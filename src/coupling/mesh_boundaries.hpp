#pragma once
// What the named boundaries of a mesh mean for the particles, and where a particle that left the
// mesh crossed its boundary.
//
// Every named boundary of the mesh (gmsh physical group of faces) has a role: an inlet (particles
// may be injected there), an outlet, or a wall. A particle whose centre leaves the mesh has
// crossed one exterior face; the face's boundary decides its fate (coupling::ParticleFates):
// through an inlet or an outlet it has exited, through a wall it is deposited there. Walls either
// touch the particles with the DEM wall model (WallInteraction::contact: the particle's centre
// should never reach the wall; if it does, it is deposited and counted as a penetration) or
// capture them when their centre reaches the wall (WallInteraction::deposit: the "stick"
// condition of Lagrangian tracking codes).
#include "core/named_choice.hpp"
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec.hpp"
#include "mesh/mesh.hpp"

namespace riley::coupling {

enum class BoundaryRole { inlet, outlet, wall };
enum class WallInteraction { contact, deposit };

inline constexpr core::NamedChoices<BoundaryRole, 3> boundary_roles{"boundary role",
                                                                   {"inlet", "outlet", "wall"}};
inline constexpr core::NamedChoices<WallInteraction, 2> wall_interactions{
    "wall interaction", {"contact", "deposit"}};
inline std::string_view to_string(BoundaryRole role) {
  return boundary_roles.name(role);
}
inline std::string_view to_string(WallInteraction interaction) {
  return wall_interactions.name(interaction);
}

struct BoundarySpec {
  std::string name;  // the mesh's physical group of faces
  BoundaryRole role = BoundaryRole::wall;
  WallInteraction interaction = WallInteraction::contact;  // walls only
  std::string where;  // for messages (the case-file key); empty: the name
};

// Where a straight path from a point inside the mesh to a point outside it leaves the mesh.
struct BoundaryCrossing {
  enum class Kind {
    crossed,    // through exterior face `face` at `point`
    inside,     // the end point is inside the mesh after all (in `element`)
    unresolved  // no crossing found (walk limit): report the particle as lost
  };
  Kind kind = Kind::unresolved;
  int boundary = -1;      // index into MeshBoundaries::specs(); -1: a face of no named boundary
  mesh::Index face = -1;  // exterior face index
  mesh::Index element = -1;
  Vec3 point = Vec3::Zero();
};

class MeshBoundaries {
 public:
  // Throws core::InputError (at spec.where) for a name the mesh does not have, a boundary given
  // twice, or (naming them) boundaries of the mesh without a role.
  MeshBoundaries(const mesh::Mesh& mesh, std::vector<BoundarySpec> specs);

  const mesh::Mesh& mesh() const { return mesh_; }
  const std::vector<BoundarySpec>& specs() const { return specs_; }
  std::size_t size() const { return specs_.size(); }
  // Index of the boundary with that name, or -1.
  int find(std::string_view name) const;
  // The indices of the boundaries with that role.
  std::vector<int> with_role(BoundaryRole role) const;

  // Boundary of an exterior face (-1: in no named boundary).
  int boundary_of_face(mesh::Index face) const {
    return face_boundary_[static_cast<std::size_t>(face)];
  }
  // Exterior face of local face `local` of element `e`, or -1 for an interior face.
  mesh::Index exterior_face(mesh::Index e, int local) const;

  // Walks the segment from `from` (inside element `start`) to `to` through the elements it
  // crosses, and returns the exterior face where it leaves the mesh (thesis §4.5.1: the search
  // for a particle that left its host).
  BoundaryCrossing find_crossing(mesh::Index start, const Vec3& from, const Vec3& to) const;

 private:
  const mesh::Mesh& mesh_;
  std::vector<BoundarySpec> specs_;
  std::vector<int> face_boundary_;                  // per exterior face
  std::vector<mesh::Index> first_face_of_element_;  // CSR into the (element, local)-sorted faces
};

}  // namespace riley::coupling

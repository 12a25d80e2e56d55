#pragma once
// Walls of the DEM contact model from the wall boundaries of the mesh (thesis §A.1: the bounding
// surfaces are triangulated; each triangle is a rigid face): one dem::TriangleSurface per named
// wall boundary with WallInteraction::contact, added to a dem::ContactModel.
#include <memory>
#include <string_view>
#include <vector>

#include "coupling/mesh_boundaries.hpp"
#include "dem/contact_model.hpp"
#include "dem/triangle_surface.hpp"

namespace riley::coupling {

// The exterior triangles of a named boundary of a 3D mesh, as a DEM surface (nodes renumbered).
// Throws core::InputError for a 2D mesh or an unknown boundary.
std::shared_ptr<dem::TriangleSurface> boundary_surface(const mesh::Mesh& mesh,
                                                       std::string_view boundary);

// Adds every contact wall of `boundaries` to `contacts` (material `wall_material`); returns the
// wall index in the contact model of each boundary (-1: not a contact wall).
std::vector<int> add_contact_walls(const MeshBoundaries& boundaries, dem::ContactModel& contacts,
                                   int wall_material);

}  // namespace riley::coupling

#pragma once
// The flow on a mesh that tracked particles see ([simulation] type = "frozen_flow" and
// "coupled"; keys in docs/case-reference/coupling.md): the mesh, the stored or analytic flow at
// its nodes, and the derivative recovery.
#include <memory>

#include "coupling/nodal_flow_state.hpp"
#include "io/case_file.hpp"
#include "mesh/mesh.hpp"
#include "particles/mre_model.hpp"
#include "recovery/recovery.hpp"

namespace riley::sim {

// [mesh] file = "x.msh" (gmsh 4.1) or [mesh.box] (a box of tetrahedra; boundaries x_min … z_max).
mesh::Mesh read_tracking_mesh(io::CaseFile& c);

// flow.recovery: the derivative recovery of a nodal velocity on `mesh` (thesis §4.4).
std::unique_ptr<recovery::Recovery> read_recovery(io::CaseFile& c, const mesh::Mesh& mesh);

// The fluid state at the nodes: a stored velocity (flow.file) with recovered derivatives, or the
// nodal values of an analytic flow ([fluid.flow], for verification).
coupling::NodalFlowState read_flow_state(io::CaseFile& c, const mesh::Mesh& mesh,
                                         const particles::MreModel& model);

// The key groups (docs/case-reference/coupling.md, `riley keys`).
const core::KeyGroup& recovery_key_group();
const core::KeyGroup& tracking_mesh_key_group();

}  // namespace riley::sim

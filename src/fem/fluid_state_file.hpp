#pragma once
// The initial state of a fluid run taken from the fields of an earlier run: a .vtu written by
// Riley (fluid/fluid_NNNNNNNN.vtu or last_good.vtu, see fluid_output.hpp), on the same mesh or on
// another mesh of the same domain (a refined one, say).
//
// Same mesh (the same points in the same order): the nodal values are copied, so a run continues
// where the earlier one stopped; with the file's ∂u/∂t the first step is a Bossak step as in the
// uninterrupted run. Another mesh: each node of the new mesh is located in the file's mesh
// (mesh::PointLocator) and the file's P1 fields are interpolated there (barycentric weights), so
// a P1 field moves exactly to a nested refinement. Nodes outside the file's mesh — on a curved
// boundary whose new nodes were placed on the curve, outside the old chords — take the value at
// the nearest point of the closest element of the file's mesh. They must lie within a quarter of
// that element's size h_e: the sagitta of a chord of length h on a circle of radius r is h²/(8r),
// ≤ h/8 for any boundary resolved by six or more chords per circle, while a point farther out
// means the two meshes do not cover the same domain (an error).
//
// What a .vtu does not hold starts afresh: the dynamic subscales (zero) and, on another mesh,
// nothing else. The interpolated velocity is not discretely divergence-free on the new mesh; the
// first step projects it (its pressure absorbs the difference).
#include <filesystem>
#include <vector>

#include "mesh/mesh.hpp"

namespace riley::fem {

struct FluidState {
  std::vector<double> velocity;      // m/s, 3 per node of the target mesh
  std::vector<double> pressure;      // Pa, 1 per node; empty when the file has no "pressure"
  std::vector<double> acceleration;  // ∂u/∂t (m/s²), 3 per node; empty when the file has none
};

// How the state reached the target mesh, for the log and for tests.
struct FluidStateTransfer {
  bool same_mesh = false;           // copied node by node
  mesh::Index file_nodes = 0;       // points of the file's mesh
  mesh::Index outside_nodes = 0;    // target nodes outside the file's mesh (nearest point used)
  double max_outside_distance = 0;  // m, the farthest of them
};

// Reads `file` and moves its state to `target`. Throws core::InputError (where = the file) when
// the file is not a Riley .vtu, has no 3-component "velocity" point array, has arrays of the
// wrong length, holds cells that are not the target's simplices, or does not cover the target.
FluidState read_fluid_state(const std::filesystem::path& file, const mesh::Mesh& target,
                            FluidStateTransfer* transfer = nullptr);

}  // namespace riley::fem

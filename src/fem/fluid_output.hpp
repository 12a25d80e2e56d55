#pragma once
// Output of fluid fields: the mesh and the nodal fields as a VTK unstructured grid (written by
// io::write_vtu), and point samples of the fields (probes) by barycentric interpolation.
#include "fem/fluid_solver.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/point_locator.hpp"

namespace riley::fem {

// The mesh alone as a VTK unstructured grid: points and cells (triangles or tetrahedra), no data.
io::UnstructuredGrid mesh_grid(const mesh::Mesh& mesh);

// Points, cells and the point data "velocity" (m/s, 3 components) and "pressure" (Pa), in a
// transient run once it is known "acceleration" (∂u/∂t, m/s², 3 components: what a run started
// from these fields needs for a Bossak first step, fluid_state_file.hpp), and the cell data
// "viscosity" (kinematic, m²/s) for non-Newtonian fluids.
io::UnstructuredGrid fluid_grid(const FluidSolver& solver);

struct PointSample {
  Vec3 velocity = Vec3::Zero();  // m/s
  double pressure = 0.0;         // Pa
};

// The P1 interpolant at a located point (location.found() must hold).
PointSample sample_at(const FluidSolver& solver, const mesh::PointLocation& location);

}  // namespace riley::fem

# One-way coupling (thesis §4.5–4.6): flows on meshes for the particle engine (MeshFlow), particle
# fates at boundaries, injection from a named boundary, walls from the mesh, the coupled and
# frozen-flow time loops.
file(GLOB coupling_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
riley_add_module(coupling SOURCES ${coupling_sources}
  DEPENDS riley_core riley_io riley_flows riley_particles riley_mesh riley_recovery riley_dem
          OpenMP::OpenMP_CXX fmt::fmt)

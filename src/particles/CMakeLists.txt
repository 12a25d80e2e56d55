# The particle engine: store, force laws (forces/), the Maxey–Riley integrator.
file(GLOB particles_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/forces/*.cpp)
riley_add_module(particles SOURCES ${particles_sources}
  DEPENDS riley_core riley_history riley_flows OpenMP::OpenMP_CXX)

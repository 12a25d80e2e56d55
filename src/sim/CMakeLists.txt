# The simulation core: the time loop and its stages, the run types composed of them, the case
# readers of the modules that do not read cases themselves, and the entry point run_case().
file(GLOB_RECURSE sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
riley_add_module(sim SOURCES ${sim_sources}
  DEPENDS riley_core riley_io riley_history riley_flows riley_particles riley_dem riley_mesh
          riley_fem riley_recovery riley_coupling riley_validity OpenMP::OpenMP_CXX fmt::fmt)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
riley_add_test(test_particles SOURCES ${test_sources}
  DEPENDS riley_particles riley_reference LABELS unit verification)

# Closed-form and reference solutions used by tests, benchmarks and verification commands.
file(GLOB reference_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
riley_add_module(reference SOURCES ${reference_sources} DEPENDS riley_core)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
riley_add_test(test_reference SOURCES ${test_sources} DEPENDS riley_reference LABELS verification)

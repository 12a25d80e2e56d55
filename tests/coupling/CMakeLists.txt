if(NOT TARGET riley_coupling)
  return()
endif()
riley_add_test(test_coupling_units SOURCES test_mesh_flow.cpp
  DEPENDS riley_coupling LABELS unit)
riley_add_test(test_coupling_verification SOURCES test_tracking_convergence.cpp
  DEPENDS riley_coupling LABELS verification)
riley_add_test(test_coupling_fates SOURCES test_fates_injection.cpp
  DEPENDS riley_coupling LABELS unit verification)
# `riley run` with [simulation] type = "frozen_flow" (src/app/coupled_run.cpp), end to end.
if(TARGET riley)
  add_executable(test_frozen_flow_cli test_frozen_flow_cli.cpp)
  target_link_libraries(test_frozen_flow_cli PRIVATE riley_options riley_io riley_mesh GTest::gtest_main)
  set_target_properties(test_frozen_flow_cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_dependencies(test_frozen_flow_cli riley)
  target_compile_definitions(test_frozen_flow_cli PRIVATE RILEY_EXECUTABLE_PATH="$<TARGET_FILE:riley>")
  gtest_discover_tests(test_frozen_flow_cli DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "unit;verification")
endif()

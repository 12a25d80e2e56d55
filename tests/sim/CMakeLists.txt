# The simulation core in-process (no subprocess): the time loop and its stages, and every run
# type through sim::run_case against a closed form.
riley_add_test(test_simulation SOURCES test_simulation.cpp DEPENDS riley_sim LABELS unit)
riley_add_test(test_run_types SOURCES test_run_types.cpp DEPENDS riley_sim riley_mesh
  LABELS verification)
target_compile_definitions(test_run_types PRIVATE RILEY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

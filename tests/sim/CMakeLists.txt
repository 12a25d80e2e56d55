# The simulation core in-process (no subprocess): the time loop and its stages, and every run
# type through sim::run_case against a closed form.
riley_add_test(test_simulation SOURCES test_simulation.cpp DEPENDS riley_sim LABELS unit)
riley_add_test(test_run_types SOURCES test_run_types.cpp DEPENDS riley_sim riley_mesh
  LABELS verification)
target_compile_definitions(test_run_types PRIVATE RILEY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
riley_add_test(test_case_schema SOURCES test_case_schema.cpp DEPENDS riley_sim LABELS unit)
target_compile_definitions(test_case_schema PRIVATE RILEY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The module layering of docs/developer-guide.md on the sources (no build dependency).
riley_add_test(test_layering SOURCES test_layering.cpp LABELS unit)
target_compile_definitions(test_layering PRIVATE RILEY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Two-way coupling of a coupled run (thesis §4.8): a settling sphere against its closed forms.
riley_add_test(test_two_way SOURCES test_two_way.cpp DEPENDS riley_sim riley_mesh
  LABELS verification)
target_compile_definitions(test_two_way PRIVATE RILEY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# A fixed particle bed in a column: release files, fixed particles, bed.csv.
riley_add_test(test_fixed_bed SOURCES test_fixed_bed.cpp DEPENDS riley_sim riley_mesh
  LABELS verification)
target_compile_definitions(test_fixed_bed PRIVATE RILEY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

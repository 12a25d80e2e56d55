riley_add_test(test_recovery
  SOURCES test_names.cpp test_test_fields.cpp test_exactness.cpp test_method_identities.cpp
  DEPENDS riley_recovery LABELS unit)
target_compile_definitions(test_recovery PRIVATE RILEY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

riley_add_test(test_recovery_convergence
  SOURCES test_convergence.cpp test_ffc_regular_meshes.cpp
  DEPENDS riley_recovery LABELS verification slow)
target_compile_definitions(test_recovery_convergence PRIVATE RILEY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The `riley recover` command is compiled from src/app into this test (the riley executable
# globs the same file).
riley_add_test(test_recover_command
  SOURCES test_recover_command.cpp ${CMAKE_SOURCE_DIR}/src/app/recover_command.cpp
  DEPENDS riley_recovery riley_fem riley_io OpenMP::OpenMP_CXX LABELS unit)
target_compile_definitions(test_recover_command PRIVATE RILEY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The applicability report (thesis Chapter 2): each criterion against hand computations, the
# settling-coefficient integral against quadrature, and the thesis's two examples.
riley_add_test(test_validity
  SOURCES test_dimensionless_numbers.cpp test_force_scaling.cpp test_rarefaction.cpp
          test_brownian_motion.cpp test_settling_coefficient.cpp test_collisions.cpp
          test_criteria.cpp test_verdicts.cpp test_thesis_examples.cpp test_rendering.cpp
  DEPENDS riley_validity LABELS unit verification)

# The applicability report of case files (sim/cases/validity_case.hpp) and `riley check`
# (src/app/check_command.cpp, compiled into the test) on the example cases.
riley_add_test(test_check_command
  SOURCES test_check_command.cpp ${CMAKE_SOURCE_DIR}/src/app/check_command.cpp
  DEPENDS riley_sim CLI11::CLI11 LABELS unit verification)
target_compile_definitions(test_check_command PRIVATE RILEY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

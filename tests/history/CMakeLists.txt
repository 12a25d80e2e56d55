# Tests of the history module: unit tests (weights, bookkeeping, tables, kernel errors) and
# verification tests (closed-form sine convolution, convergence orders, window + tail).
riley_add_test(test_history_unit
  SOURCES test_window_weights.cpp test_exponential_weights.cpp test_quadrature_clock.cpp
    test_kernel_table.cpp test_kernel_error.cpp test_history_integral.cpp
  DEPENDS riley_history riley_reference OpenMP::OpenMP_CXX LABELS unit)
riley_add_test(test_history_verification
  SOURCES test_sine_convergence.cpp test_periodic_error.cpp
  DEPENDS riley_history riley_reference LABELS verification)
# `riley kernel-fit` (src/history/kernel_fit): costs, solvers, tiny fits, shipped tables.
file(GLOB kernel_fit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_kernel_fit*.cpp)
riley_add_test(test_kernel_fit SOURCES ${kernel_fit_tests}
  DEPENDS riley_history LABELS unit verification)

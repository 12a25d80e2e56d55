# The Boussinesq–Basset history integral: window weights, exponential tail, kernel tables and
# kernel-error bounds (thesis Ch. 3, App. B, D, E, F).
riley_add_module(history
  SOURCES
    exponential_weights.cpp
    gauss_legendre.cpp
    history_integral.cpp
    kernel_error.cpp
    kernel_table.cpp
    quadrature_clock.cpp
    window_weights.cpp
  DEPENDS riley_core)
add_subdirectory(kernel_fit)

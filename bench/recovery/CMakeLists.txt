riley_add_benchmark(bench_recovery SOURCES bench_recovery.cpp DEPENDS riley_recovery)

# The full convergence study (thesis §4.4.2): run by run_study.sh, plotted by plot_study.py.
add_executable(recovery_study recovery_study.cpp)
target_link_libraries(recovery_study PRIVATE riley_options riley_recovery)
target_compile_definitions(recovery_study PRIVATE RILEY_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}")

# Boundary-layer against interior errors of one method (docs/verification/recovery.md, FFC on
# regular meshes).
add_executable(boundary_layer_errors boundary_layer_errors.cpp)
target_link_libraries(boundary_layer_errors PRIVATE riley_options riley_recovery)
target_compile_definitions(boundary_layer_errors PRIVATE RILEY_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}")

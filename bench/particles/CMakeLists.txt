riley_add_benchmark(bench_mre SOURCES bench_mre.cpp DEPENDS riley_particles riley_flows
  OpenMP::OpenMP_CXX)
add_executable(bench_mre_cost_vs_time cost_vs_time.cpp)
target_link_libraries(bench_mre_cost_vs_time PRIVATE riley_options riley_particles riley_flows
  OpenMP::OpenMP_CXX)
add_executable(bench_candelier_study candelier_study.cpp)
target_link_libraries(bench_candelier_study PRIVATE riley_options riley_particles riley_flows
  riley_reference)

# 10^5 spheres in a box under gravity, Hertz–Mindlin: wall time per step and contacts per second.
riley_add_benchmark(bench_dem_settling SOURCES bench_settling.cpp DEPENDS riley_dem
  OpenMP::OpenMP_CXX)
# The full elastic-gas energy run (bench/dem/energy_gas.sh).
add_executable(bench_dem_energy_gas energy_gas.cpp)
target_include_directories(bench_dem_energy_gas PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
target_link_libraries(bench_dem_energy_gas PRIVATE riley_options riley_dem OpenMP::OpenMP_CXX)

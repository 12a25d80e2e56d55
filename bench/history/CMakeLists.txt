# One history-force update for 10^6 particles against the machine's memory bandwidth.
riley_add_benchmark(bench_history SOURCES bench_history.cpp DEPENDS riley_history OpenMP::OpenMP_CXX)

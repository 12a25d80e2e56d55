# The `riley` program: the command line only. Its sources are compiled into the executable; the
# simulation itself is the library riley_sim.
add_executable(riley main.cpp run_command.cpp extra_commands.cpp check_command.cpp
                     keys_command.cpp kernel_fit_command.cpp recover_command.cpp)
target_link_libraries(riley PRIVATE riley_options riley_sim riley_io riley_history riley_mesh
                                    riley_recovery riley_validity CLI11::CLI11 OpenMP::OpenMP_CXX)

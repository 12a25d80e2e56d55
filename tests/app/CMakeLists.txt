# End-to-end tests of the `riley` program: they run the executable on case files.
riley_add_cli_test(test_cli SOURCES test_cli.cpp DEPENDS riley_io LABELS unit)
# `riley kernel-fit` and coefficients = "file:PATH.toml".
riley_add_cli_test(test_kernel_fit_cli SOURCES test_kernel_fit_cli.cpp DEPENDS riley_history
  LABELS unit)

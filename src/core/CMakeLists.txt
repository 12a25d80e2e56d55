riley_add_module(core
  SOURCES log.cpp progress.cpp interrupt.cpp case_keys.cpp
  DEPENDS fmt::fmt Eigen3::Eigen)

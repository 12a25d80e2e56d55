# The fluid solver: P1/P1 VMS-stabilized Navier–Stokes (thesis §4.3, Appendix G), PETSc solves.
file(GLOB fem_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# PETSc from Debian (libpetsc-real-dev) through pkg-config; its headers include mpi.h.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
find_package(MPI REQUIRED COMPONENTS CXX)

riley_add_module(fem SOURCES ${fem_sources}
  DEPENDS riley_core riley_mesh riley_io OpenMP::OpenMP_CXX)
target_link_libraries(riley_fem PUBLIC PkgConfig::PETSC MPI::MPI_CXX)

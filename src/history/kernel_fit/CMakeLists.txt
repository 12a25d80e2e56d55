# `riley kernel-fit` (thesis §3.3.2, App. E): optimal exponential tails for any m, the kernel-table
# files (TOML) and the tables shipped in data/kernel_tables/. Compiled into riley_history, whose
# kernel_table(name, m) serves the shipped sets by name ("riley_I1", "riley_I2t").

# Embed data/kernel_tables/<cost>_m<MM>.toml into a generated source (no data path at run time).
set(kernel_table_directory ${PROJECT_SOURCE_DIR}/data/kernel_tables)
file(GLOB kernel_table_files CONFIGURE_DEPENDS ${kernel_table_directory}/*_m[0-9][0-9].toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${kernel_table_files})
set(RILEY_KERNEL_TABLE_ENTRIES "")
foreach(file ${kernel_table_files})
  get_filename_component(stem ${file} NAME_WE)
  string(REGEX MATCH "^([a-z0-9]+)_m0*([0-9]+)$" matched "${stem}")
  file(READ ${file} text)
  string(APPEND RILEY_KERNEL_TABLE_ENTRIES
    "      {\"${CMAKE_MATCH_1}\", ${CMAKE_MATCH_2}, \"${stem}.toml\", R\"toml(${text})toml\"},\n")
endforeach()
configure_file(shipped_kernel_tables_data.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/shipped_kernel_tables_data.cpp @ONLY)

target_sources(riley_history PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/bounded_quasi_newton.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/box_qp.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fit_starts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/i1_cost.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernel_fit.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernel_table_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/nelder_mead.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shipped_kernel_tables.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shipped_kernel_tables_data.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tail_quadratic_form.cpp)
target_link_libraries(riley_history PUBLIC Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus)

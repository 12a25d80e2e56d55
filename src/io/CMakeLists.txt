riley_add_module(io
  SOURCES case_file.cpp atomic_file.cpp csv_writer.cpp csv_table.cpp vtk_xml.cpp run_keys.cpp
  DEPENDS riley_core tomlplusplus::tomlplusplus)

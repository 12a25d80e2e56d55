# Modules, bottom-up: each folder is one library and one namespace (see docs/developer-guide.md).
foreach(module core io history flows reference particles dem mesh fem recovery coupling validity sim app)
  add_subdirectory(${module})
endforeach()

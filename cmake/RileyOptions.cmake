# Compiler flags shared by every Riley target, collected in one interface library.
add_library(riley_options INTERFACE)
target_compile_options(riley_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
# No code reads errno after a math call or enables floating-point traps. Without these flags every
# std::sqrt carries a branch to the errno-setting library call and std::floor is not vectorized,
# so loops with one of them stay scalar. Computed values are unchanged (no reassociation).
target_compile_options(riley_options INTERFACE -fno-math-errno -fno-trapping-math)
target_include_directories(riley_options INTERFACE
  ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)

if(RILEY_NATIVE)
  target_compile_options(riley_options INTERFACE -march=native)
endif()

if(RILEY_SANITIZE)
  target_compile_options(riley_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(riley_options INTERFACE -fsanitize=address,undefined)
endif()

# riley_add_module(<name> SOURCES ... DEPENDS ...): one library per folder of src/.
function(riley_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(riley_${name} STATIC ${ARG_SOURCES})
  target_link_libraries(riley_${name} PUBLIC riley_options ${ARG_DEPENDS})
endfunction()

# riley_add_test(<name> SOURCES ... DEPENDS ...): one GoogleTest executable, registered with ctest.
function(riley_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE riley_options GTest::gtest_main ${ARG_DEPENDS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)  # tests/support/
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "RILEY_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endfunction()

# riley_add_cli_test(<name> SOURCES ... DEPENDS ... LABELS ...): an end-to-end test that runs the
# `riley` program (tests/support/riley_cli.hpp); it knows the program as RILEY_EXECUTABLE_PATH and
# the source tree as RILEY_SOURCE_DIR_FALLBACK. Nothing is added when `riley` is not built.
function(riley_add_cli_test name)
  if(NOT TARGET riley)
    return()
  endif()
  riley_add_test(${name} ${ARGN})
  add_dependencies(${name} riley)
  target_compile_definitions(${name} PRIVATE RILEY_EXECUTABLE_PATH="$<TARGET_FILE:riley>"
    RILEY_SOURCE_DIR_FALLBACK="${CMAKE_SOURCE_DIR}")
endfunction()

# riley_add_benchmark(<name> SOURCES ... DEPENDS ...): a Google Benchmark executable in bin/.
function(riley_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE riley_options benchmark::benchmark ${ARG_DEPENDS})
endfunction()

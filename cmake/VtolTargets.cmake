# Helpers that keep every component's CMakeLists short and alike.

# Warnings for our own code only (generated IDL code and third-party headers are exempt).
function(vtol_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
endfunction()

# vtol_library(NAME SOURCES ... DEPS ...): a static library with include/ as public headers.
function(vtol_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  vtol_warnings(${name})
endfunction()

# vtol_executable(NAME SOURCES ... DEPS ...): a binary in build/bin/.
function(vtol_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  vtol_warnings(${name})
endfunction()

# vtol_gtest(NAME SOURCES ... DEPS ... LABELS ... [TIMEOUT s]): one gtest binary whose tests
# are discovered one by one by CTest and labelled with the component (and `integration`
# where several processes are started). Tests run from the source tree root so that
# relative paths such as config/... and ../shared/... resolve as in CI.
function(vtol_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE
    VTOL_SOURCE_DIR="${VTOL_SOURCE_DIR}" VTOL_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  vtol_warnings(${name})
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${VTOL_SOURCE_DIR}
    PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
  # Labels are set after discovery: a list inside PROPERTIES reaches the discovery script
  # split at its semicolons (CMake 3.25), so every label after the first became a property
  # name and `ctest -L integration` found nothing. The discovered names are in <name>_TESTS.
  set(labels_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_script}
    "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_script})
endfunction()

# vtol_benchmark(NAME SOURCES ... DEPS ...): a Google Benchmark binary in build/bin/.
function(vtol_benchmark name)
  if(NOT VTOL_BUILD_BENCH)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark Threads::Threads)
  target_compile_definitions(${name} PRIVATE
    VTOL_SOURCE_DIR="${VTOL_SOURCE_DIR}" VTOL_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  vtol_warnings(${name})
endfunction()

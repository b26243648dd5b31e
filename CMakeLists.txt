# Fault-tolerant flight stack for a tiltrotor VTOL: detection -> identification -> recovery,
# one process per component, IDL-typed topics over Cyclone DDS.
#
# Layout: idl/ (topic types), components/<name>/ (core library, DDS node, main),
# sim/ (DART plant, the only place DART is linked), tests/<name>/ (gtest suites),
# tools/ (bootstrap, test, bench, replay/eval). Executables land in build/bin/.
cmake_minimum_required(VERSION 3.20)
project(vtol_ftc VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(VTOL_BUILD_SIM "Build the DART plant (sim/)" ON)
option(VTOL_BUILD_BENCH "Build the Google Benchmark suites" ON)
# A separate build of the libFuzzer targets (tests/fuzz/): clang only, every library
# instrumented with -fsanitize=fuzzer-no-link,address,undefined; the plant, benchmarks and
# gtest suites are left out. tools/test.sh makes it in build-fuzz/ (docs/DEPLOYMENT.md).
option(VTOL_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang)" OFF)
if(VTOL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VTOL_FUZZ needs clang: configure with -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "
                        "(tools/bootstrap.sh installs it)")
  endif()
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer,address,undefined)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer,address,undefined)
  check_cxx_source_compiles(
    "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
    VTOL_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT VTOL_HAVE_LIBFUZZER)
    message(FATAL_ERROR "clang cannot link -fsanitize=fuzzer,address,undefined: the libFuzzer runtime "
                        "(Debian package libclang-rt-dev) is missing; tools/bootstrap.sh installs it")
  endif()
  set(VTOL_BUILD_SIM OFF CACHE BOOL "" FORCE)
  set(VTOL_BUILD_BENCH OFF CACHE BOOL "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CycloneDDS REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(TCMALLOC REQUIRED IMPORTED_TARGET libtcmalloc_minimal)
if(VTOL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VtolTargets)

enable_testing()
include(GoogleTest)

# Where tests and tools find the repository's config/ and the shared data.
set(VTOL_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(sim)  # the plant itself only with VTOL_BUILD_SIM
add_subdirectory(tools)
if(VTOL_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(tests)
endif()

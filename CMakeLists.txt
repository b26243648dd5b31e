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
if(VTOL_BUILD_SIM)
  add_subdirectory(sim)
endif()
add_subdirectory(tools)
add_subdirectory(tests)

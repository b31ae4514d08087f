# driftstrip: strip-theory seakeeping for a ship at a drift angle (Alternative Strip Method).
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.22)
project(driftstrip VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DRIFTSTRIP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DRIFTSTRIP_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(DRIFTSTRIP_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang; docs/robustness.md)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra)
if(DRIFTSTRIP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DRIFTSTRIP_BUILD_FUZZERS needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Module dependency graph (docs/architecture.md):
#   geometry_core  <- geometry_io (assimp) , geometry_cgal (CGAL)
#   solver         (Eigen only; starts from section contours, knows no meshes)
#   apps/driftstrip links all of them.
add_subdirectory(geometry)
add_subdirectory(solver)
add_subdirectory(apps)

if(DRIFTSTRIP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(DRIFTSTRIP_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(DRIFTSTRIP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

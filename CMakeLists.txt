cmake_minimum_required(VERSION 3.20)
project(vsclab VERSION 0.1.0 DESCRIPTION "Variable-structure control laboratory" LANGUAGES CXX)

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VSCLAB_BUILD_TESTS "Build the unit tests" ${PROJECT_IS_TOP_LEVEL})
option(VSCLAB_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(VSCLAB_BUILD_STUDIES "Build the vsclab CLI and the study machinery" ON)
option(BUILD_SHARED_LIBS "Build shared libraries" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(VsclabComponents)
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED)
find_package(fmt REQUIRED)

add_library(vsclab_warnings INTERFACE)
target_compile_options(vsclab_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>
  # GCC 12 reports a false -Wrestrict inside libstdc++'s string concatenation (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

add_subdirectory(core)
add_subdirectory(plants)
add_subdirectory(controllers)
if(VSCLAB_BUILD_STUDIES)
  add_subdirectory(studies)
endif()
if(VSCLAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VSCLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

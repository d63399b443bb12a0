cmake_minimum_required(VERSION 3.20)
project(vsclab VERSION 0.1.0 DESCRIPTION "Variable-structure control laboratory" LANGUAGES CXX)

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VSCLAB_BUILD_TESTS "Build the unit tests" ${PROJECT_IS_TOP_LEVEL})
option(VSCLAB_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(VSCLAB_BUILD_STUDIES "Build the vsclab CLI and the study machinery" ON)
option(BUILD_SHARED_LIBS "Build shared libraries" OFF)
option(VSCLAB_BUILD_FUZZERS "Build the libFuzzer targets (needs Clang)" OFF)
set(VSCLAB_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (docs/reliability.md)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(VsclabComponents)
include(VsclabPch)
# Unity build (docs/development.md, "The unity build"): each library's, program's and test
# executable's sources compiled in batches, one compiler run per batch. Most of vsclab's units
# are small, and most of their compile time was the headers (Eigen, fmt, Boost, the standard
# library), parsed once per batch instead of once per file. Units with options of their own (the
# lane units) stay apart. OFF suits edit-compile cycles on one file.
option(VSCLAB_UNITY_BUILD "Compile each target's sources in batches (CMake's unity build)" ON)
set(CMAKE_UNITY_BUILD ${VSCLAB_UNITY_BUILD})
include(GNUInstallDirs)
if(BUILD_SHARED_LIBS)
  # Installed libraries find each other, and bin/vsclab finds them: lib/ relative to their own folder.
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

if(VSCLAB_SANITIZE)
  # -g1: line tables only, all a sanitizer's stack trace needs (file:line of every frame); full
  # debug information made the sanitizer build's objects and executables several times larger
  # and slower to compile, link and start (docs/development.md).
  add_compile_options(-fsanitize=${VSCLAB_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${VSCLAB_SANITIZE})
endif()
if(VSCLAB_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VSCLAB_BUILD_FUZZERS needs Clang (libFuzzer): configure with CXX=clang++")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The lane path (SIMD ensembles of cases, core/include/vsclab/core/lanes.h): x86-64 with GCC or
# Clang, and xsimd (Debian: libxsimd-dev). VSCLAB_WITH_LANES=OFF builds without it even where
# xsimd is installed: the build a machine without xsimd gets (CI's sanitizer build is one).
option(VSCLAB_WITH_LANES "The SIMD lane path, when xsimd is found" ON)
set(VSCLAB_HAVE_LANES OFF)
if(VSCLAB_WITH_LANES AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  find_package(xsimd QUIET)
  if(xsimd_FOUND)
    set(VSCLAB_HAVE_LANES ON)
  endif()
endif()
message(STATUS "vsclab: lane path (AVX2/AVX-512 ensembles) ${VSCLAB_HAVE_LANES}")
find_package(Boost 1.71 REQUIRED)
find_package(fmt REQUIRED)

# GCC assumes that a global function of position-independent code may be interposed at load
# time and does not inline it into its callers; vsclab relies on no such interposition, and its
# per-stage path (a block's calc() inlined into its fused hook, fused_block.h) needs the
# inlining. Clang behaves this way by default.
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)

# A program or library records only the shared libraries it uses: a test of the blocks does not
# load pagmo2 (with TBB and Boost.Serialization), whose static initialisation was most of the
# start-up of every test process under the sanitizers (docs/development.md).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_link_options(LINKER:--as-needed)
endif()

# Warnings for the project's own targets (a function, not a target: nothing to export).
function(vsclab_warnings target)
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>
    # GCC 12 reports a false -Wrestrict inside libstdc++'s string concatenation (GCC bug 105329).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
endfunction()

# With the fuzzers, libFuzzer's coverage instrumentation goes into every library they reach (and
# the vsclab program), not into the tests and benchmarks, which do not need it.
if(VSCLAB_BUILD_FUZZERS)
  get_directory_property(vsclab_compile_options COMPILE_OPTIONS)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
add_subdirectory(core)
add_subdirectory(plants)
add_subdirectory(controllers)
if(VSCLAB_BUILD_STUDIES)
  add_subdirectory(studies)
endif()
# The Python package (python/CMakeLists.txt, docs/python.md): on when pybind11 and a Python with
# NumPy are found. The first python3 on PATH may lack NumPy (a pyenv shim): then Debian's
# /usr/bin/python3 is taken if it has it (Python3_EXECUTABLE chooses another).
option(VSCLAB_WITH_PYTHON "Build the vsclab Python module when pybind11 and NumPy are found" ON)
set(VSCLAB_PYTHON_BUILT OFF)
if(VSCLAB_WITH_PYTHON AND VSCLAB_BUILD_STUDIES)
  include(VsclabPython)
  vsclab_choose_python()
  add_subdirectory(python)
else()
  message(STATUS "vsclab: Python module OFF (VSCLAB_WITH_PYTHON=${VSCLAB_WITH_PYTHON})")
endif()
if(VSCLAB_BUILD_FUZZERS)
  set_directory_properties(PROPERTIES COMPILE_OPTIONS "${vsclab_compile_options}")
endif()
if(VSCLAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VSCLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VSCLAB_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Installed package: find_package(vsclab CONFIG) gives vsclab::core, ::plants, ::controllers,
# ::studies; export() makes the build tree usable the same way.
include(CMakePackageConfigHelpers)
set(VSCLAB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/vsclab)
set(vsclab_exported vsclab_core vsclab_plants vsclab_controllers)
if(VSCLAB_BUILD_STUDIES)
  list(APPEND vsclab_exported vsclab_studies)
endif()
install(TARGETS ${vsclab_exported} EXPORT vsclabTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir core plants controllers studies)
  install(DIRECTORY ${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES cmake/VsclabComponents.cmake DESTINATION ${VSCLAB_INSTALL_CMAKEDIR})
# The build tree is a package too (export() below): the same functions beside its config.
configure_file(cmake/VsclabComponents.cmake ${PROJECT_BINARY_DIR}/VsclabComponents.cmake COPYONLY)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(EXPORT vsclabTargets NAMESPACE vsclab:: DESTINATION ${VSCLAB_INSTALL_CMAKEDIR})
export(EXPORT vsclabTargets NAMESPACE vsclab:: FILE ${PROJECT_BINARY_DIR}/vsclabTargets.cmake)
configure_package_config_file(cmake/vsclabConfig.cmake.in ${PROJECT_BINARY_DIR}/vsclabConfig.cmake
  INSTALL_DESTINATION ${VSCLAB_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vsclabConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vsclabConfig.cmake ${PROJECT_BINARY_DIR}/vsclabConfigVersion.cmake
  DESTINATION ${VSCLAB_INSTALL_CMAKEDIR})

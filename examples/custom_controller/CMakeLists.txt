# An out-of-tree project that adds a controller to vsclab.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<vsclab install prefix or build tree> && cmake --build build
cmake_minimum_required(VERSION 3.20)
project(custom_controller LANGUAGES CXX)
find_package(vsclab 0.1 CONFIG REQUIRED)

# The controller as a run-time plug-in: vsclab --plugin build/libtwisting.so run twisting.toml
add_library(twisting MODULE twisting.cpp)
target_link_libraries(twisting PRIVATE vsclab::core)
# Its lane sample for the ensemble (lanes_avx2.cpp, lanes_avx512.cpp), when the vsclab it is built
# against has the lane path; nothing otherwise.
vsclab_lane_units(twisting ${CMAKE_CURRENT_SOURCE_DIR})

# The controller linked into a program that is the whole vsclab command line (vsclab::cli_main):
#   build/run_twisting run twisting.toml --out out
add_executable(run_twisting main.cpp twisting.cpp)
target_link_libraries(run_twisting PRIVATE vsclab::studies)
vsclab_lane_units(run_twisting ${CMAKE_CURRENT_SOURCE_DIR})

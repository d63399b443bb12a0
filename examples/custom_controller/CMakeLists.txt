# An out-of-tree project that adds a controller to vsclab.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<vsclab install prefix or build tree> && cmake --build build
cmake_minimum_required(VERSION 3.20)
project(custom_controller LANGUAGES CXX)
find_package(vsclab 0.1 CONFIG REQUIRED)

# The controller as a run-time plug-in: vsclab --plugin build/libtwisting.so run twisting.toml
add_library(twisting MODULE twisting.cpp)
target_link_libraries(twisting PRIVATE vsclab::core)
# Its lane sample for the ensemble: the law's header and type. vsclab_lane_components() writes and
# compiles the per-architecture units when the vsclab it is built against has the lane path, and
# does nothing otherwise.
vsclab_lane_components(twisting HEADERS twisting.h CONTROLLERS example::Twisting)

# The controller linked into a program that is the whole vsclab command line (vsclab::cli_main):
#   build/run_twisting run twisting.toml --out out
add_executable(run_twisting main.cpp twisting.cpp)
target_link_libraries(run_twisting PRIVATE vsclab::studies)
vsclab_lane_components(run_twisting HEADERS twisting.h CONTROLLERS example::Twisting)

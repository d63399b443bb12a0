find_package(benchmark REQUIRED)

add_executable(vsclab_bench step_cost.cpp)
target_link_libraries(vsclab_bench PRIVATE vsclab::studies benchmark::benchmark vsclab_warnings)
target_compile_definitions(vsclab_bench PRIVATE VSCLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

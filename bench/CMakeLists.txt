find_package(benchmark REQUIRED)

add_executable(vsclab_bench step_cost.cpp)
vsclab_warnings(vsclab_bench)
target_link_libraries(vsclab_bench PRIVATE vsclab::studies benchmark::benchmark)
target_compile_definitions(vsclab_bench PRIVATE VSCLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

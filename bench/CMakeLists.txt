find_package(benchmark REQUIRED)

# vsclab_bench: Google Benchmark cases registered at run time from the studies (docs/benchmarks.md).
# alloc_counter.cpp replaces the global operator new/delete of this executable only.
add_executable(vsclab_bench
  main.cpp
  step_cost.cpp
  abstraction_cost.cpp
  ensemble_cost.cpp
  pieces.cpp
  loops.cpp
  summary.cpp
  fused_test2.cpp
  alloc_counter.cpp)
vsclab_warnings(vsclab_bench)
vsclab_precompile_headers(vsclab_bench)
target_link_libraries(vsclab_bench PRIVATE vsclab::studies benchmark::benchmark fmt::fmt)
# piece/cos reaches the lanes' cos through core's internal header (libm_sincos_table.h).
target_include_directories(vsclab_bench PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_definitions(vsclab_bench PRIVATE VSCLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

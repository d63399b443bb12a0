# The hand-fused Test 2 loop of bench/ against the framework (bench/fused_test2.h), and the
# allocation-free stepping loop (bench/alloc_counter.h). The sources are compiled in, so these
# tests do not need the benchmarks to be built.
vsclab_test(test_fused
  test_fused.cpp
  ${PROJECT_SOURCE_DIR}/bench/fused_test2.cpp
)
target_include_directories(test_fused PRIVATE ${PROJECT_SOURCE_DIR}/bench)

vsclab_test(test_allocations
  test_allocations.cpp
  ${PROJECT_SOURCE_DIR}/bench/alloc_counter.cpp
)
target_include_directories(test_allocations PRIVATE ${PROJECT_SOURCE_DIR}/bench)

# libFuzzer targets (Clang): the study-file loader and the component factories.
#   CXX=clang++ cmake -S . -B build-fuzz -DVSCLAB_BUILD_FUZZERS=ON -DVSCLAB_SANITIZE=address,undefined
#   build-fuzz/tests/fuzz/fuzz_study tests/fuzz/corpus/study -max_total_time=60
foreach(f fuzz_study fuzz_factories)
  add_executable(${f} ${f}.cpp)
  target_link_libraries(${f} PRIVATE vsclab::studies)
  target_link_options(${f} PRIVATE -fsanitize=fuzzer)
endforeach()

# One CTest test per GoogleTest suite (option VSCLAB_CTEST_PER_SUITE; CI's sanitizer stage).
#
#   vsclab_suite_tests(<target> [PER_TEST])
#       after <target> is built, lists its tests (--gtest_list_tests) and registers one CTest
#       test per suite, `<target>.<Suite>`, running `<target> --gtest_filter=<Suite>.*` and
#       writing the suite's results to <build>/gtest-results/<target>.<Suite>.xml; with
#       PER_TEST, one CTest test per test, `<Suite>.<Test>`, as gtest_discover_tests() would,
#       but a test of a suite whose SetUpTestSuite failed fails, where gtest_discover_tests()
#       calls it skipped (list_gtest_suites.cmake).
#
# gtest_discover_tests() registers one test per process, as a developer wants them (each test
# alone, by name). Under the sanitizers, though, starting a test process costs about 0.1 s,
# and a suite's SetUpTestSuite runs once per process: the five accuracy tests ran the whole
# accuracy study five times. One process per suite runs every test of the suite, once, with
# the suite's setup once; the XML files give the count of tests that ran (.ci/run prints it).
#
# VSCLAB_SLOW_SUITES names the suites that take tens of seconds under the sanitizers; they get a
# high CTest COST, so that `ctest -j2` starts them first and the short suites fill the other core
# around them (in a fresh build CTest has no timing of its own, and starts tests in their order;
# a long suite started last made the stage wait for it alone).
set(VSCLAB_SUITE_LISTER ${CMAKE_CURRENT_LIST_DIR}/list_gtest_suites.cmake)
set(VSCLAB_SLOW_SUITES Analyze analysisPredictions analysisPoincare Tuning Reliability)

function(vsclab_suite_tests target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "PER_TEST" "" "")
  string(REPLACE ";" "," slow "${VSCLAB_SLOW_SUITES}")
  set(tests_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_suites.cmake)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:${target}> -D NAME=${target}
            -D OUT=${tests_file} -D WORKDIR=${CMAKE_CURRENT_BINARY_DIR}
            -D XML_DIR=${PROJECT_BINARY_DIR}/gtest-results "-D SLOW=${slow}"
            -D PER_TEST=${arg_PER_TEST}
            -P ${VSCLAB_SUITE_LISTER}
    BYPRODUCTS ${tests_file}
    VERBATIM)
  # As gtest_discover_tests() does: a target that was not built shows as a failing test.
  set(include_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake)
  file(WRITE ${include_file}
    "if(EXISTS [=[${tests_file}]=])\n  include([=[${tests_file}]=])\nelse()\n"
    "  add_test([=[${target}_NOT_BUILT]=] [=[${target}_NOT_BUILT]=])\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
endfunction()

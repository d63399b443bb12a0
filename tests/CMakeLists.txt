find_package(GTest REQUIRED)
include(GoogleTest)
include(VsclabSuiteTests)
option(VSCLAB_CTEST_PER_SUITE
  "One CTest test per GoogleTest suite instead of one per test (cmake/VsclabSuiteTests.cmake)" OFF)
# CI's sanitizer stage compiles the tests' own code at -O0 (the libraries they exercise stay at
# the build type's level): it is not where the time of a test goes, and -O0 compiles faster.
set(VSCLAB_TEST_COMPILE_OPTIONS "" CACHE STRING "Extra compile options of the test executables")

# vsclab_test(<name> <sources...>): one GoogleTest executable, its tests registered with CTest.
function(vsclab_test name)
  add_executable(${name} ${ARGN})
  vsclab_warnings(${name})
  target_compile_options(${name} PRIVATE ${VSCLAB_TEST_COMPILE_OPTIONS})
  target_link_libraries(${name} PRIVATE vsclab::studies GTest::gtest_main fmt::fmt)
  target_compile_definitions(${name} PRIVATE
    VSCLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VSCLAB_CLI="$<TARGET_FILE:vsclab>")
  if(VSCLAB_CTEST_PER_SUITE)
    vsclab_suite_tests(${name})
  else()
    # One CTest test per test, as gtest_discover_tests() names them; a suite whose set-up failed
    # fails its tests instead of skipping them (cmake/list_gtest_suites.cmake).
    vsclab_suite_tests(${name} PER_TEST)
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(plants)
add_subdirectory(controllers)
add_subdirectory(studies)
add_subdirectory(bench)
add_subdirectory(cmake)
# No function that the lane units share with other code was compiled with their instruction set
# (tests/tools/check_lane_isa.sh): every library whose lane units are compiled per architecture.
if(VSCLAB_HAVE_LANES)
  find_program(VSCLAB_OBJDUMP objdump)
  if(VSCLAB_OBJDUMP)
    foreach(lib vsclab_core vsclab_plants vsclab_controllers)
      add_test(NAME LaneUnits.NoSharedFunctionHasTheirInstructions.${lib}
        COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/check_lane_isa.sh $<TARGET_FILE:${lib}>)
    endforeach()
  endif()
endif()
if(VSCLAB_PYTHON_BUILT)
  add_subdirectory(python)
endif()

# vsclab_lane_components() (cmake/VsclabComponents.cmake) refuses a wrong call with a message that
# says what is wrong: each case configures tests/cmake/lane_components with one wrong call (CMake
# wraps a long message: `.*` spans the line break).
set(cases
  "no_value|HEADERS given without a value"
  "before_keyword|unexpected arguments 'junk' before HEADERS"
  "no_types|give HEADERS and at least one of BLOCKS,.*CONTROLLERS,.*SURFACES or.*SIGNAL_SOURCES"
  "no_file|HEADERS: no file.*missing[.]h")
foreach(c IN LISTS cases)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 name)
  list(GET parts 1 message)
  add_test(NAME LaneComponents.RefusesAWrongCall.${name}
    COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/lane_components
      -B ${CMAKE_CURRENT_BINARY_DIR}/lane_components_${name} -DCASE=${name}
      -DVSCLAB_COMPONENTS=${PROJECT_SOURCE_DIR}/cmake/VsclabComponents.cmake)
  set_tests_properties(LaneComponents.RefusesAWrongCall.${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "vsclab_lane_components\\(t\\): ${message}")
endforeach()

# Unit tests of vsclab_core (and of the built-in catalog as a whole).
vsclab_test(test_core
  test_params.cpp
  test_registry.cpp
  test_filters.cpp
  test_actuators.cpp
  test_sensor.cpp
  test_saturation.cpp
  test_linearize.cpp
  test_csv_writer.cpp
  test_spectrum.cpp
  test_fused_block.cpp
  test_jacobians.cpp
  test_start_up.cpp
)
vsclab_precompile_headers(test_core GTEST)
# test_start_up.cpp: a shared vsclab_studies loads pagmo2 with itself.
target_compile_definitions(test_core PRIVATE VSCLAB_SHARED_LIBS=$<BOOL:${BUILD_SHARED_LIBS}>)
vsclab_test(test_simulator
  test_simulator.cpp
  test_simulator_config.cpp
  test_simulator_metrics.cpp
)
vsclab_test(test_loop
  test_loop.cpp
)
vsclab_test(test_lanes
  test_lanes.cpp
  test_lane_cos.cpp
  test_lane_spectrum.cpp
  test_lane_schedule.cpp
  test_lane_sensor.cpp
  test_lane_implicit_laws.cpp
  test_lane_transfer_function.cpp
  test_lane_surfaces.cpp
  test_lane_sources.cpp
)
# The lanes' cos is tested through core's internal header (libm_sincos_table.h); with
# VSCLAB_LANE_COS=std it must not be used.
target_include_directories(test_lanes PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
add_test(NAME LaneCos.StdAsksForStdCosPerLane
  COMMAND test_lanes --gtest_filter=LaneCos.GivesTheBitsOfStd*OnEveryPathOn*)
set_tests_properties(LaneCos.StdAsksForStdCosPerLane PROPERTIES ENVIRONMENT VSCLAB_LANE_COS=std)
# Two test blocks' lane units (decay_blocks.h), written by the function a component uses.
vsclab_lane_components(test_lanes HEADERS decay_blocks.h
  BLOCKS vsclab::test::NamedDecay vsclab::test::OwnDecay)
vsclab_test(test_conformance
  test_conformance.cpp
  test_conformance_coefficients.cpp
  test_conformance_params.cpp
  test_param_rules.cpp
)
vsclab_test(test_sources
  test_sources.cpp
  test_sources_table_noise.cpp
)
# The chattering analysis (core/analysis): one executable; the twisting example's describing
# function is tested from the example's own source.
vsclab_test(test_analysis
  test_analysis_linear_part.cpp
  test_analysis_describing.cpp
  test_analysis_balance.cpp
  test_analysis_predictions.cpp
  test_analysis_poincare.cpp
  test_analysis_shooting.cpp
  ${PROJECT_SOURCE_DIR}/examples/custom_controller/twisting.cpp
)
vsclab_precompile_headers(test_analysis GTEST EIGEN)
vsclab_lane_components(test_analysis HEADERS ${PROJECT_SOURCE_DIR}/examples/custom_controller/twisting.h
  CONTROLLERS example::Twisting)
# The first-return map's finite differences integrate the loop with the test's own RK4 on Eigen
# vectors: that is where its time goes, so where the tests' code is built at -O0 (CI's
# sanitizer build) this file is built at -O1, without the precompiled header (compiled at the
# other level). At -O0 under ASan + UBSan its suite took 73 s in CI (92537da).
if(VSCLAB_TEST_COMPILE_OPTIONS)
  set_source_files_properties(test_analysis_poincare.cpp test_analysis_shooting.cpp PROPERTIES
    COMPILE_OPTIONS -O1 SKIP_PRECOMPILE_HEADERS ON)
endif()

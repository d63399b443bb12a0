add_library(vsclab_core
  src/error.cpp
  src/params.cpp
  src/block.cpp
  src/plant.cpp
  src/lanes.cpp
  src/libm_sincos_table.cpp
  src/source.cpp
  src/surface.cpp
  src/controller.cpp
  src/gain_schedule.cpp
  src/signal_sink.cpp
  src/registry.cpp
  src/saturation.cpp
  src/sensor.cpp
  src/metrics.cpp
  src/metrics_accumulator.cpp
  src/csv_writer.cpp
  src/run_settings.cpp
  src/closed_loop.cpp
  src/loop_checks.cpp
  src/chain.cpp
  src/recorder.cpp
  src/fixed_steppers.cpp
  src/simulator.cpp
  src/lane_case.cpp
  src/ensemble.cpp
  src/linearize.cpp
  src/describing_function.cpp
  src/analysis/linalg.cpp
  src/analysis/linear_part.cpp
  src/analysis/frequency_band.cpp
  src/analysis/frequency_data.cpp
  src/analysis/harmonic_balance.cpp
  src/analysis/lprs.cpp
  src/analysis/relay_stability.cpp
  src/analysis/relay_long_run.cpp
  src/analysis/asymmetric_relay.cpp
  src/analysis/sampled_orbit.cpp
  src/analysis/sampled_shooting.cpp
  src/analysis/numerical_describing_function.cpp
  src/analysis/predictions.cpp
  src/analysis/screening.cpp
  src/analysis/steady_oscillation.cpp
  src/spectrum.cpp
  src/plugin.cpp
)
add_library(vsclab::core ALIAS vsclab_core)
vsclab_warnings(vsclab_core)
# DEFINE_SYMBOL "" (here and in the other libraries): no vsclab_core_EXPORTS macro in a shared
# build (nothing reads it), so static and shared builds compile the same objects and CI's shared
# stage reuses the static build's (.ci/run).
set_target_properties(vsclab_core PROPERTIES EXPORT_NAME core OUTPUT_NAME vsclab_core DEFINE_SYMBOL "")
# The version header, generated from project(vsclab VERSION ...): the one place it is written.
set(VSCLAB_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
configure_file(version.h.in ${VSCLAB_GENERATED_INCLUDE}/vsclab/core/version.h @ONLY)
install(FILES ${VSCLAB_GENERATED_INCLUDE}/vsclab/core/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vsclab/core)
target_include_directories(vsclab_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${VSCLAB_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(vsclab_core PUBLIC cxx_std_20)  # public headers use std::span
target_link_libraries(vsclab_core PUBLIC Eigen3::Eigen PRIVATE Boost::headers fmt::fmt ${CMAKE_DL_LIBS})
target_compile_definitions(vsclab_core PUBLIC VSCLAB_HAVE_LANES=$<BOOL:${VSCLAB_HAVE_LANES}>)
# The ensemble engine for each instruction set (src/lanes_avx2.cpp, src/lanes_avx512.cpp), and the
# blocks and surfaces with a lane path (calc_t, sigma_t): their header and type.
vsclab_lane_units(vsclab_core src)
# The lanes' cos (src/lane_cos.h): fused multiply-adds written out, as libm's cos has them.
if(VSCLAB_HAVE_LANES)
  _vsclab_lane_unit(vsclab_core src/lane_cos_avx2.cpp avx2_fma)
  _vsclab_lane_unit(vsclab_core src/lane_cos_avx512.cpp avx512)
endif()
vsclab_lane_components(vsclab_core
  HEADERS include/vsclab/core/filters/integrator.h include/vsclab/core/filters/first_order_lag.h
          include/vsclab/core/filters/transfer_function.h
          include/vsclab/core/actuators/ideal_gain.h include/vsclab/core/actuators/second_order.h
          include/vsclab/core/surfaces/error_surface.h include/vsclab/core/surfaces/linear_surface.h
          include/vsclab/core/sources/constant_source.h include/vsclab/core/sources/step_source.h
          include/vsclab/core/sources/ramp_source.h include/vsclab/core/sources/sine_source.h
          include/vsclab/core/sources/square_source.h include/vsclab/core/sources/chirp_source.h
  BLOCKS vsclab::Integrator vsclab::FirstOrderLag vsclab::TransferFunction vsclab::IdealGain
         vsclab::SecondOrderActuator
  SURFACES vsclab::ErrorSurface vsclab::LinearSurface
  SIGNAL_SOURCES vsclab::ConstantSource vsclab::StepSource vsclab::RampSource vsclab::SineSource
                 vsclab::SquareSource vsclab::ChirpSource)
vsclab_precompile_headers(vsclab_core EIGEN)

# Generic blocks: one file and one line each.
vsclab_component(vsclab_core integrator src/integrator.cpp)
vsclab_component(vsclab_core first_order_lag src/first_order_lag.cpp)
vsclab_component(vsclab_core transfer_function src/transfer_function.cpp)
vsclab_component(vsclab_core ideal_gain src/ideal_gain.cpp)
vsclab_component(vsclab_core second_order src/second_order.cpp)
vsclab_component(vsclab_core error_surface src/error_surface.cpp)
vsclab_component(vsclab_core linear_surface src/linear_surface.cpp)
vsclab_component(vsclab_core constant_source src/constant_source.cpp)
vsclab_component(vsclab_core step_source src/step_source.cpp)
vsclab_component(vsclab_core ramp_source src/ramp_source.cpp)
vsclab_component(vsclab_core sine_source src/sine_source.cpp)
vsclab_component(vsclab_core chirp_source src/chirp_source.cpp)
vsclab_component(vsclab_core square_source src/square_source.cpp)
vsclab_component(vsclab_core table_source src/table_source.cpp)
vsclab_component(vsclab_core noise_source src/noise_source.cpp)
vsclab_component(vsclab_core sum_source src/sum_source.cpp)
vsclab_generate_registration(vsclab_core register_core)

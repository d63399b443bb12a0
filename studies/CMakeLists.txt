find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# pagmo2 (Debian libpagmo-dev): the optimizers of `vsclab tune`, linked privately and kept out of
# the public headers (optimizer_pagmo.cpp only), so vsclab::studies's users do not need it.
find_package(Pagmo REQUIRED)

add_library(vsclab_studies
  src/builtin.cpp
  src/case_layer.cpp
  src/dotted_key.cpp
  src/figure_config.cpp
  src/key_location.cpp
  src/layer.cpp
  src/loop_builder.cpp
  src/metric_set.cpp
  src/report_config.cpp
  src/run_key.cpp
  src/run_resolver.cpp
  src/source_resolver.cpp
  src/component_table.cpp
  src/study.cpp
  src/study_file.cpp
  src/sweep_cases.cpp
  src/sweep_config.cpp
  src/toml_reader.cpp
  src/outcome.cpp
  src/output_files.cpp
  src/runner.cpp
  src/run_plan.cpp
  src/resume.cpp
  src/process_share.cpp
  src/run_execution.cpp
  src/summary_json.cpp
  src/study_outputs.cpp
  src/figures.cpp
  src/gnuplot.cpp
  src/signal_figures.cpp
  src/report.cpp
  src/report_sweeps.cpp
  src/report_text.cpp
  src/case_record.cpp
  src/journal.cpp
  src/progress.cpp
  src/sweep_random.cpp
  src/sweep_table.cpp
  src/cli.cpp
  src/catalog_listing.cpp
  src/run_command.cpp
  src/tune_config.cpp
  src/tune_objective.cpp
  src/tuning_study.cpp
  src/tuning_problem.cpp
  src/tuning_batch.cpp
  src/tuning_run.cpp
  src/optimizer.cpp
  src/optimizer_pagmo.cpp
  src/tuned_study.cpp
  src/tuning_outputs.cpp
  src/tuning_figures.cpp
  src/tuning_report.cpp
  src/tuning.cpp
  src/tune_command.cpp
  src/analysis_config.cpp
  src/run_analysis.cpp
  src/analysis_outputs.cpp
  src/analysis_figures.cpp
  src/analyze_command.cpp)
add_library(vsclab::studies ALIAS vsclab_studies)
vsclab_warnings(vsclab_studies)
set_target_properties(vsclab_studies PROPERTIES EXPORT_NAME studies)
target_include_directories(vsclab_studies PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vsclab_studies
  PUBLIC vsclab::core vsclab::plants vsclab::controllers
  PRIVATE Boost::headers CLI11::CLI11 Pagmo::pagmo tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt)

add_executable(vsclab app/main.cpp)
vsclab_warnings(vsclab)
target_link_libraries(vsclab PRIVATE vsclab::studies)

# MPI: `mpirun -np N vsclab sweep study.toml` spreads a study's runs over N processes. On by
# default when an MPI implementation is found (Debian: libopenmpi-dev); the library does not
# depend on it, only the program.
find_package(MPI COMPONENTS CXX QUIET)
option(VSCLAB_WITH_MPI "build the vsclab program with MPI (mpirun -np N vsclab sweep ...)" ${MPI_CXX_FOUND})
if(VSCLAB_WITH_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "VSCLAB_WITH_MPI is ON but no MPI for C++ was found (Debian: apt-get install libopenmpi-dev openmpi-bin)")
  endif()
  target_sources(vsclab PRIVATE app/mpi_transport.cpp)
  target_compile_definitions(vsclab PRIVATE VSCLAB_WITH_MPI=1)
  target_link_libraries(vsclab PRIVATE MPI::MPI_CXX)
  message(STATUS "vsclab: MPI support on (MPI ${MPI_CXX_VERSION})")
else()
  message(STATUS "vsclab: MPI support off")
endif()
install(TARGETS vsclab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

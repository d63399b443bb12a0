find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# pagmo2 (Debian libpagmo-dev): the optimizers of `vsclab tune`, linked privately and kept out of
# the public headers (optimizer_pagmo.cpp only), so vsclab::studies's users do not need it.
find_package(Pagmo REQUIRED)

# The sources in two tiers: what every user of the library needs (study files, sweeps,
# execution, outputs, certificates, the analysis, and the tune's and falsification's
# configurations, which the loader checks), and the commands (the tune's and the falsification's
# runs, the optimizers, the command line). The unity build (VSCLAB_UNITY_BUILD) batches each tier
# apart, eight files a batch: a batch is one object of the static library, and a program takes
# the objects it uses. In CMake's default batches the built-in catalog's batch held the
# loader, which reads [[specification]]s, and the specifications' batch held the falsification's
# run, so every program that uses the catalog, every test executable among them, took the
# optimizers and, with them, loaded pagmo2 (with TBB and Boost.Serialization), whose
# static initialisation costs about 50 ms at the start of a process. Now only a program that
# tunes or falsifies loads it (docs/development.md, "The unity build"; checked by the test
# StartUp.AProgramThatDoesNotTuneDoesNotLoadPagmo). A file that leads to make_optimizer belongs
# to the commands.
set(vsclab_studies_library
  # study files resolved into runs: the TOML layers, [defaults], extends, --set, the schemas
  src/study/builtin.cpp
  src/study/case_layer.cpp
  src/study/schedule_config.cpp
  src/study/dotted_key.cpp
  src/study/figure_config.cpp
  src/study/key_location.cpp
  src/study/layer.cpp
  src/study/loop_builder.cpp
  src/study/metric_set.cpp
  src/study/report_config.cpp
  src/study/run_key.cpp
  src/study/run_resolver.cpp
  src/study/source_resolver.cpp
  src/study/component_table.cpp
  src/study/study.cpp
  src/study/study_file.cpp
  src/study/toml_reader.cpp
  src/study/toml_text_edit.cpp
  # sweeps: [[sweep]] tables, their grid and random cases, their tables and statistics
  src/sweeps/sweep_cases.cpp
  src/sweeps/sweep_config.cpp
  src/sweeps/sweep_random.cpp
  src/sweeps/sweep_table.cpp
  # execution: the plan, the thread pool or transport, each case's record, journal and resume
  src/execution/outcome.cpp
  src/execution/runner.cpp
  src/execution/run_plan.cpp
  src/execution/resume.cpp
  src/execution/process_share.cpp
  src/execution/run_execution.cpp
  src/execution/case_record.cpp
  src/execution/journal.cpp
  src/execution/progress.cpp
  # outputs: summary.json, report.md, the figures (gnuplot)
  src/outputs/output_files.cpp
  src/outputs/summary_json.cpp
  src/outputs/study_outputs.cpp
  src/outputs/figures.cpp
  src/outputs/gnuplot.cpp
  src/outputs/signal_figures.cpp
  src/outputs/sweep_grid_figure.cpp
  src/outputs/report.cpp
  src/outputs/report_sweeps.cpp
  src/outputs/report_text.cpp
  # `vsclab tune` and `vsclab falsify`: their tables as the loader checks them
  src/tune/tune_config.cpp
  src/tune/tune_objective.cpp
  src/tune/tuning_study.cpp
  src/falsify/falsify_config.cpp
  # certified design: scenario-approach certificates, [[specification]]s and their tallies
  src/certify/certificate.cpp
  src/certify/specification.cpp
  src/certify/specification_config.cpp
  src/certify/certificate_report.cpp
  # `vsclab analyze`: the chattering analysis of a study's runs, its files and figures
  src/analyze/analysis_config.cpp
  src/analyze/run_analysis.cpp
  src/analyze/analysis_outputs.cpp
  src/analyze/prediction_rows.cpp
  src/analyze/report_predictions.cpp
  src/analyze/analysis_figures.cpp
  src/analyze/analyze_command.cpp)
set(vsclab_studies_commands
  # `vsclab tune`: the design cases, the search, the optimizers (pagmo2), its files
  src/tune/tuning_problem.cpp
  src/tune/adversarial.cpp
  src/tune/tuning_batch.cpp
  src/tune/tuning_run.cpp
  src/tune/optimizer.cpp
  src/tune/optimizer_pagmo.cpp
  src/tune/tuned_study.cpp
  src/tune/tuning_outputs.cpp
  src/tune/tuning_figures.cpp
  src/tune/tuning_report.cpp
  src/tune/tuning.cpp
  src/tune/tune_command.cpp
  # `vsclab falsify`: worst-case search over a sweep's box (pagmo2 through the tune's optimizer)
  src/falsify/falsify_problem.cpp
  src/falsify/falsify_run.cpp
  src/falsify/falsify_outputs.cpp
  src/falsify/falsify.cpp
  src/falsify/falsify_command.cpp
  # the command line: its options, `list`/`describe`, `run`
  src/cli/cli.cpp
  src/cli/catalog_listing.cpp
  src/cli/run_command.cpp
  src/cli/search_command.cpp
  src/cli/stop_signals.cpp)
add_library(vsclab_studies ${vsclab_studies_library} ${vsclab_studies_commands})
add_library(vsclab::studies ALIAS vsclab_studies)
if(CMAKE_UNITY_BUILD)
  set_target_properties(vsclab_studies PROPERTIES UNITY_BUILD_MODE GROUP)
  foreach(tier IN ITEMS library commands)
    set(i 0)
    foreach(src IN LISTS vsclab_studies_${tier})
      math(EXPR batch "${i} / 8")
      set_source_files_properties(${src} PROPERTIES UNITY_GROUP "${tier}_${batch}")
      math(EXPR i "${i} + 1")
    endforeach()
  endforeach()
endif()
vsclab_precompile_headers(vsclab_studies TOML)
vsclab_warnings(vsclab_studies)
set_target_properties(vsclab_studies PROPERTIES EXPORT_NAME studies DEFINE_SYMBOL "")
target_include_directories(vsclab_studies
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  # The private headers, named by their layer: "sweeps/sweep_config.h".
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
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

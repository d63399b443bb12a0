find_package(nlohmann_json REQUIRED)

# Plug-ins used by test_plugins.cpp: one valid, and one of each kind of bad library.
foreach(p good_plugin clash_plugin old_version_plugin no_entry_library)
  add_library(${p} MODULE plugins/${p}.cpp)
  target_link_libraries(${p} PRIVATE vsclab::controllers)
endforeach()

# The example's linked program (examples/custom_controller: cli_main with the twisting
# controller), built from its own sources: test_linked_cli.cpp runs it like a user would.
set(example_dir ${PROJECT_SOURCE_DIR}/examples/custom_controller)
add_executable(linked_twisting ${example_dir}/main.cpp ${example_dir}/twisting.cpp)
vsclab_warnings(linked_twisting)
target_link_libraries(linked_twisting PRIVATE vsclab::studies)
vsclab_lane_components(linked_twisting HEADERS ${example_dir}/twisting.h CONTROLLERS example::Twisting)
# The example's law as a plug-in with its lane sample (test_plugins.cpp: lanes and scalar give
# the same bits).
add_library(twisting_plugin MODULE ${example_dir}/twisting.cpp)
target_link_libraries(twisting_plugin PRIVATE vsclab::core)
vsclab_lane_components(twisting_plugin HEADERS ${example_dir}/twisting.h CONTROLLERS example::Twisting)

vsclab_test(test_studies test_cli.cpp test_paper.cpp test_compare.cpp test_plugins.cpp test_reliability.cpp test_schedules.cpp test_accuracy.cpp
  test_sweeps.cpp test_sweep_runs.cpp test_study_loader.cpp test_linked_cli.cpp test_general_loop.cpp
  test_general_loop_studies.cpp test_textbook.cpp
  test_signal_figures.cpp test_tuning.cpp test_ensemble.cpp ensemble_check.cpp
  test_ensemble_laws.cpp driven_plant.cpp test_certificate.cpp
  test_specification.cpp test_falsify.cpp test_report_features.cpp test_sweep_grid_figure.cpp)
target_link_libraries(test_studies PRIVATE nlohmann_json::nlohmann_json)
vsclab_precompile_headers(test_studies GTEST)
# A test plant whose aux signal reads its input (driven_plant.h), with its lane units.
vsclab_lane_components(test_studies HEADERS driven_plant.h BLOCKS vsclab::test::DrivenPlant)
# The ensemble's bit tests once more with the lanes' cos as std::cos lane by lane
# (VSCLAB_LANE_COS=std): the fallback gives every case its scalar bits too.
add_test(NAME LaneCos.EnsembleGivesScalarBitsWithStdCosPerLane
  COMMAND test_studies --gtest_filter=Ensemble.*)
set_tests_properties(LaneCos.EnsembleGivesScalarBitsWithStdCosPerLane
  PROPERTIES ENVIRONMENT VSCLAB_LANE_COS=std)
# The conformance suite on the catalog with the example's law loaded as a plug-in
# (conformance_test_support.h reads VSCLAB_PLUGINS): its entry, its law and its coefficients.
add_test(NAME Conformance.WithTheTwistingPlugin COMMAND test_conformance)
set_tests_properties(Conformance.WithTheTwistingPlugin
  PROPERTIES ENVIRONMENT VSCLAB_PLUGINS=$<TARGET_FILE:twisting_plugin>)
# The scratch folders of passing tests are removed (cli_support.h, ScratchFolders).
add_test(NAME Tests.ScratchFoldersOfPassingTestsAreRemoved
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scratch_cleanup.sh $<TARGET_FILE:test_studies>
          FalsifySection.BadOnesAreRefusedWithExit2AtTheirLocation ${CMAKE_CURRENT_BINARY_DIR}/scratch_cleanup)
# `vsclab analyze` (issue #16): its own executable.
vsclab_test(test_analyze test_analyze.cpp test_analyze_orbits.cpp)
target_link_libraries(test_analyze PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_analyze vsclab)
add_dependencies(test_studies vsclab linked_twisting twisting_plugin good_plugin clash_plugin old_version_plugin no_entry_library)
target_compile_definitions(test_studies PRIVATE
  LINKED_CLI="$<TARGET_FILE:linked_twisting>"
  GOOD_PLUGIN="$<TARGET_FILE:good_plugin>"
  TWISTING_PLUGIN="$<TARGET_FILE:twisting_plugin>"
  CLASH_PLUGIN="$<TARGET_FILE:clash_plugin>"
  OLD_VERSION_PLUGIN="$<TARGET_FILE:old_version_plugin>"
  NO_ENTRY_LIBRARY="$<TARGET_FILE:no_entry_library>")

# The same sweep under `mpirun -np 2` and with two threads: byte-identical files.
if(VSCLAB_WITH_MPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME Mpi.TwoRanksGiveTheFilesOfTheThreadedRun
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep.sh $<TARGET_FILE:vsclab> ${MPIEXEC_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_small.toml ${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep)
  set_tests_properties(Mpi.TwoRanksGiveTheFilesOfTheThreadedRun PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
  # The same for `vsclab tune` (an adversarial tune: rounds of tuning and falsification) and
  # `vsclab falsify` (search_command.h), on small budgets.
  add_test(NAME Mpi.TwoRanksGiveTheTuningFilesOfTheThreadedRun
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_search.sh tune $<TARGET_FILE:vsclab> ${MPIEXEC_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/tune_adversarial.toml ${CMAKE_CURRENT_BINARY_DIR}/mpi_tune)
  add_test(NAME Mpi.TwoRanksGiveTheFalsificationFilesOfTheThreadedRun
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_search.sh falsify $<TARGET_FILE:vsclab> ${MPIEXEC_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/falsify_msd.toml ${CMAKE_CURRENT_BINARY_DIR}/mpi_falsify)
  set_tests_properties(Mpi.TwoRanksGiveTheTuningFilesOfTheThreadedRun
                       Mpi.TwoRanksGiveTheFalsificationFilesOfTheThreadedRun
                       PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endif()

# The result-folder comparison tool (tests/tools/compare_results.py) on small folders.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME Tools.CompareResultsByName
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/test_compare_results.py)
  # The docs check (tests/tools/check_docs.py): README.md and docs/*.md against the tree and the
  # CLI's --help; and its self-test, which injects faults into a copy of the pages.
  add_test(NAME Tools.DocsCheck
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/check_docs.py
                   --vsclab $<TARGET_FILE:vsclab> --root ${PROJECT_SOURCE_DIR})
  add_test(NAME Tools.DocsCheckFindsInjectedFaults
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/test_check_docs.py
                   --vsclab $<TARGET_FILE:vsclab> --root ${PROJECT_SOURCE_DIR})
  # The size limits (tests/tools/check_sizes.py): no source file over 500 lines, no function over
  # 80; and its self-test. C++ functions are found by Universal Ctags (.ci/install-deps).
  find_program(VSCLAB_UNIVERSAL_CTAGS NAMES ctags-universal ctags)
  if(VSCLAB_UNIVERSAL_CTAGS)
    add_test(NAME Tools.SizeLimits
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/check_sizes.py
                     --root ${PROJECT_SOURCE_DIR})
    add_test(NAME Tools.SizeLimitsFindsInjectedFaults
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/test_check_sizes.py
                     --root ${PROJECT_SOURCE_DIR})
  else()
    message(STATUS "vsclab: no ctags found (Debian's universal-ctags): Tools.SizeLimits not added")
  endif()
endif()

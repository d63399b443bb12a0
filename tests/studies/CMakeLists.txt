find_package(nlohmann_json REQUIRED)

# Plug-ins used by test_plugins.cpp: one valid, and one of each kind of bad library.
foreach(p good_plugin clash_plugin old_version_plugin no_entry_library)
  add_library(${p} MODULE plugins/${p}.cpp)
  target_link_libraries(${p} PRIVATE vsclab::controllers)
endforeach()

vsclab_test(test_studies test_cli.cpp test_paper.cpp test_compare.cpp test_plugins.cpp test_reliability.cpp test_accuracy.cpp)
target_link_libraries(test_studies PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_studies vsclab good_plugin clash_plugin old_version_plugin no_entry_library)
target_compile_definitions(test_studies PRIVATE
  GOOD_PLUGIN="$<TARGET_FILE:good_plugin>"
  CLASH_PLUGIN="$<TARGET_FILE:clash_plugin>"
  OLD_VERSION_PLUGIN="$<TARGET_FILE:old_version_plugin>"
  NO_ENTRY_LIBRARY="$<TARGET_FILE:no_entry_library>")

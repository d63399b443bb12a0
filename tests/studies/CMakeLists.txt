find_package(nlohmann_json REQUIRED)
vsclab_test(test_studies test_cli.cpp test_paper.cpp test_compare.cpp)
target_link_libraries(test_studies PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_studies vsclab)

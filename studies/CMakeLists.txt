find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

add_library(vsclab_studies
  src/builtin.cpp
  src/study.cpp
  src/runner.cpp
  src/figures.cpp
  src/report.cpp)
add_library(vsclab::studies ALIAS vsclab_studies)
vsclab_warnings(vsclab_studies)
set_target_properties(vsclab_studies PROPERTIES EXPORT_NAME studies)
target_include_directories(vsclab_studies PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vsclab_studies
  PUBLIC vsclab::core vsclab::plants vsclab::controllers
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt)

add_executable(vsclab app/main.cpp)
vsclab_warnings(vsclab)
target_link_libraries(vsclab PRIVATE vsclab::studies CLI11::CLI11 fmt::fmt)
install(TARGETS vsclab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

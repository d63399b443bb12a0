add_library(vsclab_plants)
add_library(vsclab::plants ALIAS vsclab_plants)
vsclab_warnings(vsclab_plants)
set_target_properties(vsclab_plants PROPERTIES EXPORT_NAME plants DEFINE_SYMBOL "")
target_include_directories(vsclab_plants PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vsclab_plants PUBLIC vsclab::core PRIVATE fmt::fmt)

vsclab_component(vsclab_plants mass_spring_damper src/mass_spring_damper.cpp)
vsclab_component(vsclab_plants pantograph src/pantograph.cpp)
vsclab_component(vsclab_plants double_integrator src/double_integrator.cpp)
vsclab_generate_registration(vsclab_plants register_plants)

# The plants with a lane path (calc_t): where it is defined and their type, for the ensemble.
vsclab_lane_components(vsclab_plants
  HEADERS src/pantograph_calc.h include/vsclab/plants/mass_spring_damper.h
          include/vsclab/plants/double_integrator.h
  BLOCKS vsclab::Pantograph vsclab::MassSpringDamper vsclab::DoubleIntegrator)
vsclab_precompile_headers(vsclab_plants EIGEN)

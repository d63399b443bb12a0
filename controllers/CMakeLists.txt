add_library(vsclab_controllers)
add_library(vsclab::controllers ALIAS vsclab_controllers)
vsclab_warnings(vsclab_controllers)
set_target_properties(vsclab_controllers PROPERTIES EXPORT_NAME controllers DEFINE_SYMBOL "")
target_include_directories(vsclab_controllers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vsclab_controllers PUBLIC vsclab::core PRIVATE fmt::fmt)
vsclab_precompile_headers(vsclab_controllers)
# The laws with a lane sample (sample_t): their header and type, for the ensemble's lanes.
vsclab_lane_components(vsclab_controllers
  HEADERS include/vsclab/controllers/suboptimal_2vsc.h include/vsclab/controllers/first_order_smc.h
          include/vsclab/controllers/super_twisting.h include/vsclab/controllers/pi.h
          include/vsclab/controllers/passive.h include/vsclab/controllers/hgo_vsc.h
          include/vsclab/controllers/implicit_first_order_smc.h
          include/vsclab/controllers/implicit_super_twisting.h
  CONTROLLERS vsclab::Suboptimal2Vsc vsclab::FirstOrderSmc vsclab::SuperTwisting vsclab::Pi
              vsclab::Passive vsclab::HgoVsc vsclab::ImplicitFirstOrderSmc
              vsclab::ImplicitSuperTwisting)

# One line per controller: the file defines vsclab::builtin::register_<name>(Catalog&).
vsclab_component(vsclab_controllers vsc2 src/suboptimal_2vsc.cpp)
vsclab_component(vsclab_controllers pi src/pi.cpp)
vsclab_component(vsclab_controllers passive src/passive.cpp)
vsclab_component(vsclab_controllers smc1 src/first_order_smc.cpp)
vsclab_component(vsclab_controllers super_twisting src/super_twisting.cpp)
vsclab_component(vsclab_controllers hgo_vsc src/hgo_vsc.cpp)
vsclab_component(vsclab_controllers smc1_implicit src/implicit_first_order_smc.cpp)
vsclab_component(vsclab_controllers super_twisting_implicit src/implicit_super_twisting.cpp)
vsclab_generate_registration(vsclab_controllers register_controllers)

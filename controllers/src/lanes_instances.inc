// The lane path of vsclab_controllers's laws for one instruction set, VSCLAB_LANE_ARCH: included
// by lanes_avx2.cpp and lanes_avx512.cpp, each compiled with its instruction set
// (controllers/CMakeLists.txt). A law of this library with a lane path (kLanes) is one line here.
#include "vsclab/core/lane_batch.h"
// (lane_batch.h first: the laws' sample_t templates see its lane::Ops specialisations)
#include "vsclab/controllers/first_order_smc.h"
#include "vsclab/controllers/suboptimal_2vsc.h"
#include "vsclab/controllers/super_twisting.h"

namespace vsclab {

#define VSCLAB_LANE_CONTROLLER(C)                                                            \
  template std::unique_ptr<const LaneController> make_lane_controller<C, VSCLAB_LANE_ARCH>( \
      std::span<const C* const>);

VSCLAB_LANE_CONTROLLER(Suboptimal2Vsc)
VSCLAB_LANE_CONTROLLER(FirstOrderSmc)
VSCLAB_LANE_CONTROLLER(SuperTwisting)

#undef VSCLAB_LANE_CONTROLLER

}  // namespace vsclab

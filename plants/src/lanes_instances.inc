// The lane path of vsclab_plants's plants for one instruction set, VSCLAB_LANE_ARCH: included by
// lanes_avx2.cpp and lanes_avx512.cpp, each compiled with its instruction set
// (plants/CMakeLists.txt). A plant of this library with a lane path (kLanes) is one line here.
#include "vsclab/core/lane_batch.h"
// (lane_batch.h first: the plants' calc_t templates see its lane::Ops specialisations)
#include "pantograph_calc.h"
#include "vsclab/plants/double_integrator.h"
#include "vsclab/plants/mass_spring_damper.h"

namespace vsclab {

#define VSCLAB_LANE_BLOCK(B)                                                       \
  template std::unique_ptr<const LaneBlock> make_lane_block<B, VSCLAB_LANE_ARCH>( \
      std::span<const B* const>);

VSCLAB_LANE_BLOCK(Pantograph)
VSCLAB_LANE_BLOCK(MassSpringDamper)
VSCLAB_LANE_BLOCK(DoubleIntegrator)

#undef VSCLAB_LANE_BLOCK

}  // namespace vsclab

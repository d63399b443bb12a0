// The lane path of vsclab_core's blocks (and the ensemble engine) for one instruction set,
// VSCLAB_LANE_ARCH: included by lanes_avx2.cpp and lanes_avx512.cpp, each compiled with its
// instruction set (core/CMakeLists.txt). A block of this library with a lane path (kLanes) is
// one line here.
#include "vsclab/core/lane_batch.h"
// (lane_batch.h first: the blocks' calc_t templates see its lane::Ops specialisations)
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/actuators/second_order.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/filters/integrator.h"
#include "ensemble_engine.h"

namespace vsclab {

#define VSCLAB_LANE_BLOCK(B)                                                       \
  template std::unique_ptr<const LaneBlock> make_lane_block<B, VSCLAB_LANE_ARCH>( \
      std::span<const B* const>);

VSCLAB_LANE_BLOCK(Integrator)
VSCLAB_LANE_BLOCK(FirstOrderLag)
VSCLAB_LANE_BLOCK(IdealGain)
VSCLAB_LANE_BLOCK(SecondOrderActuator)

#undef VSCLAB_LANE_BLOCK

namespace detail {
template std::unique_ptr<const Ensemble> make_lane_ensemble<VSCLAB_LANE_ARCH>(EnsembleSetup);
}

}  // namespace vsclab

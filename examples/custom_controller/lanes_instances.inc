// The twisting law's lane sample for one instruction set, VSCLAB_LANE_ARCH: included by
// lanes_avx2.cpp and lanes_avx512.cpp, which vsclab_lane_units() compiles with that instruction
// set, no FMA contraction and xsimd's headers (CMakeLists.txt).
#include "vsclab/core/lane_batch.h"
// (lane_batch.h first: the law's sample_t template sees its lane::Ops specialisations)
#include "twisting.h"

template std::unique_ptr<const vsclab::LaneController>
vsclab::make_lane_controller<example::Twisting, VSCLAB_LANE_ARCH>(
    std::span<const example::Twisting* const>);

// The twisting law's lane sample for AVX2 (4 lanes), compiled with -mavx2.
#define VSCLAB_LANE_ARCH vsclab::LaneArch::Avx2
#include "lanes_instances.inc"

// The twisting law's lane sample for AVX-512 (8 lanes), compiled with -mavx512f.
#define VSCLAB_LANE_ARCH vsclab::LaneArch::Avx512
#include "lanes_instances.inc"

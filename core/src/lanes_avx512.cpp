// vsclab_core's ensemble engine for AVX-512F (8 lanes): lanes_instances.inc, compiled
// with -mavx512f.
#define VSCLAB_LANE_ARCH LaneArch::Avx512
#include "lanes_instances.inc"

// vsclab_core's ensemble engine for AVX2 (4 lanes): lanes_instances.inc, compiled with -mavx2.
#define VSCLAB_LANE_ARCH LaneArch::Avx2
#include "lanes_instances.inc"

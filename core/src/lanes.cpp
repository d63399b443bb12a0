#include "vsclab/core/lanes.h"

#include <cstdlib>
#include <string_view>

namespace vsclab {

int lane_width(LaneArch arch) {
  switch (arch) {
    case LaneArch::Avx2:
      return 4;
    case LaneArch::Avx512:
      return 8;
    case LaneArch::Scalar:
      break;
  }
  return 1;
}

const char* to_string(LaneArch arch) {
  switch (arch) {
    case LaneArch::Avx2:
      return "avx2";
    case LaneArch::Avx512:
      return "avx512";
    case LaneArch::Scalar:
      break;
  }
  return "scalar";
}

LaneArch best_lane_arch() {
  LaneArch best = LaneArch::Scalar;
#if defined(__x86_64__) && VSCLAB_HAVE_LANES  // 0 or 1 (core/CMakeLists.txt), never undefined
  __builtin_cpu_init();
  // AVX2 with FMA: the lanes' cos uses fused multiply-adds (lane_cos.h).
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) best = LaneArch::Avx2;
  if (__builtin_cpu_supports("avx512f")) best = LaneArch::Avx512;
#endif
  if (const char* asked = std::getenv("VSCLAB_LANES")) {
    const std::string_view a(asked);
    if (a == "scalar") return LaneArch::Scalar;
    if (a == "avx2" && best != LaneArch::Scalar) return LaneArch::Avx2;
  }
  return best;
}

}  // namespace vsclab

#pragma once
/// \file lane_test_support.h
/// What the lane tests share (test_lanes, and the ensemble tests of test_studies): whether this
/// CPU runs a lane path, the lane widths it offers, bit equality, pseudo-random values, and
/// VSCLAB_LANE_TESTS(suite, name, fn), which defines the tests suite.nameOnAvx2 (fn<Avx2, 4>) and
/// suite.nameOnAvx512 (fn<Avx512, 8>), each skipped on a CPU or a build without that lane path.

#include <gtest/gtest.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "vsclab/core/lanes.h"

namespace vsclab_test {

inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// n values in [−0.5, 0.5) from `seed` (a linear congruential sequence): inputs and states that
/// differ in every lane.
inline std::vector<double> pseudo_random(std::size_t n, std::uint64_t seed) {
  std::vector<double> v(n);
  for (auto& x : v) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    x = static_cast<double>(seed >> 11) * 0x1.0p-53 - 0.5;
  }
  return v;
}

/// Whether this CPU runs the lanes of `arch` (AVX-512F; AVX2 with FMA, best_lane_arch()).
inline bool runs_lanes(vsclab::LaneArch arch) {
  __builtin_cpu_init();
  return arch == vsclab::LaneArch::Avx512
             ? __builtin_cpu_supports("avx512f")
             : __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

/// The lane widths best_lane_arch() offers (AVX2, and AVX-512 where the CPU has it; none without
/// a lane path or with VSCLAB_LANES=scalar), for the tests that run the lanes through the API.
inline std::vector<vsclab::LaneArch> lane_archs() {
  std::vector<vsclab::LaneArch> out;
  const vsclab::LaneArch best = vsclab::best_lane_arch();
  if (best == vsclab::LaneArch::Avx2 || best == vsclab::LaneArch::Avx512)
    out.push_back(vsclab::LaneArch::Avx2);
  if (best == vsclab::LaneArch::Avx512) out.push_back(vsclab::LaneArch::Avx512);
  return out;
}

/// f() when this build and CPU run the lanes of Arch; otherwise the test is skipped.
template <vsclab::LaneArch Arch>
void run_on_lanes(void (*f)()) {
#if VSCLAB_HAVE_LANES
  if (!runs_lanes(Arch))
    GTEST_SKIP() << "this CPU has no " << vsclab::to_string(Arch) << " lane path";
  f();
#else
  (void)f;
  GTEST_SKIP() << "a build without the lane path";
#endif
}

}  // namespace vsclab_test

#if VSCLAB_HAVE_LANES
#define VSCLAB_LANE_FN(fn, arch, w) &fn<arch, w>
#else
#define VSCLAB_LANE_FN(fn, arch, w) nullptr
#endif
/// The test `name` of `suite` on AVX2 (W = 4) and on AVX-512 (W = 8): fn<Arch, W>.
#define VSCLAB_LANE_TESTS(suite, name, fn)                \
  TEST(suite, name##OnAvx2) {                             \
    vsclab_test::run_on_lanes<vsclab::LaneArch::Avx2>(    \
        VSCLAB_LANE_FN(fn, vsclab::LaneArch::Avx2, 4));   \
  }                                                       \
  TEST(suite, name##OnAvx512) {                           \
    vsclab_test::run_on_lanes<vsclab::LaneArch::Avx512>(  \
        VSCLAB_LANE_FN(fn, vsclab::LaneArch::Avx512, 8)); \
  }

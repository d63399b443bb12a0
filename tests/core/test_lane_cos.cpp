// The lanes' cos and sin (core/src/lane_cos.h): on AVX2 and AVX-512 they are computed on the
// batch with the loaded libm's own operations and table, and must give std::cos's and std::sin's
// bits on every path of glibc's cos and sin and on the values around their bounds.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string_view>
#include <vector>

#include "lane_test_support.h"
#include "libm_sincos_table.h"
#include "vsclab/core/lanes.h"

namespace {

using vsclab::LaneArch;

#if VSCLAB_HAVE_LANES
/// The values of the check: each path of glibc's cos and sin (|x| below 2^-27 or 2^-26,
/// 0.855469, 2.426265, 105414350, above, and not finite), the bounds ± a few ulps, the table's
/// points i/128 and near them, and random values on a log scale, of both signs.
std::vector<double> arguments() {
  std::vector<double> x = {0.0,
                           -0.0,
                           1e-320,
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  for (double b :
       {std::ldexp(1.0, -27), std::ldexp(1.0, -26), 0.85546875, 2.426265, 105414350.0, 1e22}) {
    double v = b;
    for (int k = 0; k < 8; ++k) v = std::nextafter(v, 0.0);
    for (int k = 0; k < 16; ++k, v = std::nextafter(v, INFINITY)) x.push_back(v);
  }
  for (int i = 0; i < 110; ++i)
    for (double d : {0.0, 1e-12, -1e-12, 1.0 / 512, -1.0 / 512}) x.push_back(i / 128.0 + d);
  std::mt19937_64 g(20261224);
  std::uniform_real_distribution<double> e(-12.0, 10.0), u(0.0, 1.0);
  for (int i = 0; i < 1'000'000; ++i) x.push_back(std::pow(10.0, e(g)));
  for (int i = 0; i < 200'000; ++i) x.push_back(60.0 * u(g));  // the pantograph's ω s
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) x.push_back(-x[i]);
  return x;
}

/// The lanes' cos (Sine false) or sin against std's on arguments().
template <LaneArch Arch, bool Sine>
void expect_std_bits() {
  if (!vsclab_test::runs_lanes(Arch)) {
    GTEST_SKIP() << "this CPU has no " << vsclab::to_string(Arch) << " lane path";
  }
  const char* name = Sine ? "sin" : "cos";
  const std::vector<double> x = arguments();
  std::vector<double> y(x.size());
  const bool verified = Sine ? vsclab::detail::lane_sin_values<Arch>(x.data(), y.data(), x.size())
                             : vsclab::detail::lane_cos_values<Arch>(x.data(), y.data(), x.size());
  const char* asked = std::getenv("VSCLAB_LANE_COS");
  if (asked && std::string_view(asked) == "std") {  // CTest's LaneCos.StdAsksForStdCosPerLane
    EXPECT_FALSE(verified) << "VSCLAB_LANE_COS=std asks for std::" << name << " lane by lane";
    return;
  }
#if defined(__GLIBC__) && __GLIBC__ == 2 && __GLIBC_MINOR__ == 36
  // The libm whose cos and sin lane_cos.h follows: its table is found and the check at first
  // use passes.
  ASSERT_TRUE(verified) << name;
#endif
  if (!verified) {
    GTEST_SKIP() << "the lanes' " << name << " is std::" << name << " per lane in this process";
  }
  std::size_t differ = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double want = Sine ? std::sin(x[i]) : std::cos(x[i]);
    const bool same =
        std::isnan(want) ? std::isnan(y[i])
                         : std::bit_cast<std::uint64_t>(y[i]) == std::bit_cast<std::uint64_t>(want);
    if (!same && ++differ <= 5)
      ADD_FAILURE() << std::hexfloat << name << "(" << x[i] << "): lanes " << y[i] << ", std "
                    << want;
  }
  EXPECT_EQ(differ, 0u) << "of " << x.size();
}
#else
template <LaneArch, bool>
void expect_std_bits() {
  GTEST_SKIP() << "a build without the lane path";
}
#endif

TEST(LaneCos, GivesTheBitsOfStdCosOnEveryPathOnAvx2) { expect_std_bits<LaneArch::Avx2, false>(); }
TEST(LaneCos, GivesTheBitsOfStdCosOnEveryPathOnAvx512) {
  expect_std_bits<LaneArch::Avx512, false>();
}
TEST(LaneCos, GivesTheBitsOfStdSinOnEveryPathOnAvx2) { expect_std_bits<LaneArch::Avx2, true>(); }
TEST(LaneCos, GivesTheBitsOfStdSinOnEveryPathOnAvx512) {
  expect_std_bits<LaneArch::Avx512, true>();
}

TEST(LaneCos, TableHoldsSinAndCosAtEveryMultipleOfOneOver128) {
  const double* t = vsclab::detail::libm_sincos_table();
  if (!t) {
    GTEST_SKIP() << "no libm table in this process";
  }
  for (int i = 0; i < 110; ++i) {
    EXPECT_EQ(t[4 * i], std::sin(i / 128.0)) << i;
    EXPECT_EQ(t[4 * i + 2], std::cos(i / 128.0)) << i;
    // The corrections: what long double's sin and cos (64-bit significands) add to the values.
    const long double s = std::sin(static_cast<long double>(i) / 128.0L);
    const long double c = std::cos(static_cast<long double>(i) / 128.0L);
    EXPECT_NEAR(static_cast<double>(s - t[4 * i]), t[4 * i + 1], 1e-19) << i;
    EXPECT_NEAR(static_cast<double>(c - t[4 * i + 2]), t[4 * i + 3], 1e-19) << i;
  }
}

}  // namespace

// The sensor's rounding on the lanes (core/src/lane_sensor.h): round_half_away on a batch must
// give std::round's bits on the halves, on either side of them, on ±0, on the integers where a
// double has no fraction (2^52 and above), on subnormals, ±inf, and on random values over many
// magnitudes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include "lane_sensor.h"
#include "lane_test_support.h"

namespace {

using vsclab::LaneArch;

#if VSCLAB_HAVE_LANES
template <LaneArch Arch, std::size_t W>
void expect_std_round() {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> x{0.0,          inf,    std::numeric_limits<double>::denorm_min(),
                        0x1p52,       0x1p53, 0x1p52 - 0.5,
                        0x1p51 + 0.5, 1e300};
  for (int k = 0; k < 40; ++k) {  // the halves, and one ulp on either side of each
    const double h = k + 0.5;
    for (const double v : {h, std::nextafter(h, 0.0), std::nextafter(h, inf), double(k)})
      x.push_back(v);
  }
  std::mt19937_64 g(1224);
  std::uniform_real_distribution<double> e(-8.0, 18.0);
  while (x.size() < 4000) x.push_back(std::pow(10.0, e(g)));
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) x.push_back(-x[i]);
  while (x.size() % W != 0) x.push_back(0.5);
  std::vector<double> out(x.size());
  vsclab::detail::lane_round_of<Arch>(x.data(), x.size(), out.data());
  for (std::size_t i = 0; i < x.size(); ++i)
    ASSERT_TRUE(vsclab_test::same_bits(out[i], std::round(x[i])))
        << x[i] << ": " << out[i] << " against std::round's " << std::round(x[i]);
}
#endif

VSCLAB_LANE_TESTS(LaneSensor, RoundsAsStdRound, expect_std_round)

}  // namespace

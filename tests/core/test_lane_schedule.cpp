// The gain schedules' value on the lanes (core/src/schedule_value.h): W schedules, each with its
// own knots and values, evaluated on a batch must give each lane GainSchedule::at of its own
// schedule, to the bit; and GainSchedule::at (the same template on double) must give the
// formula of gain_schedule.h as an interval search computes it: below and at the first knot,
// at every knot, between knots, at and beyond the last, and at ±inf.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <limits>
#include <random>
#include <vector>

#include "lane_test_support.h"
#include "schedule_value.h"
#include "vsclab/core/gain_schedule.h"

namespace {

using vsclab::GainSchedule;
using vsclab::LaneArch;
using vsclab_test::same_bits;

/// The formula of gain_schedule.h through a search for the interval holding s (upper_bound),
/// written independently of schedule_value.
double by_search(const GainSchedule& g, double s) {
  if (s <= g.knots.front()) return g.values.front();
  if (s >= g.knots.back()) return g.values.back();
  const auto hi = static_cast<std::size_t>(
      std::distance(g.knots.begin(), std::upper_bound(g.knots.begin(), g.knots.end(), s)));
  const std::size_t lo = hi - 1;
  const double w = (s - g.knots[lo]) / (g.knots[hi] - g.knots[lo]);
  return g.values[lo] + (g.values[hi] - g.values[lo]) * w;
}

/// A schedule of n knots with random spacing and values (negative ones and -0.0 among them).
GainSchedule random_schedule(std::size_t n, std::mt19937_64& g) {
  std::uniform_real_distribution<double> step(0.01, 30.0), value(-500.0, 2000.0);
  GainSchedule s{.parameter = "V", .signal = "speed", .knots = {}, .values = {}};
  double k = std::uniform_real_distribution<double>(-20.0, 20.0)(g);
  for (std::size_t i = 0; i < n; ++i) {
    s.knots.push_back(k);
    s.values.push_back(i == 1 ? -0.0 : value(g));
    k += step(g);
  }
  return s;
}

/// The signal values tried on a schedule: beyond both ends, ±inf, every knot and its neighbours
/// one ulp away, and uniform values over the knots' span.
std::vector<double> signals_for(const GainSchedule& s, std::mt19937_64& g) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> out{-inf, inf, s.knots.front() - 1.0, s.knots.back() + 1.0};
  for (const double k : s.knots)
    for (const double x : {k, std::nextafter(k, -inf), std::nextafter(k, inf)}) out.push_back(x);
  std::uniform_real_distribution<double> u(s.knots.front(), s.knots.back());
  while (out.size() < 64) out.push_back(u(g));
  return out;
}

TEST(GainScheduleValue, IsTheFormulaAsAnIntervalSearchGivesIt) {
  std::mt19937_64 g(2412);
  int interior = 0;
  for (const std::size_t n : {2u, 3u, 5u, 9u})
    for (int r = 0; r < 50; ++r) {
      const GainSchedule s = random_schedule(n, g);
      for (const double x : signals_for(s, g)) {
        EXPECT_TRUE(same_bits(s.at(x), by_search(s, x))) << "n = " << n << ", s = " << x;
        interior += x > s.knots.front() && x < s.knots.back();
      }
    }
  EXPECT_GT(interior, 10000);  // so most values compared are interpolated, not held
}

#if VSCLAB_HAVE_LANES
template <LaneArch Arch, std::size_t W>
void expect_each_lanes_schedule() {
  std::mt19937_64 g(2412 + W);
  for (const std::size_t n : {2u, 3u, 5u, 9u})
    for (int r = 0; r < 20; ++r) {
      std::vector<GainSchedule> lanes;
      std::vector<std::vector<double>> sig;
      for (std::size_t l = 0; l < W; ++l) {
        lanes.push_back(random_schedule(n, g));
        sig.push_back(signals_for(lanes.back(), g));
      }
      const std::size_t m = sig[0].size();
      std::vector<double> k(n * W), v(n * W), s(m * W), out(m * W);
      for (std::size_t l = 0; l < W; ++l) {
        for (std::size_t i = 0; i < n; ++i)
          k[i * W + l] = lanes[l].knots[i], v[i * W + l] = lanes[l].values[i];
        for (std::size_t j = 0; j < m; ++j) s[j * W + l] = sig[l][j];
      }
      vsclab::detail::lane_schedule_values_of<Arch>(n, k.data(), v.data(), m, s.data(), out.data());
      for (std::size_t l = 0; l < W; ++l)
        for (std::size_t j = 0; j < m; ++j)
          ASSERT_TRUE(same_bits(out[j * W + l], lanes[l].at(sig[l][j])))
              << "lane " << l << ", n = " << n << ", s = " << sig[l][j] << ": " << out[j * W + l]
              << " against " << lanes[l].at(sig[l][j]);
    }
}
#endif

VSCLAB_LANE_TESTS(GainScheduleValue, GivesEachLaneItsOwnSchedule, expect_each_lanes_schedule)

}  // namespace

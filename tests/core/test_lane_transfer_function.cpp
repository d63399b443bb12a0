// The transfer function's lane path (transfer_function.h: calc_t over LaneCoefficientVector):
// W transfer functions of one order, each with coefficients of its own, strictly proper and
// biproper, evaluated side by side give, lane by lane, the bits of each one's own evaluate()
// (AVX2, 4 lanes, and AVX-512, 8 lanes, where the CPU has them); orders that differ, or one above
// kMaxLaneOrder, give no lanes.

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lane_test_support.h"
#include "vsclab/core/filters/transfer_function.h"

namespace vsclab {
namespace {

using vsclab_test::pseudo_random;

/// A transfer function of order n whose coefficients depend on `lane` (a0 ≠ 1, so they are
/// normalised), biproper or strictly proper.
std::unique_ptr<const TransferFunction> lane_tf(std::size_t n, int lane, bool biproper) {
  TransferFunctionParams p;
  const double k = 1.0 + 0.13 * static_cast<double>(lane);
  p.denominator.assign(n + 1, 0.0);
  for (std::size_t i = 0; i <= n; ++i)
    p.denominator[i] = (0.5 + static_cast<double>(i)) * (i % 2 == 0 ? k : 1.0 / k);
  p.numerator.clear();
  for (std::size_t i = 0; i < (biproper ? n + 1 : n); ++i)
    p.numerator.push_back((i % 2 == 0 ? 1.0 : -0.7) * k + 0.1 * static_cast<double>(i));
  return std::make_unique<const TransferFunction>(p);
}

TEST(LaneTransferFunction, EveryLaneGivesItsOwnBitsForEachOrder) {
  const auto all = vsclab_test::lane_archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  for (const LaneArch arch : all)
    for (const std::size_t n : {0, 1, 2, 3, 5, 16})
      for (const bool biproper : {false, true}) {
        if (n == 0 && !biproper) continue;  // a numerator of no coefficient is not one
        const std::string what = std::string(to_string(arch)) + " order " + std::to_string(n) +
                                 (biproper ? " biproper" : " strictly proper");
        const auto w = static_cast<std::size_t>(lane_width(arch));
        std::vector<std::unique_ptr<const TransferFunction>> owned;
        std::vector<const ContinuousBlock*> lanes;
        for (std::size_t l = 0; l < w; ++l) {
          owned.push_back(lane_tf(n, static_cast<int>(l), biproper));
          lanes.push_back(owned.back().get());
        }
        ASSERT_EQ(lanes[0]->num_states(), static_cast<int>(n)) << what;
        ASSERT_EQ(lanes[0]->direct_feedthrough(), biproper) << what;
        const auto lb = lanes[0]->make_lanes(lanes, arch);
        ASSERT_NE(lb, nullptr) << what;
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
          const std::vector<double> x = pseudo_random(n * w, seed), u = pseudo_random(w, seed + 9);
          std::vector<double> y(w, -7.0), dx(n * w, -7.0);
          lb->evaluate(0.0, x.data(), u.data(), y.data(), dx.data());
          for (std::size_t l = 0; l < w; ++l) {
            std::vector<double> xl(n), yl(1, -1.0), dxl(n, -1.0);
            for (std::size_t i = 0; i < n; ++i) xl[i] = x[i * w + l];
            lanes[l]->evaluate(0.0, xl.data(), &u[l], yl.data(), dxl.data());
            EXPECT_EQ(y[l], yl[0]) << what << " lane " << l;
            for (std::size_t i = 0; i < n; ++i)
              EXPECT_EQ(dx[i * w + l], dxl[i]) << what << " lane " << l << " state " << i;
          }
        }
      }
}

TEST(LaneTransferFunction, OtherOrdersOrOneAboveTheLimitGiveNoLanes) {
  const auto all = vsclab_test::lane_archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  const LaneArch arch = all[0];
  const auto w = static_cast<std::size_t>(lane_width(arch));
  std::vector<std::unique_ptr<const TransferFunction>> owned;
  std::vector<const ContinuousBlock*> lanes;
  for (std::size_t l = 0; l < w; ++l) {
    owned.push_back(lane_tf(l == 1 ? 3 : 2, static_cast<int>(l), false));
    lanes.push_back(owned.back().get());
  }
  EXPECT_EQ(lanes[0]->make_lanes(lanes, arch), nullptr);  // lane 1 is of order 3
  EXPECT_FALSE(lanes[0]->lanes_compatible_with(*lanes[1]));
  EXPECT_TRUE(lanes[0]->lanes_compatible_with(*lanes[2]));
  const auto high = lane_tf(TransferFunction::kMaxLaneOrder + 1, 0, false);
  const std::vector<const ContinuousBlock*> highs(w, high.get());
  EXPECT_FALSE(high->lanes_compatible_with(*high));
  EXPECT_EQ(high->make_lanes(highs, arch), nullptr);
  const auto limit = lane_tf(TransferFunction::kMaxLaneOrder, 0, false);
  const std::vector<const ContinuousBlock*> limits(w, limit.get());
  EXPECT_NE(limit->make_lanes(limits, arch), nullptr);
}

}  // namespace
}  // namespace vsclab

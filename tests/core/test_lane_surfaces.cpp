// The surfaces' lane σ (Surface::make_lanes, lane_batch.h's LaneSurfaceImpl): W linear surfaces
// with coefficients of their own, and W error surfaces of one channel, evaluated side by side
// give, lane by lane, the bits of each one's evaluate() (AVX2, 4 lanes, and AVX-512, 8 lanes,
// where the CPU has them); error surfaces of other channels, or another type among the lanes,
// give none.

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lane_test_support.h"
#include "vsclab/core/surfaces/error_surface.h"
#include "vsclab/core/surfaces/linear_surface.h"

namespace vsclab {
namespace {

using vsclab_test::pseudo_random;

/// Each surface of `lanes` (W of one type) on `n` measured channels, through the lanes and on its
/// own, at three random measurements and references: the same bits.
void expect_lanes_give_their_bits(const std::vector<const Surface*>& lanes, std::size_t n,
                                  LaneArch arch, const std::string& what) {
  const auto w = lanes.size();
  const auto lb = lanes[0]->make_lanes(lanes, static_cast<int>(n), arch);
  ASSERT_NE(lb, nullptr) << what;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const std::vector<double> y = pseudo_random(n * w, seed), r = pseudo_random(n * w, seed + 5);
    std::vector<double> sigma(w, -7.0);
    lb->evaluate(y.data(), r.data(), sigma.data());
    for (std::size_t l = 0; l < w; ++l) {
      std::vector<double> yl(n), rl(n), sl(1, -1.0);
      for (std::size_t i = 0; i < n; ++i) yl[i] = y[i * w + l], rl[i] = r[i * w + l];
      lanes[l]->evaluate(yl, rl, sl);
      EXPECT_TRUE(vsclab_test::same_bits(sigma[l], sl[0])) << what << " lane " << l;
    }
  }
}

TEST(LaneSurfaces, EveryLaneGivesItsSurfacesOwnBits) {
  const auto all = vsclab_test::lane_archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  for (const LaneArch arch : all) {
    const auto w = static_cast<std::size_t>(lane_width(arch));
    for (const std::size_t n : {1, 2, 3}) {
      std::vector<std::unique_ptr<const LinearSurface>> owned;
      std::vector<const Surface*> lanes;
      for (std::size_t l = 0; l < w; ++l) {
        LinearSurfaceParams p;
        p.c = pseudo_random(n, 40 + l);
        owned.push_back(std::make_unique<const LinearSurface>(p));
        lanes.push_back(owned.back().get());
      }
      expect_lanes_give_their_bits(lanes, n, arch,
                                   std::string(to_string(arch)) + " linear, " + std::to_string(n));
    }
    const ErrorSurface e1({.channel = 1});
    expect_lanes_give_their_bits(std::vector<const Surface*>(w, &e1), 2, arch,
                                 std::string(to_string(arch)) + " error of channel 1");
  }
}

TEST(LaneSurfaces, OtherChannelsOrTypesGiveNoLanes) {
  const auto all = vsclab_test::lane_archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  const LaneArch arch = all[0];
  const auto w = static_cast<std::size_t>(lane_width(arch));
  const ErrorSurface e0({.channel = 0}), e1({.channel = 1});
  std::vector<const Surface*> lanes(w, &e0);
  lanes[1] = &e1;
  EXPECT_EQ(lanes[0]->make_lanes(lanes, 2, arch), nullptr);  // another channel
  const LinearSurface lin({.c = {1.0, 2.0}});
  lanes[1] = &lin;
  EXPECT_EQ(lanes[0]->make_lanes(lanes, 2, arch), nullptr);  // another type
  const LinearSurface lin3({.c = {1.0, 2.0, 3.0}});
  std::vector<const Surface*> lins(w, &lin);
  lins[2] = &lin3;
  EXPECT_EQ(lins[0]->make_lanes(lins, 3, arch), nullptr);  // another number of coefficients
  lins[2] = &lin;
  EXPECT_NE(lins[0]->make_lanes(lins, 2, arch), nullptr);
}

}  // namespace
}  // namespace vsclab

// The implicit laws' lane samples (smc1_implicit, super_twisting_implicit): W laws with their own
// parameters, sampled side by side on the lanes and one by one, over sliding variables scaled
// to each lane's own switching threshold, so that every lane takes both branches of its law
// (the projection's linear zone and the relay; the super-twisting's discrete sliding set and its
// root): the same command and memory, to the bit, at every sample. Each branch is counted, so a
// run that never reaches one fails.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lane_test_support.h"
#include "vsclab/controllers/implicit_first_order_smc.h"
#include "vsclab/controllers/implicit_super_twisting.h"
#include "vsclab/core/lanes.h"

namespace vsclab {
namespace {

constexpr double kPeriod = 1e-3;  // the sample period T [s]

/// A value in [−3, 3), reproducible from (k, l).
/// (Unused in a build without the lane path, where the tests skip.)
[[maybe_unused]] double spread(std::size_t k, std::size_t l) {
  std::uint64_t s = (k + 1) * 0x9E3779B97F4A7C15ULL ^ (l + 1) * 0xBF58476D1CE4E5B9ULL;
  s ^= s >> 31;
  s *= 0x94D049BB133111EBULL;
  s ^= s >> 29;
  return 6.0 * (static_cast<double>(s >> 11) * 0x1.0p-53) - 3.0;
}

/// W laws sampled for `steps` samples on the lanes and each on its own, with σ_k of lane l =
/// scale(l, law's memory) × spread(k, l) (0 at every 9th sample, NaN at sample 50); the
/// branch of each sample is in_set(l, σ, memory before it): returns how many samples took it.
template <class Law, class Scale, class InSet>
std::size_t sample_side_by_side(LaneArch arch, const std::vector<typename Law::Params>& params,
                                std::size_t steps, Scale scale, InSet in_set) {
  const std::size_t w = params.size();
  std::vector<std::unique_ptr<const Law>> owned;
  std::vector<const Controller*> laws;
  for (const auto& p : params) {
    owned.push_back(std::make_unique<const Law>(p));
    laws.push_back(owned.back().get());
  }
  const auto lanes = laws[0]->make_lanes(laws, arch);
  EXPECT_TRUE(lanes) << Law::kName << " has a lane sample";
  if (!lanes) return 0;
  const auto nm = static_cast<std::size_t>(laws[0]->memory_size());
  std::vector<std::vector<double>> own_memory(w, std::vector<double>(nm));
  std::vector<double> memory(nm * w), sigma(w), u(w);
  for (std::size_t l = 0; l < w; ++l) {
    const std::vector<double> zero{0.0};
    laws[l]->reset({0.0, kPeriod, zero, zero, zero, {}}, own_memory[l], {});
    for (std::size_t i = 0; i < nm; ++i) memory[i * w + l] = own_memory[l][i];
  }
  std::size_t in = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    for (std::size_t l = 0; l < w; ++l) {
      sigma[l] = k % 9 == 4 ? 0.0 : scale(l, own_memory[l]) * spread(k, l);
      if (k == 50) sigma[l] = std::nan("");
      if (in_set(l, sigma[l], own_memory[l])) ++in;
    }
    LaneSampleInputs li;
    li.sigma = sigma.data();
    li.period_s = kPeriod;
    lanes->sample(li, memory.data(), u.data());
    for (std::size_t l = 0; l < w; ++l) {
      const std::vector<double> sl{sigma[l]}, zero{0.0};
      std::vector<double> ul(1);
      laws[l]->sample({0.0, kPeriod, zero, zero, sl, {}}, own_memory[l], {}, ul);
      EXPECT_TRUE(vsclab_test::same_bits(u[l], ul[0]))
          << Law::kName << " sample " << k << " lane " << l << ": " << u[l] << " vs " << ul[0];
      for (std::size_t i = 0; i < nm; ++i)
        EXPECT_TRUE(vsclab_test::same_bits(memory[i * w + l], own_memory[l][i]))
            << Law::kName << " sample " << k << " lane " << l << " memory " << i;
    }
  }
  return in;
}

template <LaneArch Arch, int W>
void implicit_smc1_lanes() {
  std::vector<ImplicitFirstOrderSmcParams> params(W);
  for (std::size_t l = 0; l < params.size(); ++l) {
    const double d = static_cast<double>(l);
    params[l] = {.K = 1.0 + 0.5 * d, .g = 1.0 + 0.25 * d, .u0 = -40.0 + d};
  }
  const auto width = [&params](std::size_t l) { return kPeriod * params[l].g * params[l].K; };
  const std::size_t steps = 200, n = steps * params.size();
  const std::size_t in_zone = sample_side_by_side<ImplicitFirstOrderSmc>(
      Arch, params, steps, [&](std::size_t l, const std::vector<double>&) { return width(l); },
      [&](std::size_t l, double s, const std::vector<double>&) {
        return std::fabs(s) <= width(l);
      });
  EXPECT_GT(in_zone, n / 10) << "the projection's linear zone";
  EXPECT_LT(in_zone, n - n / 10) << "the relay, beyond it";
}

template <LaneArch Arch, int W>
void implicit_super_twisting_lanes() {
  std::vector<ImplicitSuperTwistingParams> params(W);
  std::vector<std::unique_ptr<const ImplicitSuperTwisting>> laws;
  for (std::size_t l = 0; l < params.size(); ++l) {
    const double d = static_cast<double>(l);
    params[l] = {.C = 1e5 * (1.0 + 0.1 * d), .g = 1.0 + 0.2 * d, .u0 = -40.0 + d};
    if (l % 2 == 1) params[l].lambda = 300.0 + d;  // given, and 1.5 √C
    laws.push_back(std::make_unique<const ImplicitSuperTwisting>(params[l]));
  }
  // b = T² g α, the half-width of the discrete sliding set in z = σ + T g w.
  const auto b = [&](std::size_t l) { return kPeriod * params[l].g * kPeriod * laws[l]->alpha(); };
  const std::size_t steps = 200, n = steps * params.size();
  const std::size_t on_set = sample_side_by_side<ImplicitSuperTwisting>(
      Arch, params, steps, [&](std::size_t l, const std::vector<double>&) { return b(l); },
      [&](std::size_t l, double s, const std::vector<double>& m) {
        return std::fabs(s + kPeriod * params[l].g * m[0]) <= b(l);
      });
  EXPECT_GT(on_set, n / 10) << "the discrete sliding set";
  EXPECT_LT(on_set, n - n / 10) << "the root beyond it";
}

}  // namespace
}  // namespace vsclab

VSCLAB_LANE_TESTS(LaneImplicitLaws, SmcGivesEachLaneItsOwnLawsBits, vsclab::implicit_smc1_lanes)
VSCLAB_LANE_TESTS(LaneImplicitLaws, SuperTwistingGivesEachLaneItsOwnLawsBits,
                  vsclab::implicit_super_twisting_lanes)

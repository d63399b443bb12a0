// The sources' lane evaluation (Source::make_lanes, lane_batch.h's LaneSourceImpl): W sources of
// one built-in type with parameters of their own, evaluated side by side, give, lane by lane, the
// bits of each one's evaluate() — r, ṙ and r̈ — at times before, on and after each lane's own
// switching instants (AVX2, 4 lanes, and AVX-512, 8 lanes, where the CPU has them); so do tables
// and noise sources, evaluated lane by lane, each lane with its own points or its own
// distribution, period and seed, and sums of such sources. Another type among the lanes, or sums
// of other shapes, give none.

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lane_test_support.h"
#include "vsclab/core/sources/chirp_source.h"
#include "vsclab/core/sources/constant_source.h"
#include "vsclab/core/sources/noise_source.h"
#include "vsclab/core/sources/ramp_source.h"
#include "vsclab/core/sources/sine_source.h"
#include "vsclab/core/sources/square_source.h"
#include "vsclab/core/sources/step_source.h"
#include "vsclab/core/sources/sum_source.h"
#include "vsclab/core/sources/table_source.h"

namespace vsclab {
namespace {

using vsclab_test::pseudo_random;
using vsclab_test::same_bits;

/// The times every source is evaluated at; the lanes' switching instants are drawn from them too,
/// so that at one t some lanes are before their instant, one is on it and others after it.
const std::vector<double> kTimes = {-2.5, -1e-3, 0.0, 1e-3, 0.25, 0.5, 1.0, 3.75, 10.0, 1234.5};

/// A lane's instant: one of kTimes, another for every lane.
double instant(std::size_t l) { return kTimes[(3 * l + 1) % kTimes.size()]; }

/// Each source of `lanes` (W of one type), through the lanes and on its own, at every time of
/// kTimes: the same bits of r, ṙ and r̈; and r alone (ṙ and r̈ not asked) the same.
void expect_lanes_give_their_bits(const std::vector<const Source*>& lanes, LaneArch arch,
                                  const std::string& what) {
  const auto w = lanes.size();
  const auto lb = lanes[0]->make_lanes(lanes, arch);
  ASSERT_NE(lb, nullptr) << what;
  for (const double t : kTimes) {
    std::vector<double> v(w, -7.0), d1(w, -7.0), d2(w, -7.0), only(w, -7.0);
    lb->evaluate(t, v.data(), d1.data(), d2.data());
    lb->evaluate(t, only.data(), nullptr, nullptr);
    for (std::size_t l = 0; l < w; ++l) {
      const SourceValue s = lanes[l]->evaluate(t);
      const std::string at = what + " lane " + std::to_string(l) + " t = " + std::to_string(t);
      EXPECT_TRUE(same_bits(v[l], s.value)) << at << ": " << v[l] << " against " << s.value;
      EXPECT_TRUE(same_bits(d1[l], s.d1)) << at << ": " << d1[l] << " against " << s.d1;
      EXPECT_TRUE(same_bits(d2[l], s.d2)) << at << ": " << d2[l] << " against " << s.d2;
      EXPECT_TRUE(same_bits(only[l], s.value)) << at;
    }
  }
}

/// W sources, lane l's made by make(l, its three random numbers in [−0.5, 0.5)).
using Maker = std::function<std::shared_ptr<const Source>(std::size_t, const std::vector<double>&)>;

void expect_type(LaneArch arch, const std::string& type, const Maker& make) {
  const auto w = static_cast<std::size_t>(lane_width(arch));
  std::vector<std::shared_ptr<const Source>> owned;
  std::vector<const Source*> lanes;
  for (std::size_t l = 0; l < w; ++l) {
    owned.push_back(make(l, pseudo_random(3, 70 + l)));
    lanes.push_back(owned.back().get());
  }
  expect_lanes_give_their_bits(lanes, arch, std::string(to_string(arch)) + " " + type);
}

TEST(LaneSources, EveryLaneGivesItsSourcesOwnBits) {
  const auto all = vsclab_test::lane_archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  for (const LaneArch arch : all) {
    expect_type(arch, "constant", [](std::size_t, const std::vector<double>& u) {
      return std::make_shared<ConstantSource>(ConstantSourceParams{.value = 10.0 * u[0]});
    });
    expect_type(arch, "step", [](std::size_t l, const std::vector<double>& u) {
      return std::make_shared<StepSource>(StepSourceParams{
          .initial_value = u[0], .final_value = 3.0 * u[1], .t_step_s = instant(l)});
    });
    expect_type(arch, "ramp", [](std::size_t l, const std::vector<double>& u) {
      return std::make_shared<RampSource>(RampSourceParams{
          .initial_value = u[0], .slope_per_s = 7.0 * u[1], .t_start_s = instant(l)});
    });
    expect_type(arch, "sine", [](std::size_t, const std::vector<double>& u) {
      return std::make_shared<SineSource>(SineSourceParams{.amplitude = 2.0 * u[0],
                                                           .frequency_hz = 3.0 + 5.0 * u[1],
                                                           .phase_rad = 4.0 * u[2],
                                                           .offset = u[1] - u[2]});
    });
    expect_type(arch, "square", [](std::size_t, const std::vector<double>& u) {
      return std::make_shared<SquareSource>(SquareSourceParams{.amplitude = 2.0 * u[0],
                                                               .frequency_hz = 1.0 + u[1],
                                                               .duty = 0.5 + 0.9 * u[2],
                                                               .phase_rad = 6.0 * u[1],
                                                               .offset = u[2]});
    });
    expect_type(arch, "noise", [](std::size_t l, const std::vector<double>& u) {
      return std::make_shared<NoiseSource>(
          NoiseSourceParams{.distribution = l % 2 == 0 ? "uniform" : "gaussian",
                            .amplitude = 1.0 + u[0],
                            .std_dev = 0.5 + u[1],
                            .period_s = 0.01 * (1.0 + static_cast<double>(l)),
                            .seed = static_cast<std::int64_t>(3 * l + 1),
                            .mean = u[2]});
    });
    expect_type(arch, "table", [](std::size_t l, const std::vector<double>& u) {
      // Each lane its own points (a number of its own), the first at a lane's instant.
      std::vector<double> times{instant(l)}, values{u[0]};
      for (std::size_t i = 0; i < 2 + l; ++i) {
        times.push_back(times.back() + 0.3 + 0.1 * static_cast<double>(i) + u[1] * u[1]);
        values.push_back(values.back() + u[2] - 0.1 * static_cast<double>(i));
      }
      return std::make_shared<TableSource>(TableSourceParams{.times_s = times, .values = values});
    });
    expect_type(arch, "sum", [](std::size_t l, const std::vector<double>& u) {
      return std::make_shared<SumSource>(std::vector<std::shared_ptr<const Source>>{
          std::make_shared<ConstantSource>(ConstantSourceParams{.value = u[0]}),
          std::make_shared<RampSource>(
              RampSourceParams{.slope_per_s = u[1], .t_start_s = instant(l)}),
          std::make_shared<SineSource>(SineSourceParams{.amplitude = u[2], .frequency_hz = 2.0}),
          std::make_shared<TableSource>(
              TableSourceParams{.times_s = {0.0, 0.5 + u[0] * u[0]}, .values = {u[1], u[2]}})});
    });
    expect_type(arch, "chirp", [](std::size_t l, const std::vector<double>& u) {
      const double t1 = instant(l) > 0.0 ? instant(l) : 0.75 + u[0];
      return std::make_shared<ChirpSource>(ChirpSourceParams{.amplitude = 1.0 + u[0],
                                                             .f0_hz = 0.6 + u[1],
                                                             .f1_hz = 4.0 + 3.0 * u[2],
                                                             .t1_s = t1,
                                                             .phase_rad = u[2],
                                                             .offset = u[0] * u[1]});
    });
  }
}

TEST(LaneSources, OtherTypesOrTypesWithoutLanesGiveNoLanes) {
  const auto all = vsclab_test::lane_archs();
  if (all.empty()) GTEST_SKIP() << "this CPU has no AVX2: every case runs in the scalar path";
  const LaneArch arch = all[0];
  const auto w = static_cast<std::size_t>(lane_width(arch));
  const SineSource sine;
  const StepSource step;
  std::vector<const Source*> lanes(w, &sine);
  EXPECT_NE(lanes[0]->make_lanes(lanes, arch), nullptr);
  lanes[w - 1] = &step;
  EXPECT_EQ(lanes[0]->make_lanes(lanes, arch), nullptr);  // another type
  const TableSource table(TableSourceParams{.times_s = {0.0, 1.0}, .values = {0.0, 2.0}});
  std::vector<const Source*> tables(w, &table);
  EXPECT_NE(table.make_lanes(tables, arch), nullptr);
  tables[1] = &sine;
  EXPECT_EQ(table.make_lanes(tables, arch), nullptr);  // another type beside tables
  // Sums: the same number of terms, each term's lanes of one type.
  const SumSource sum({std::make_shared<SineSource>(), std::make_shared<StepSource>()});
  const SumSource three({std::make_shared<SineSource>(), std::make_shared<StepSource>(),
                         std::make_shared<StepSource>()});
  const SumSource swapped({std::make_shared<StepSource>(), std::make_shared<SineSource>()});
  std::vector<const Source*> sums(w, &sum);
  EXPECT_NE(sum.make_lanes(sums, arch), nullptr);
  sums[1] = &three;
  EXPECT_EQ(sum.make_lanes(sums, arch), nullptr);
  sums[1] = &swapped;
  EXPECT_EQ(sum.make_lanes(sums, arch), nullptr);
  sums[1] = &sine;
  EXPECT_EQ(sum.make_lanes(sums, arch), nullptr);
}

}  // namespace
}  // namespace vsclab

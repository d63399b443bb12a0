// No heap allocation per integration step: every distinct loop of studies/paper.toml and
// studies/compare.toml, with each stepper, runs N and 2N steps with the same number of
// allocations, and allocates nothing between its second and its last step (counted by the
// replaced global operator new of bench/alloc_counter.cpp). The per-window metric records
// (profile_window_s, exceed_band) are switched off here: each record opened is a result that
// grows with the run (see the last test).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include "alloc_counter.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/study.h"

namespace vsclab::bench {
namespace {

struct Loop {
  std::string key;
  RunConfig run;
};

/// The first run of each combination plant/actuator/filters/controller of the two studies.
std::vector<Loop> distinct_loops() {
  std::vector<Loop> out;
  std::map<std::string, bool> seen;
  for (const char* file : {"paper.toml", "compare.toml"}) {
    const PreparedStudy ps =
        load_study(std::filesystem::path(VSCLAB_SOURCE_DIR) / "studies" / file, builtin_catalog());
    for (const RunConfig& rc : ps.study.runs) {
      std::string key = rc.plant.type + "/" + rc.actuator.type + "/";
      for (const auto& f : rc.filters) key += f.type + "+";
      key += "/" + rc.controller.type;
      if (!seen[key]) seen[key] = true, out.push_back({key, rc});
    }
  }
  return out;
}

Simulator simulator(const RunConfig& rc, const std::string& stepper, std::int64_t steps,
                    bool window_records) {
  RunSettings s = rc.settings;
  s.stepper = stepper;
  s.t_end_s = s.t0_s + static_cast<double>(steps) * s.step_s;
  if (s.t_eval_start_s >= s.t_end_s) s.t_eval_start_s = s.t0_s;
  s.decimation = 1;
  if (!window_records) s.profile_window_s = 0.0, s.exceed_band = 0.0;
  return Simulator(build_loop(rc, builtin_catalog()), s);
}

TEST(Allocations, NonePerStepInEveryLoopOfTheStudies) {
  const std::int64_t n = 5000;
  const auto loops = distinct_loops();
  ASSERT_GE(loops.size(), 10u);
  for (const Loop& loop : loops)
    for (const std::string& stepper : stepper_names()) {
      const Simulator half = simulator(loop.run, stepper, n, false),
                      full = simulator(loop.run, stepper, 2 * n, false);
      RunResult r1, r2;
      const std::uint64_t a_n = allocations_during([&] { r1 = half.run(nullptr); });
      const std::uint64_t a_2n = allocations_during([&] { r2 = full.run(nullptr); });
      EXPECT_EQ(a_2n, a_n) << loop.key << " " << stepper << " (run " << loop.run.name << ")";
      AllocationProbe probe;
      full.run(&probe);
      EXPECT_EQ(probe.loop_allocations(), 0u)
          << loop.key << " " << stepper << " (run " << loop.run.name << ")";
    }
}

TEST(Allocations, WindowRecordsAllocateAtMostOncePerRecordInTheLoop) {
  // paper.toml's test3 keeps a profile window every 0.5 s and its exceedances of 2 N.
  const PreparedStudy ps =
      load_study(std::filesystem::path(VSCLAB_SOURCE_DIR) / "studies" / "paper.toml",
                 builtin_catalog(), {"test3.decimation=1"});
  const auto it = std::find_if(ps.study.runs.begin(), ps.study.runs.end(),
                               [](const RunConfig& r) { return r.name == "test3"; });
  ASSERT_NE(it, ps.study.runs.end());
  const Simulator& sim = ps.simulators[static_cast<std::size_t>(it - ps.study.runs.begin())];
  AllocationProbe probe;
  const RunResult r = sim.run(&probe);
  ASSERT_TRUE(r.ok);
  const std::size_t records = r.metrics.profile.size() + r.metrics.exceedances.size();
  EXPECT_GT(records, 0u);
  std::cout << "test3: " << probe.loop_allocations() << " allocations in the stepping loop for "
            << r.metrics.profile.size() << " profile windows and " << r.metrics.exceedances.size()
            << " exceedances\n";
  // One aux vector per record, plus the amortised growth of the exceedance list.
  EXPECT_LE(probe.loop_allocations(), 2 * records + 64) << records << " records";
}

}  // namespace
}  // namespace vsclab::bench

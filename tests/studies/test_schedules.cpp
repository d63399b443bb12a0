// Gain schedules in studies (schedule_config.h): a design variable on a schedule's value, edited
// into tuned.toml where the file writes it; a flat schedule in lanes giving the fixed gains'
// bits; and two sweeps with the same `streams` drawing the same scenarios on their own bases.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "vsclab/core/lanes.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"
#include "vsclab/studies/tuning.h"

namespace {

namespace fs = std::filesystem;
using vsclab_test::run_cli;
using vsclab_test::scratch;
using vsclab_test::slurp;

/// A 2-VSC on the double integrator, fixed and with V scheduled on time (flat: the same value
/// at both knots), swept over the plant's gain on the same streams, and a tune of the schedule.
constexpr const char* kStudy = R"([study]
name = "schedules"
seed = 4

[defaults]
t_end_s = 2.0
step_s = 1e-3
plant = { type = "double_integrator", x0 = [1.0, 0.0] }
actuator = { type = "ideal_gain" }

[[run]]
name = "fixed"
controller = { type = "vsc2", V = 2.0, beta = 0.8 }

[[run]]
name = "flat"
# the schedule's values are the design
controller = { type = "vsc2", V = { schedule = "time", knots = [0.0, 2.0], values = [2.0, 2.0] }, beta = 0.8 }

[[sweep]]
name = "a"
base = "fixed"
draws = 9
signals = false
[sweep.random]
"plant.gain" = { uniform_rel = 0.3 }

[[sweep]]
name = "b"
base = "flat"
streams = "a"
draws = 9
signals = false
[sweep.random]
"plant.gain" = { uniform_rel = 0.3 }

[[tune]]
name = "v"
training = "b"
variables = [{ key = "controller.V.values.1", min = 0.5, max = 8.0, scale = "log" },
             { key = "controller.V.values.2", min = 0.5, max = 8.0, scale = "log" }]
objective = { metric = "rms_error", statistic = "max" }
optimizer = "cmaes"
budget = 24
batch = 12
seed = 3
)";

/// The sweep table's rows without their first two fields (the case's and the base's names).
std::vector<std::string> rows_without_names(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    out.push_back(line.substr(line.find(',', line.find(',') + 1)));
  return out;
}

TEST(Schedules, AFlatScheduleInLanesGivesTheFixedGainsBitsOnTheSameStreams) {
  const fs::path d = scratch("schedules", "streams");
  std::ofstream(d / "s.toml") << kStudy;
  for (const char* mode : {"", " --no-ensemble"})
    ASSERT_EQ(run_cli("sweep " + (d / "s.toml").string() + " --out " + (d / "out").string() +
                      (*mode ? "_scalar" : "") + " --no-plots --quiet -j 2" + mode),
              0);
  const auto a = rows_without_names(d / "out/sweep_a.csv");
  ASSERT_EQ(a.size(), 10u);  // the header and 9 draws
  EXPECT_EQ(a, rows_without_names(d / "out/sweep_b.csv"));
  // The same bytes without lanes.
  EXPECT_EQ(slurp(d / "out/sweep_b.csv"), slurp(d / "out_scalar/sweep_b.csv"));
  // And the first of them did go in lanes, the same study run in this process: 8 of each sweep's
  // 9 cases (groups of 8, or of 4 on AVX2; the ninth, alone in its group, runs in the scalar
  // path, as do the base runs, which write their signals).
  vsclab::RunOptions opt;
  opt.plots = false;
  opt.quiet = true;
  opt.threads = 2;
  const vsclab::StudyOutcome o = vsclab::run_study(
      vsclab::load_study(d / "s.toml", vsclab::builtin_catalog()), d / "in_process", opt);
  EXPECT_EQ(o.in_lanes, vsclab::best_lane_arch() == vsclab::LaneArch::Scalar ? 0u : 16u);
  fs::remove_all(d);
}

TEST(Schedules, ADesignVariableOnAScheduleValueIsEditedWhereTheFileWritesIt) {
  const fs::path d = scratch("schedules", "tune");
  std::ofstream(d / "s.toml") << kStudy;
  vsclab::RunOptions opt;
  opt.plots = false;
  opt.quiet = true;
  opt.threads = 2;
  const auto o =
      vsclab::tune_study(d / "s.toml", vsclab::make_builtin_catalog(), {}, d / "out", opt);
  ASSERT_EQ(o.tunes.size(), 1u);
  const auto& best = o.tunes[0].best;
  ASSERT_EQ(best.size(), 2u);
  EXPECT_NE(best[0], 2.0);
  const std::string tuned = slurp(o.tunes[0].tuned_file);
  EXPECT_NE(tuned.find("# the schedule's values are the design\n"), std::string::npos) << tuned;
  EXPECT_NE(tuned.find("V = { schedule = \"time\", knots = [0.0, 2.0], values = ["),
            std::string::npos)
      << tuned;
  // Reloaded, the run's schedule has the tuned values; the fixed run is untouched.
  const auto ps = vsclab::load_study(o.tunes[0].tuned_file, vsclab::make_builtin_catalog());
  for (const auto& rc : ps.study.runs) {
    if (rc.name == "flat") {
      EXPECT_EQ(std::get<double>(rc.controller.effective.at("V.values.1")), best[0]);
      EXPECT_EQ(std::get<double>(rc.controller.effective.at("V.values.2")), best[1]);
      EXPECT_EQ(rc.controller.schedules.at("V").values, best);
    }
    if (rc.name == "fixed") {
      EXPECT_EQ(std::get<double>(rc.controller.effective.at("V")), 2.0);
    }
  }
  fs::remove_all(d);
}

}  // namespace

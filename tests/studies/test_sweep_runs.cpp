// Sweeps run: results independent of the thread count, resuming an interrupted study (in
// process and through the CLI with SIGINT), the run records, the statistics, and the progress
// line.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cli_support.h"
#include "sweep_test_support.h"
#include "vsclab/studies/case_record.h"
#include "vsclab/studies/journal.h"
#include "vsclab/studies/progress.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"
#include "vsclab/studies/sweep_table.h"

namespace vsclab_test {
namespace {

namespace fs = std::filesystem;
using namespace vsclab;

/// The result files of a study folder that must not depend on how it was computed.
const std::vector<std::string> kResultFiles = {
    "sweep_robust.csv", "sweep_robust.json", "summary.json", "report.md",       "vsc2.csv",
    "vsc2.json",        "smc1.csv",          "smc1.json",    "figures/map.dat", "figures/box.dat"};

void expect_same_results(const fs::path& a, const fs::path& b) {
  for (const auto& f : kResultFiles) {
    ASSERT_TRUE(fs::exists(a / f)) << (a / f);
    ASSERT_TRUE(fs::exists(b / f)) << (b / f);
    EXPECT_TRUE(slurp(a / f) == slurp(b / f)) << f << " differs between " << a << " and " << b;
  }
}

/// Runs the study and stops it (as a SIGINT would) once `after` runs have completed.
/// The study run until `after` runs are done, then cancelled. With ensembles the cases of the
/// group that completes the count are kept too (they are computed together), so exact counts
/// need `ensemble = false`.
StudyOutcome run_interrupted(const PreparedStudy& ps, const fs::path& out, std::size_t after,
                             int threads, bool ensemble = true) {
  std::atomic<bool> cancel{false};
  RunOptions o = options(threads);
  o.ensemble = ensemble;
  o.cancel = &cancel;
  o.on_run_done = [&](std::size_t done) {
    if (done == after) cancel = true;
  };
  return run_study(ps, out, o);
}

std::size_t journal_lines(const fs::path& out) {
  std::size_t n = 0;
  if (!fs::is_directory(out / "journal")) return 0;
  for (const auto& e : fs::directory_iterator(out / "journal")) {
    std::ifstream in(e.path());
    std::string line;
    while (std::getline(in, line)) ++n;
  }
  return n;
}

TEST(SweepRun, SameBytesWhateverTheThreadCount) {
  const fs::path d = sweep_scratch("threads");
  const PreparedStudy ps = load_mc(sweep_study());
  const StudyOutcome one = run_study(ps, d / "one", options(1));
  const StudyOutcome three = run_study(ps, d / "three", options(3));
  ASSERT_TRUE(one.all_ok());
  ASSERT_FALSE(one.interrupted);
  EXPECT_EQ(one.computed, 32u);
  EXPECT_EQ(three.computed, 32u);
  expect_same_results(d / "one", d / "three");
  // The table has a row per case with its values and metrics.
  const std::string table = slurp(d / "one" / "sweep_robust.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 31);
  EXPECT_EQ(table.rfind("case,base,draw,plant.v_max_m_s,plant.kc0_N_per_m,", 0), 0u)
      << table.substr(0, 200);
  // Signal-less cases write no per-run files and are not under "runs" in summary.json.
  EXPECT_FALSE(fs::exists(d / "one" / "robust_000.csv"));
  EXPECT_FALSE(fs::exists(d / "one" / "robust_000.json"));
  EXPECT_EQ(slurp(d / "one" / "summary.json").find("\"robust_000\""), std::string::npos);
  fs::remove_all(d);
}

TEST(SweepRun, InterruptedThenRerunCompletesTheSameFiles) {
  const fs::path d = sweep_scratch("resume");
  const PreparedStudy ps = load_mc(sweep_study());
  ASSERT_TRUE(run_study(ps, d / "reference", options(2)).all_ok());

  const StudyOutcome cut = run_interrupted(ps, d / "out", 9, 2);
  ASSERT_TRUE(cut.interrupted);
  EXPECT_GE(cut.computed, 9u);
  EXPECT_LT(cut.computed, 32u);
  EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
  EXPECT_FALSE(fs::exists(d / "out" / "report.md"));
  EXPECT_FALSE(fs::exists(d / "out" / "sweep_robust.csv"));
  EXPECT_EQ(journal_lines(d / "out"), cut.computed);

  const StudyOutcome rest = run_study(ps, d / "out", options(2));
  ASSERT_FALSE(rest.interrupted);
  EXPECT_EQ(rest.resumed, cut.computed);
  EXPECT_EQ(rest.computed, 32u - cut.computed);
  expect_same_results(d / "reference", d / "out");

  // A complete folder is not resumed: a new run of the study recomputes everything.
  const StudyOutcome again = run_study(ps, d / "out", options(2));
  EXPECT_EQ(again.resumed, 0u);
  EXPECT_EQ(again.computed, 32u);
  expect_same_results(d / "reference", d / "out");
  fs::remove_all(d);
}

TEST(SweepRun, ResumeSkipsOnlyRunsWithTheSameConfigurationAndIgnoresACutLine) {
  const fs::path d = sweep_scratch("resume_changed");
  const PreparedStudy ps = load_mc(sweep_study());
  const StudyOutcome cut = run_interrupted(ps, d / "out", 6, 1, /*ensemble=*/false);
  ASSERT_TRUE(cut.interrupted);
  ASSERT_EQ(cut.computed, 6u);

  // A journal line cut short by a kill is skipped, not misread.
  {
    std::ofstream j(d / "out" / "journal" / "runs-0.jsonl", std::ios::app);
    j << "{\"index\": 7, \"run\": \"robust_005\", \"fingerprint\": \"00";
  }
  std::size_t skipped = 0;
  EXPECT_EQ(Journal::read(d / "out" / "journal", &skipped).size(), 6u);
  EXPECT_EQ(skipped, 1u);

  // The same study with another reference: no record matches its fingerprints.
  const PreparedStudy changed = load_mc(sweep_study(), {"all.reference=99.0"});
  const StudyOutcome fresh = run_study(changed, d / "out", options(2));
  EXPECT_EQ(fresh.resumed, 0u);
  EXPECT_EQ(fresh.computed, 32u);

  // --fresh ignores a journal.
  ASSERT_TRUE(run_interrupted(ps, d / "out2", 4, 1).interrupted);
  RunOptions o3 = options(2);
  o3.fresh = true;
  const StudyOutcome f = run_study(ps, d / "out2", o3);
  EXPECT_EQ(f.resumed, 0u);
  EXPECT_EQ(f.computed, 32u);
  fs::remove_all(d);
}

TEST(SweepJournal, ARecordAppendedAfterACutLineIsKept) {
  const fs::path d = sweep_scratch("journal");
  {
    std::ofstream j(d / "runs-0.jsonl", std::ios::binary);
    j << "{\"index\": 3, \"run\": \"robust_0";  // a kill in the middle of a line
  }
  CaseRecord r;
  r.index = 4;
  r.run = "robust_004";
  r.fingerprint = fingerprint_of("y");
  {
    Journal j(d, 0);
    j.append(format_case_record(r));
  }
  std::size_t skipped = 0;
  const auto records = Journal::read(d, &skipped);
  EXPECT_EQ(skipped, 1u);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records.begin()->second.run, "robust_004");
  fs::remove_all(d);
}

TEST(CaseRecord, RoundTripIsExact) {
  CaseRecord r;
  r.index = 17;
  r.run = "robust_017";
  r.fingerprint = fingerprint_of("x");
  r.wall_time_s = 0.1 + 0.2;
  r.result.ok = false;
  r.result.reason = "t = 0.1 s: plant state 2 is not finite, \"quoted\"\n";
  r.result.t_stop_s = 0.1;
  r.result.steps = 1234567890123;
  Metrics& m = r.result.metrics;
  m.max_abs_error = 1.0 / 3.0;
  m.rms_error = std::nextafter(1.0, 2.0);
  m.reaching_time_s = std::numeric_limits<double>::quiet_NaN();
  m.command_peak = std::numeric_limits<double>::infinity();
  m.min_output = -std::numeric_limits<double>::infinity();
  m.mean_output = -0.0;
  m.std_output = 5e-324;
  // Plant metrics in the plant's order, with values that only an exact round trip keeps.
  m.plant_names = {"mean_force", "min_force", "contact_loss_events", "std_force"};
  m.plant_values = {-0.0, -std::numeric_limits<double>::infinity(), 3.0, 5e-324};
  m.aux_names = {"speed_kmh", "span_position_m"};
  m.aux_at_max = {350.0, 12.5};
  m.exceedances.push_back({1.0, 1.5, 1.25, 2.0 / 7.0, {300.0, 1.0 / 9.0}});
  m.profile.push_back({0.0, 0.5, 0.25, 1e-300, 3e-17, {1.0, 2.0}});
  r.series["y"] = {{0.0, 100.0}, {1e-4, 100.0 + 1e-13}};
  const std::string line = format_case_record(r);
  ASSERT_EQ(line.back(), '\n');
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);
  const auto back = parse_case_record(line);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->index, r.index);
  EXPECT_EQ(back->run, r.run);
  EXPECT_EQ(back->fingerprint, r.fingerprint);
  EXPECT_EQ(back->result.reason, r.result.reason);
  EXPECT_EQ(back->result.steps, r.result.steps);
  EXPECT_FALSE(back->result.ok);
  auto bits = [](double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  for (const auto& info : metric_infos())
    EXPECT_EQ(bits(back->result.metrics.*info.member), bits(m.*info.member)) << info.name;
  EXPECT_EQ(back->result.metrics.plant_names, m.plant_names);
  ASSERT_EQ(back->result.metrics.plant_values.size(), m.plant_values.size());
  for (std::size_t k = 0; k < m.plant_values.size(); ++k)
    EXPECT_EQ(bits(back->result.metrics.plant_values[k]), bits(m.plant_values[k]))
        << m.plant_names[k];
  EXPECT_EQ(back->result.metrics.aux_names, m.aux_names);
  EXPECT_EQ(back->result.metrics.aux_at_max, m.aux_at_max);
  ASSERT_EQ(back->result.metrics.exceedances.size(), 1u);
  EXPECT_EQ(back->result.metrics.exceedances[0].peak_abs_error, 2.0 / 7.0);
  EXPECT_EQ(back->result.metrics.exceedances[0].aux_at_peak, m.exceedances[0].aux_at_peak);
  ASSERT_EQ(back->result.metrics.profile.size(), 1u);
  EXPECT_EQ(back->result.metrics.profile[0].rms_error, 3e-17);
  EXPECT_EQ(back->series.at("y"), r.series.at("y"));
  EXPECT_EQ(format_case_record(*back), line);
  EXPECT_FALSE(parse_case_record(line.substr(0, line.size() / 2)).has_value());
  EXPECT_FALSE(parse_case_record("{}").has_value());
}

TEST(SweepStats, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v = {1.0, 2.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.05), 1.15);
  EXPECT_DOUBLE_EQ(quantile(v, 0.95), 3.85);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile({7.0}, 0.3), 7.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(SweepStats, PerBaseStatisticsMatchTheTable) {
  const fs::path d = sweep_scratch("stats");
  const PreparedStudy ps = load_mc(sweep_study());
  const StudyOutcome o = run_study(ps, d, options(2));
  const SweepConfig& sc = ps.study.sweeps[0];
  const auto stats = sweep_stats(ps, o, sc, {"max_abs_error"});
  ASSERT_EQ(stats.size(), 2u);
  for (std::size_t b = 0; b < 2; ++b) {
    std::vector<double> v;
    for (std::size_t c = 0; c < sc.runs.size(); ++c)
      if (sc.case_base[c] == b && o.runs[sc.runs[c]].result.ok)
        v.push_back(o.runs[sc.runs[c]].result.metrics.max_abs_error);
    std::sort(v.begin(), v.end());
    const MetricStats& s = stats[b].metrics[0];
    EXPECT_EQ(stats[b].cases, 15u);
    EXPECT_EQ(stats[b].failures, 15u - v.size());
    ASSERT_EQ(s.n, v.size());
    EXPECT_EQ(s.worst, v.back());
    EXPECT_DOUBLE_EQ(s.median, quantile(v, 0.5));
    double sum = 0.0;
    for (double x : v) sum += x;
    EXPECT_DOUBLE_EQ(s.mean, sum / static_cast<double>(v.size()));
    // quantile() itself against hand-computed values: QuantilesInterpolateBetweenOrderStatistics.
    EXPECT_DOUBLE_EQ(s.p5, quantile(v, 0.05));
    EXPECT_DOUBLE_EQ(s.p95, quantile(v, 0.95));
    EXPECT_LT(s.p5, s.median);
    EXPECT_LT(s.median, s.p95);
  }
  // The 2-VSC regulates far more tightly than the first-order SMC here: the statistics say so.
  EXPECT_LT(stats[0].metrics[0].p95, stats[1].metrics[0].p5);
  fs::remove_all(d);
}

TEST(SweepStats, TheWorstCaseFollowsWhichWayTheMetricImproves) {
  const fs::path d = sweep_scratch("worst");
  const PreparedStudy ps = load_mc(sweep_study());
  const StudyOutcome o = run_study(ps, d, options(2));
  const SweepConfig& sc = ps.study.sweeps[0];
  // rms_error: lower is better; the pantograph's min_force: higher; its mean_force: neither.
  const auto stats = sweep_stats(ps, o, sc, {"rms_error", "min_force", "mean_force"});
  ASSERT_EQ(stats.size(), 2u);
  for (std::size_t b = 0; b < 2; ++b) {
    std::vector<std::pair<double, std::string>> rms, fmin;  // (value, case), in case order
    for (std::size_t c = 0; c < sc.runs.size(); ++c) {
      const RunOutcome& r = o.runs[sc.runs[c]];
      if (sc.case_base[c] != b || !r.result.ok) continue;
      rms.emplace_back(r.result.metrics.rms_error, r.name);
      fmin.emplace_back(r.result.metrics.value("min_force"), r.name);
    }
    ASSERT_GE(rms.size(), 2u);
    const auto larger = [](const auto& x, const auto& y) { return x.first < y.first; };
    const auto largest_rms = *std::max_element(rms.begin(), rms.end(), larger);
    const auto smallest_min = *std::min_element(fmin.begin(), fmin.end(), larger);
    const MetricStats& r = stats[b].metrics[0];
    const MetricStats& f = stats[b].metrics[1];
    const MetricStats& m = stats[b].metrics[2];
    EXPECT_EQ(r.better, Better::Lower);
    EXPECT_EQ(r.worst, largest_rms.first);
    EXPECT_EQ(r.worst_case, largest_rms.second);
    EXPECT_EQ(f.better, Better::Higher);
    EXPECT_EQ(f.worst, smallest_min.first);  // the lowest contact force is the worst
    EXPECT_EQ(f.worst_case, smallest_min.second);
    EXPECT_LT(f.worst, f.median);
    EXPECT_EQ(m.better, Better::Neither);
    EXPECT_TRUE(std::isnan(m.worst));
    EXPECT_EQ(m.worst_case, "");
    EXPECT_EQ(m.n, rms.size());  // the other statistics are there
  }
  // The tables: the plant's metrics after the generic ones, the directions in the JSON.
  const std::string csv = slurp(d / "sweep_robust.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",eval_samples,mean_force,std_force,min_force,max_force,stat_min_force,"
                        "stat_max_force,contact_loss_fraction,contact_loss_events,reason"),
            std::string::npos)
      << header;
  const auto j = nlohmann::json::parse(slurp(d / "sweep_robust.json"));
  EXPECT_EQ(j["statistics"][0]["metrics"]["rms_error"]["better"], "lower");
  fs::remove_all(d);
}

TEST(SweepProgress, ALineWithCountRateAndEtaOnlyWhenEnabled) {
  const fs::path d = sweep_scratch("progress");
  {
    std::FILE* f = std::fopen((d / "on.txt").c_str(), "w");
    Progress p(true, "robust", 10, 2, f);
    for (int i = 0; i < 3; ++i) p.step(i == 1);
    p.finish();
    std::fclose(f);
  }
  {
    std::FILE* f = std::fopen((d / "off.txt").c_str(), "w");
    Progress p(false, "robust", 10, 0, f);
    p.step(false);
    p.finish();
    std::fclose(f);
  }
  const std::string on = slurp(d / "on.txt");
  EXPECT_NE(on.find("robust: 3/10 runs"), std::string::npos) << on;  // the first step draws at once
  EXPECT_NE(on.find("robust: 5/10 runs (50 %)"), std::string::npos)
      << on;  // finish() draws the final state
  EXPECT_NE(on.find("runs/s"), std::string::npos) << on;
  EXPECT_NE(on.find("ETA"), std::string::npos) << on;
  EXPECT_NE(on.find("1 failed"), std::string::npos) << on;
  EXPECT_NE(on.find("(2 resumed)"), std::string::npos) << on;
  EXPECT_NE(on.find("\r"), std::string::npos) << "the line is redrawn in place";
  EXPECT_TRUE(slurp(d / "off.txt").empty());
  fs::remove_all(d);
}

// ---------------------------------------------------------------------------------------------
TEST(SweepCli, HelpNamesTheSweepOptions) {
  std::string out;
  EXPECT_EQ(run_cli("sweep --help", &out), 0);
  for (const char* o : {"--threads", "--fresh", "--quiet", "--set", "--out"})
    EXPECT_NE(out.find(o), std::string::npos) << o << "\n" << out;
}

TEST(SweepCli, SigintThenRerunGivesTheTableOfAnUninterruptedRun) {
  const fs::path d = sweep_scratch("cli_sigint");
  std::ofstream(d / "mc.toml") << sweep_study(2.0);
  ASSERT_EQ(run_cli("sweep " + (d / "mc.toml").string() + " --out " + (d / "reference").string() +
                    " --no-plots --quiet -j 2"),
            0);

  const fs::path out = d / "out";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen((d / "stderr.txt").c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    execl(VSCLAB_CLI, VSCLAB_CLI, "sweep", (d / "mc.toml").c_str(), "--out", out.c_str(),
          "--no-plots", "--quiet", "-j", "2", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (journal_lines(out) < 6 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 0) GTEST_SKIP() << "the sweep finished before the signal arrived";
  ASSERT_EQ(WEXITSTATUS(status), 130) << slurp(d / "stderr.txt");
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "sweep_robust.csv"));
  const std::size_t recorded = journal_lines(out);
  EXPECT_GE(recorded, 6u);
  EXPECT_LT(recorded, 32u);

  std::string text;
  ASSERT_EQ(
      run_cli("sweep " + (d / "mc.toml").string() + " --out " + out.string() + " --no-plots -j 2",
              &text),
      0)
      << text;
  EXPECT_NE(text.find("resumed " + std::to_string(recorded) + " run(s)"), std::string::npos)
      << text;
  for (const char* f :
       {"sweep_robust.csv", "sweep_robust.json", "report.md", "vsc2.csv", "smc1.json"})
    EXPECT_TRUE(slurp(d / "reference" / f) == slurp(out / f)) << f;
  // summary.json names the study file the same way in both: compare it too.
  EXPECT_TRUE(slurp(d / "reference" / "summary.json") == slurp(out / "summary.json"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace vsclab_test

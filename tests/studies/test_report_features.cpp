// The report features of a study in one short study (data/report_features.toml): a convergence
// table against a reference run, with its figure; a sweep that selects its best case; a run
// whose controller state diverges before the evaluation window, so that its metrics have no
// samples; a sweep case that diverges in the actuator's state; sweep tables whose string values
// are quoted. The full accuracy and comparison studies check the same features with their own
// numbers; this study runs in a fraction of a second, so CI's sanitizer stage runs it in their
// place (docs/development.md).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vsclab/studies/builtin.h"
#include "vsclab/studies/outcome.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ReportFeatures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ =
        fs::temp_directory_path() / ("vsclab_test_report_features_" + std::to_string(::getpid()));
    fs::remove_all(out_);
    study_ = new PreparedStudy(
        load_study(fs::path(VSCLAB_SOURCE_DIR) / "tests/studies/data/report_features.toml",
                   builtin_catalog()));
    outcome_ = new StudyOutcome(
        run_study(*study_, out_, {.plots = false, .quiet = true, .report_predictions = {}}));
  }
  static void TearDownTestSuite() {
    delete outcome_;
    delete study_;
    fs::remove_all(out_);
  }
  static const RunResult& result(const std::string& name) {
    for (const auto& r : outcome_->runs)
      if (r.name == name) return r.result;
    throw std::runtime_error("no run " + name);
  }
  static const SweepConfig& sweep(const std::string& name) {
    for (const auto& s : study_->study.sweeps)
      if (s.name == name) return s;
    throw std::runtime_error("no sweep " + name);
  }
  static inline fs::path out_;
  static inline PreparedStudy* study_ = nullptr;
  static inline StudyOutcome* outcome_ = nullptr;
};

TEST_F(ReportFeatures, ConvergenceAgainstTheReference) {
  const std::string report = read(out_ / "report.md");
  EXPECT_NE(report.find("Reference: run `open_loop_ref` (h = 2.5e-05 s); `y` compared at the "
                        "times both record."),
            std::string::npos)
      << report;
  for (const char* run : {"open_loop_euler_000", "open_loop_euler_001", "open_loop_euler_002"})
    EXPECT_NE(report.find(std::string("| ") + run + " | euler | "), std::string::npos) << run;
  // The section holds the three rows, none failed, and Euler's first order in h in the order
  // column of max |Δy| of the two finer rows (1.002 and 1.001 when this test was written).
  const std::size_t from = report.find("Reference: run"), to = report.find("## Sweep", from);
  ASSERT_NE(to, std::string::npos);
  const std::string section = report.substr(from, to - from);
  EXPECT_EQ(section.find("failed"), std::string::npos) << section;
  int first_order = 0;
  for (std::size_t at = section.find(" | 1.00"); at != std::string::npos;
       at = section.find(" | 1.00", at + 1))
    ++first_order;
  EXPECT_EQ(first_order, 2) << section;
  const std::string gp = read(out_ / "figures" / "open_loop_euler.gp");
  EXPECT_NE(gp.find("max |y - reference|"), std::string::npos) << gp;
}

TEST_F(ReportFeatures, TheSweepSelectsItsSmallestCase) {
  const SweepConfig& sc = sweep("vsc2_V");
  const std::string best = best_case(*study_, *outcome_, sc);
  const double e0 = result("vsc2_V_000").metrics.max_abs_error;
  const double e1 = result("vsc2_V_001").metrics.max_abs_error;
  ASSERT_NE(e0, e1);
  EXPECT_EQ(best, e0 < e1 ? "vsc2_V_000" : "vsc2_V_001");
  EXPECT_NE(
      read(out_ / "report.md").find("Selected by the smallest max_abs_error: **" + best + "**"),
      std::string::npos);
  const auto summary = nlohmann::json::parse(read(out_ / "summary.json"));
  bool found = false;
  for (const auto& s : summary.at("sweeps"))
    if (s.at("name") == "vsc2_V") {
      found = true;
      EXPECT_EQ(s.at("best"), best) << s.dump();
    }
  EXPECT_TRUE(found);
}

TEST_F(ReportFeatures, AFailureBeforeTheWindowLeavesNoSamples) {
  const RunResult& r = result("hgo_diverges_000");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("controller (hgo_vsc) state e_hat"), std::string::npos) << r.reason;
  EXPECT_EQ(r.metrics.eval_samples, 0.0);
  EXPECT_TRUE(std::isnan(r.metrics.max_abs_error));
  EXPECT_TRUE(std::isnan(r.metrics.rms_error));
}

TEST_F(ReportFeatures, AFailureInTheActuatorIsNamed) {
  const RunResult& r = result("vsc2_wire_euler_000");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("actuator (second_order) state"), std::string::npos) << r.reason;
  EXPECT_TRUE(result("vsc2_wire").ok) << result("vsc2_wire").reason;
}

TEST_F(ReportFeatures, StringValuesAreQuotedInTheSweepTable) {
  const std::string csv = read(out_ / "sweep_vsc2_wire_euler.csv");
  EXPECT_NE(csv.find(",\"\"\"euler\"\"\","), std::string::npos) << csv;
}

}  // namespace
}  // namespace vsclab

// Accuracy versus integration step (studies/accuracy.toml): the observed orders the theory
// predicts — open loop: euler 1, midpoint 2, rk4 4 (above the round-off floor); the 2-VSC's band
// on Test 1's chain second order in h, the first-order SMC's band first order, and the 2-VSC's
// band on Test 2's chain levelling off at a floor set by the actuator.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "vsclab/studies/builtin.h"
#include "vsclab/studies/report.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;

class Accuracy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      const fs::path out =
          fs::temp_directory_path() / ("vsclab_accuracy_" + std::to_string(::getpid()));
      study_ = new PreparedStudy(
          load_study(fs::path(VSCLAB_SOURCE_DIR) / "studies" / "accuracy.toml", builtin_catalog()));
      outcome_ = new StudyOutcome(run_study(*study_, out, {.plots = false, .quiet = true}));
      fs::remove_all(out);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  static void TearDownTestSuite() {
    delete study_;
    delete outcome_;
  }
  void SetUp() override { ASSERT_TRUE(error_.empty()) << error_; }

  /// The rows of the convergence table of sweep `name`.
  static std::vector<ConvergenceRow> rows(const std::string& sweep) {
    for (const auto& c : study_->study.report.convergence)
      if (c.sweep == sweep) return convergence_rows(*study_, *outcome_, c);
    throw std::runtime_error("no convergence table for " + sweep);
  }
  /// Observed order of `value` between rows i and i + 1.
  template <class F>
  static double order(const std::vector<ConvergenceRow>& r, std::size_t i, F value) {
    return std::log(value(r[i]) / value(r[i + 1])) / std::log(r[i].step_s / r[i + 1].step_s);
  }
  static PreparedStudy* study_;
  static StudyOutcome* outcome_;
  static std::string error_;
};
PreparedStudy* Accuracy::study_ = nullptr;
StudyOutcome* Accuracy::outcome_ = nullptr;
std::string Accuracy::error_;

const auto kDiff = [](const ConvergenceRow& w) { return w.max_diff; };
const auto kBand = [](const ConvergenceRow& w) { return w.metric; };

TEST_F(Accuracy, LadderIsTheOneTheIssueAsksFor) {
  const auto r = rows("open_loop_rk4");
  ASSERT_EQ(r.size(), 9u);
  EXPECT_DOUBLE_EQ(r[2].step_s, 4e-4);
  EXPECT_DOUBLE_EQ(r.back().step_s, 6.25e-6);
  for (std::size_t i = 0; i + 1 < r.size(); ++i)
    EXPECT_DOUBLE_EQ(r[i].step_s, 2.0 * r[i + 1].step_s);
  EXPECT_EQ(r[0].compared, 1251u);  // every 1.6 ms over 2 s, t = 0 included
}

TEST_F(Accuracy, OpenLoopOrdersOfTheSteppers) {
  const auto euler = rows("open_loop_euler"), midpoint = rows("open_loop_midpoint"),
             rk4 = rows("open_loop_rk4");
  for (std::size_t i = 0; i + 1 < euler.size(); ++i)
    EXPECT_NEAR(order(euler, i, kDiff), 1.0, 0.1) << i;
  // midpoint: from h = 8e-4 (at 1.6e-3, h |λ_max| ≈ 1.06 is not yet asymptotic: 2.39) down to
  // where round-off starts (≈ 1e-10 N).
  for (std::size_t i = 1; i + 1 < 7; ++i) EXPECT_NEAR(order(midpoint, i, kDiff), 2.0, 0.2) << i;
  // rk4 reaches the round-off floor (about 1e-10 N of contact force) below h = 2e-4.
  EXPECT_NEAR(order(rk4, 0, kDiff), 4.0, 0.5);
  EXPECT_NEAR(order(rk4, 1, kDiff), 4.0, 0.5);
  EXPECT_LT(rk4.back().max_diff, 1e-9);
}

TEST_F(Accuracy, TwoVscBandIsSecondOrderWithTheIdealActuator) {
  const auto r = rows("vsc2_t1_rk4");
  for (std::size_t i = 2; i + 1 < r.size(); ++i)
    EXPECT_NEAR(order(r, i, kBand), 2.0, 0.3) << r[i].run;
}

TEST_F(Accuracy, FirstOrderSmcBandIsFirstOrder) {
  const auto r = rows("smc1_t1_rk4");
  for (std::size_t i = 2; i + 1 < r.size(); ++i)
    EXPECT_NEAR(order(r, i, kBand), 1.0, 0.2) << r[i].run;
}

TEST_F(Accuracy, TwoVscBandOnTheWireActuatorLevelsOff) {
  const auto r = rows("vsc2_t2_rk4");
  const double floor = r.back().metric;
  EXPECT_GT(floor, 0.3);                // set by the actuator, not by h
  EXPECT_GT(floor, 0.9 * r[4].metric);  // 16x smaller h than row 4 (1e-4 s): < 10 % less band
  EXPECT_LT(std::fabs(order(r, 7, kBand)), 0.1);  // the last halving changes almost nothing
}

}  // namespace
}  // namespace vsclab

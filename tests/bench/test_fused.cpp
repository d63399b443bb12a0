// The framework's Test 2 (studies/paper.toml, run "test2") and the hand-fused loop of
// bench/fused_test2.cpp give the same contact force and the same state at every step of the
// full 10 s run, to 1e-9 relative: the fused loop is a valid baseline for the abstraction cost.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "fused_test2.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/study.h"

namespace vsclab::bench {
namespace {

/// Keeps the columns it is asked for, every row.
class ColumnSink final : public SignalSink {
 public:
  explicit ColumnSink(std::vector<std::string> wanted)
      : wanted_(std::move(wanted)), values_(wanted_.size()) {}
  void begin(const std::vector<std::string>& columns) override {
    for (const auto& w : wanted_) {
      const auto it = std::find(columns.begin(), columns.end(), w);
      if (it == columns.end()) throw std::invalid_argument("no column " + w);
      index_.push_back(static_cast<std::size_t>(it - columns.begin()));
    }
  }
  void row(ConstSpan v) override {
    for (std::size_t i = 0; i < index_.size(); ++i) values_[i].push_back(v[index_[i]]);
  }
  void end() override {}
  const std::vector<double>& column(std::size_t i) const { return values_[i]; }

 private:
  std::vector<std::string> wanted_;
  std::vector<std::size_t> index_;
  std::vector<std::vector<double>> values_;
};

const std::filesystem::path kPaper =
    std::filesystem::path(VSCLAB_SOURCE_DIR) / "studies" / "paper.toml";

const Simulator& find_run(const PreparedStudy& ps, const std::string& name) {
  for (std::size_t i = 0; i < ps.study.runs.size(); ++i)
    if (ps.study.runs[i].name == name) return ps.simulators[i];
  throw std::out_of_range(name);
}

bool close(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); }

TEST(FusedTest2, SameContactForceAndStateAsTheFrameworkAtEveryStep) {
  const PreparedStudy ps =
      load_study(kPaper, builtin_catalog(), {"test2.decimation=1", "test2.record_states=true"});
  const Simulator& sim = find_run(ps, "test2");
  const std::vector<std::string> states = {
      "plant.x_c",   "plant.xdot_c", "plant.x2",       "plant.xdot2", "plant.x3",
      "plant.xdot3", "actuator.f",   "actuator.f_dot", "filter1.x0",  "filter2.x0"};
  std::vector<std::string> columns = {"t", "y"};
  columns.insert(columns.end(), states.begin(), states.end());
  ColumnSink sink(columns);
  const RunResult r = sim.run(&sink);
  ASSERT_TRUE(r.ok) << r.reason;

  const FusedTrace fused = fused_test2_trace(fused_config(sim), /*with_states=*/true);
  const std::vector<double>& t = sink.column(0);
  const std::vector<double>& y = sink.column(1);
  ASSERT_EQ(y.size(), static_cast<std::size_t>(sim.num_steps()) + 1);  // every step, t = 0 … 10 s
  ASSERT_EQ(fused.force_N.size(), y.size());
  ASSERT_EQ(fused.x.size(), y.size());

  std::size_t force_mismatches = 0, state_mismatches = 0, bitwise_differences = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    ASSERT_EQ(fused.t_s[k], t[k]) << "step " << k;
    worst = std::max(worst, std::fabs(fused.force_N[k] - y[k]) / std::max(1.0, std::fabs(y[k])));
    if (fused.force_N[k] != y[k]) ++bitwise_differences;
    if (!close(fused.force_N[k], y[k]) && force_mismatches++ < 5)
      ADD_FAILURE() << "contact force at step " << k << " (t = " << t[k] << " s): fused "
                    << fused.force_N[k] << ", framework " << y[k];
    for (std::size_t i = 0; i < states.size(); ++i)
      if (!close(fused.x[k][i], sink.column(2 + i)[k]) && state_mismatches++ < 5)
        ADD_FAILURE() << states[i] << " at step " << k << ": fused " << fused.x[k][i]
                      << ", framework " << sink.column(2 + i)[k];
  }
  EXPECT_EQ(force_mismatches, 0u);
  EXPECT_EQ(state_mismatches, 0u);
  RecordProperty("max_relative_difference", std::to_string(worst));
  RecordProperty("bitwise_different_steps", std::to_string(bitwise_differences));
  std::cout << "max relative difference of the contact force: " << worst
            << "; steps not bitwise equal: " << bitwise_differences << " of " << y.size() << "\n";
  // The run is a real regulation run, not a trivial one: the force reaches the reference.
  EXPECT_NEAR(fused.force_N.back(), 100.0, 2.0);
}

TEST(FusedTest2, FinalStateEqualsTheTracedOne) {
  const PreparedStudy ps = load_study(kPaper, builtin_catalog());
  const FusedTest2Config c = fused_config(find_run(ps, "test2"));
  const FusedFinal f = fused_test2_final(c);
  const FusedTrace tr = fused_test2_trace(c, true);
  EXPECT_EQ(f.steps + 1, static_cast<std::int64_t>(tr.force_N.size()));
  EXPECT_EQ(f.force_N, tr.force_N.back());
  EXPECT_EQ(f.x, tr.x.back());
}

TEST(FusedTest2, WithMetricsGivesTheFrameworksMetrics) {
  // The fair baseline computes the framework's metrics: every scalar metric of the run (generic
  // and the pantograph's) equal to 1e-12 relative (the trajectories are bit-identical, and the
  // same accumulator is fed the same samples).
  const PreparedStudy ps = load_study(kPaper, builtin_catalog());
  const Simulator& sim = find_run(ps, "test2");
  const RunResult r = sim.run();
  ASSERT_TRUE(r.ok) << r.reason;
  const Metrics m = fused_test2_metrics(fused_config(sim));
  std::size_t compared = 0;
  for (const MetricDescription& d : sim.metric_descriptions()) {
    const double a = r.metrics.value(d.name), b = m.value(d.name);
    if (std::isnan(a) && std::isnan(b)) continue;  // e.g. "never reached"
    EXPECT_NEAR(b, a, 1e-12 * std::max(1.0, std::fabs(a))) << d.name;
    ++compared;
  }
  EXPECT_GE(compared, metric_infos().size());
  EXPECT_GT(r.metrics.max_abs_error, 0.0);  // a real run
}

TEST(FusedTest2, StartsAtThePantographEquilibrium) {
  const PreparedStudy ps = load_study(kPaper, builtin_catalog());
  const Simulator& sim = find_run(ps, "test2");
  std::vector<double> z(6);
  sim.loop().plant->initial_state(z);
  const FusedState x = fused_initial_state(fused_config(sim));
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(x[i], z[i], 1e-15 * std::max(1.0, std::fabs(z[i]))) << "state " << i;
  // λ(0) = F at the equilibrium with no wire force (k3 = 0).
  const double lambda0 = PantographParams{}.k1_N_per_m * (x[2] - x[0]);
  EXPECT_NEAR(lambda0, PantographParams{}.preload_N, 1e-9);
}

TEST(FusedTest2, RejectsOtherLoops) {
  const PreparedStudy ps = load_study(kPaper, builtin_catalog(), {"test2.stepper=euler"});
  EXPECT_THROW(fused_config(find_run(ps, "test1")),
               std::invalid_argument);  // ideal actuator, one filter
  EXPECT_THROW(fused_config(find_run(ps, "test3")), std::invalid_argument);      // noisy sensor
  EXPECT_THROW(fused_config(find_run(ps, "literal19")), std::invalid_argument);  // no integrator
  EXPECT_THROW(fused_config(find_run(ps, "test2")), std::invalid_argument);      // euler
}

}  // namespace
}  // namespace vsclab::bench

// Simulator: configuration errors (sizes, missing components, sample periods, the time grid),
// recording (decimation, runs without a sink) and failed runs (exploding or non-finite states).
// Suites are named simulator* so that `ctest -R simulator` selects them.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim_support.h"
#include "simulator_test_support.h"
#include "vsclab/controllers/pi.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/error.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/filters/integrator.h"
#include "vsclab/core/simulator.h"

namespace vsclab {
namespace {

// ---------------------------------------------------------------------------------------------
// Configuration errors

/// One input, two outputs.
class TwoOut final : public Filter {
 public:
  TwoOut() : Filter("two_out", 1, 1, 2, false) {}

 private:
  void do_derivatives(double, ConstSpan x, ConstSpan u, Span dx) const override {
    dx[0] = u[0] - x[0];
  }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = y[1] = x[0]; }
};

/// Two inputs, one output.
class TwoIn final : public Filter {
 public:
  TwoIn() : Filter("two_in", 0, 2, 1, true) {}

 private:
  void do_derivatives(double, ConstSpan, ConstSpan, Span) const override {}
  void do_output(double, ConstSpan, ConstSpan u, Span y) const override { y[0] = u[0] + u[1]; }
};

TEST(simulatorConfig, SizeMismatchNamesTheBlocks) {
  {
    ClosedLoop loop = msd_loop({}, passive(0.0));
    loop.filters.push_back(std::make_shared<TwoOut>());
    const std::string m =
        config_error_message([&] { Simulator(std::move(loop), settings(1.0, 1e-3)); });
    EXPECT_TRUE(has(m, "ideal_gain")) << m;
    EXPECT_TRUE(has(m, "filter 1 (two_out)")) << m;
    EXPECT_TRUE(has(m, "2 output")) << m;
  }
  {
    ClosedLoop loop = msd_loop({}, passive(0.0));
    loop.filters.push_back(std::make_shared<FirstOrderLag>());
    loop.filters.push_back(std::make_shared<TwoIn>());
    const std::string m =
        config_error_message([&] { Simulator(std::move(loop), settings(1.0, 1e-3)); });
    EXPECT_TRUE(has(m, "filter 2 (two_in) has 2 input(s)")) << m;
    EXPECT_TRUE(has(m, "filter 1 (first_order_lag)")) << m;
  }
  {
    // A matching MIMO pair in the middle of the chain is fine.
    ClosedLoop loop = msd_loop({}, passive(1.0));
    loop.filters.push_back(std::make_shared<TwoOut>());
    loop.filters.push_back(std::make_shared<TwoIn>());
    const MemorySink out = run_ok(Simulator(std::move(loop), settings(0.1, 1e-3)));
    EXPECT_NO_THROW(out.index("filter1_0"));
    EXPECT_NO_THROW(out.index("filter1_1"));
    EXPECT_NEAR(out.column("actuator").back(), 2.0 * (1.0 - std::exp(-0.1)), 1e-9);
  }
}

TEST(simulatorConfig, MissingComponentsAreRefused) {
  ClosedLoop loop = msd_loop({}, passive(0.0));
  loop.plant = nullptr;
  EXPECT_THROW(Simulator(loop, settings(1.0, 1e-3)), ConfigError);
  loop = msd_loop({}, passive(0.0));
  loop.actuator = nullptr;
  EXPECT_THROW(Simulator(loop, settings(1.0, 1e-3)), ConfigError);
  loop = msd_loop({}, nullptr);
  EXPECT_THROW(Simulator(loop, settings(1.0, 1e-3)), ConfigError);
  loop = msd_loop({}, passive(0.0));
  loop.filters.push_back(nullptr);
  EXPECT_THROW(Simulator(loop, settings(1.0, 1e-3)), ConfigError);
}

TEST(simulatorConfig, ControllerPeriodMustBeAMultipleOfTheStep) {
  ClosedLoop loop = msd_loop({}, passive(0.0));
  loop.controller_slot.sample_period_s = 1.5e-3;
  try {
    Simulator sim(loop, settings(1.0, 1e-3));
    FAIL() << "period 1.5 h accepted";
  } catch (const ParamError& e) {
    EXPECT_TRUE(has(e.what(), "sample_period_s")) << e.what();
    EXPECT_TRUE(has(e.what(), "multiple")) << e.what();
  }
  loop.controller_slot.sample_period_s = 0.5e-3;  // shorter than the step
  EXPECT_THROW(Simulator(loop, settings(1.0, 1e-3)), ParamError);
  loop.controller_slot.sample_period_s = -1e-3;
  EXPECT_THROW(Simulator(loop, settings(1.0, 1e-3)), ParamError);
  loop.controller_slot.sample_period_s =
      3e-3;  // an exact multiple, even though 3e-3 / 1e-3 is not exactly 3
  EXPECT_NO_THROW(Simulator(loop, settings(1.0, 1e-3)));
}

TEST(simulatorConfig, SensorPeriodsMustBeMultiplesOfTheStep) {
  ClosedLoop loop = msd_loop({}, passive(0.0));
  loop.sensor = Sensor({.sample_period_s = {2.5e-3}});
  EXPECT_TRUE(has(config_error_message([&] { Simulator(loop, settings(1.0, 1e-3)); }),
                  "sensor: sample_period_s"));
  loop.sensor = Sensor({.noise_period_s = {1.2e-3}});
  EXPECT_TRUE(has(config_error_message([&] { Simulator(loop, settings(1.0, 1e-3)); }),
                  "sensor: noise_period_s"));
}

TEST(simulatorConfig, TimeGridIsChecked) {
  const ClosedLoop loop = msd_loop({}, passive(0.0));
  auto message = [&](const RunSettings& s) {
    return config_error_message([&] { Simulator(loop, s); });
  };
  RunSettings s = settings(1.0, 1e-3);
  s.t_eval_start_s = 1.0;  // must be < t_end
  EXPECT_TRUE(has(message(s), "t_eval_start_s")) << message(s);
  s.t_eval_start_s = -0.1;  // must be >= t0
  EXPECT_TRUE(has(message(s), "t_eval_start_s")) << message(s);
  s = settings(1.0, 1e-3);
  s.t0_s = 1.0;
  EXPECT_TRUE(has(message(s), "t_end_s")) << message(s);
  s = settings(1.00005, 1e-4);  // 10000.5 steps
  EXPECT_TRUE(has(message(s), "step_s")) << message(s);
  s = settings(1.0, 0.0);
  EXPECT_TRUE(has(message(s), "step_s")) << message(s);
  s = settings(1.0, 1e-3, "rk5");
  EXPECT_TRUE(has(message(s), "did you mean \"rk4\"")) << message(s);
  s = settings(1.0, 1e-3);
  s.decimation = 0;
  EXPECT_TRUE(has(message(s), "decimation")) << message(s);
}

// ---------------------------------------------------------------------------------------------
// Recording

TEST(simulatorRecord, DecimationKeepsEveryNthAndTheLastRow) {
  RunSettings s = settings(0.1, 1e-3);
  s.decimation = 7;
  const MemorySink out = run_ok(Simulator(msd_loop({.x0_m = 1.0}, passive(0.0)), s));
  ASSERT_EQ(out.rows.size(), 16u);  // k = 0, 7, …, 98, and k = 100
  for (std::size_t i = 0; i + 1 < out.rows.size(); ++i)
    EXPECT_EQ(out.rows[i][0], static_cast<double>(7 * i) * 1e-3);
  EXPECT_EQ(out.rows.back()[0], 100 * 1e-3);
  // The decimated rows are the same numbers as the full recording.
  const MemorySink full =
      run_ok(Simulator(msd_loop({.x0_m = 1.0}, passive(0.0)), settings(0.1, 1e-3)));
  EXPECT_EQ(out.rows[3], full.rows[21]);
  EXPECT_EQ(out.rows.back(), full.rows.back());
}

TEST(simulatorRecord, RunWithoutSinkGivesTheSameMetrics) {
  // With exceedances and an error profile too, so that every list of the metrics has entries.
  RunSettings rs = settings(1.0, 1e-3);
  rs.exceed_band = 0.05;
  rs.profile_window_s = 0.1;
  const Simulator sim(msd_loop({.x0_m = 1.0}, passive(0.0)), rs);
  MemorySink sink;
  const RunResult a = sim.run(&sink), b = sim.run();
  ASSERT_FALSE(sink.rows.empty());
  for (const RunResult* r : {&a, &b}) {
    EXPECT_TRUE(r->ok) << r->reason;
    EXPECT_EQ(r->steps, 1000);
    EXPECT_EQ(r->t_stop_s, 1.0);
  }
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (const MetricDescription& m : sim.metric_descriptions())
    EXPECT_EQ(bits(a.metrics.value(m.name)), bits(b.metrics.value(m.name))) << m.name;
  ASSERT_FALSE(a.metrics.exceedances.empty());
  ASSERT_EQ(a.metrics.exceedances.size(), b.metrics.exceedances.size());
  for (std::size_t i = 0; i < a.metrics.exceedances.size(); ++i) {
    const Exceedance &x = a.metrics.exceedances[i], &y = b.metrics.exceedances[i];
    EXPECT_EQ(bits(x.t_start_s), bits(y.t_start_s)) << i;
    EXPECT_EQ(bits(x.t_end_s), bits(y.t_end_s)) << i;
    EXPECT_EQ(bits(x.t_peak_s), bits(y.t_peak_s)) << i;
    EXPECT_EQ(bits(x.peak_abs_error), bits(y.peak_abs_error)) << i;
  }
  ASSERT_EQ(a.metrics.profile.size(), 10u);
  ASSERT_EQ(a.metrics.profile.size(), b.metrics.profile.size());
  for (std::size_t i = 0; i < a.metrics.profile.size(); ++i) {
    EXPECT_EQ(bits(a.metrics.profile[i].max_abs_error), bits(b.metrics.profile[i].max_abs_error));
    EXPECT_EQ(bits(a.metrics.profile[i].rms_error), bits(b.metrics.profile[i].rms_error));
  }
}

// ---------------------------------------------------------------------------------------------
// Failed runs

/// m x'' − c x' + k x = u: negative damping, growth e^{ζ ω_n t} (here e^{t}).
class AntiDamped final : public Plant {
 public:
  AntiDamped() : Plant("anti_damped", 2, 1, 1, false) {}
  std::vector<std::string> state_names() const override { return {"x", "v"}; }

 private:
  void do_derivatives(double, ConstSpan x, ConstSpan u, Span dx) const override {
    dx[0] = x[1];
    dx[1] = u[0] + 2.0 * x[1] - 100.0 * x[0];
  }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = x[0]; }
  void do_initial_state(Span x0) const override { x0[0] = 1.0, x0[1] = 0.0; }
};

/// Derivatives become NaN from t = 0.5 s.
class NanAtHalf final : public Plant {
 public:
  NanAtHalf() : Plant("nan_at_half", 1, 1, 1, false) {}
  std::vector<std::string> state_names() const override { return {"q"}; }

 private:
  void do_derivatives(double t, ConstSpan, ConstSpan, Span dx) const override {
    dx[0] = t >= 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
  }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = x[0]; }
};

void expect_finite_metrics(const Metrics& m) {
  for (const auto& info : metric_infos()) {
    // NaN means "never" and "no chattering".
    if (std::string_view(info.name) == "reaching_time_s") continue;
    if (std::string_view(info.name) == "chatter_frequency_hz") continue;
    EXPECT_TRUE(std::isfinite(m.*info.member)) << info.name << " = " << m.*info.member;
  }
}

TEST(simulatorFailure, ExplodingStateStopsTheRun) {
  ClosedLoop loop;
  loop.plant = std::make_shared<AntiDamped>();
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = passive(0.0);
  RunSettings s = settings(10.0, 1e-3);
  s.divergence_limit = 100.0;
  s.record_states = true;
  const Simulator sim(std::move(loop), s);
  MemorySink sink;
  const RunResult r = sim.run(&sink);
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(has(r.reason, "plant (anti_damped) state v"))
      << r.reason;  // v ≈ ω_n x grows past the limit first
  EXPECT_TRUE(has(r.reason, "divergence_limit")) << r.reason;
  EXPECT_TRUE(has(r.reason, fmt::format("t = {} s", r.t_stop_s))) << r.reason;
  // |v| ≈ 10 e^{t}: the limit 100 is crossed near t = ln 10 ≈ 2.3 s (within one oscillation
  // period).
  EXPECT_GT(r.t_stop_s, 1.5);
  EXPECT_LT(r.t_stop_s, 3.5);
  EXPECT_LT(r.steps, sim.num_steps());
  // The sink was closed and holds every state up to the failing step, all within the limit.
  EXPECT_EQ(sink.ends, 1);
  EXPECT_EQ(sink.rows.size(), static_cast<std::size_t>(r.steps));
  for (const auto& row : sink.rows) EXPECT_LE(std::fabs(row[sink.index("plant.v")]), 100.0);
  // Metrics cover what was simulated.
  expect_finite_metrics(r.metrics);
  EXPECT_EQ(r.metrics.eval_samples, static_cast<double>(r.steps));
  EXPECT_GT(r.metrics.max_abs_error, 1.0);
}

TEST(simulatorFailure, NonFiniteStateStopsTheRun) {
  ClosedLoop loop;
  loop.plant = std::make_shared<NanAtHalf>();
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = passive(0.0);
  const RunResult r = Simulator(std::move(loop), settings(1.0, 1e-3)).run();
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(has(r.reason, "plant (nan_at_half) state q")) << r.reason;
  EXPECT_TRUE(has(r.reason, "nan")) << r.reason;
  // The RK4 step from 0.499 s evaluates f at 0.499 + 0.001 s, which rounds to 0.5 or just below:
  // the NaN appears in that step or the next.
  EXPECT_NEAR(r.t_stop_s, 0.5, 1.01e-3);
  expect_finite_metrics(r.metrics);
  EXPECT_NEAR(r.metrics.max_output, r.t_stop_s - 1e-3, 1e-9);  // q = t up to the last good sample
}

TEST(simulatorFailure, ExplodingFilterIsNamed) {
  ClosedLoop loop = msd_loop({}, passive(1.0));
  loop.filters.push_back(std::make_shared<FirstOrderLag>());
  loop.filters.push_back(std::make_shared<Integrator>(IntegratorParams{.gain = 1e12}));
  const RunResult r = Simulator(std::move(loop), settings(1.0, 1e-3)).run();
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(has(r.reason, "filter 2 (integrator) state x0")) << r.reason;
  expect_finite_metrics(r.metrics);
}

TEST(simulatorFailure, HugePiGainDiverges) {
  // kp = 1e8 on the MSD sampled every 1 ms: ω h ≈ 10, the sampled loop is violently unstable.
  RunSettings s = settings(2.0, 1e-3);
  s.reference = 1.0;
  const RunResult r =
      Simulator(msd_loop({}, std::make_shared<Pi>(PiParams{.kp = 1e8, .ki = 0.0})), s).run();
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(has(r.reason, "plant (mass_spring_damper) state")) << r.reason;
  EXPECT_LT(r.t_stop_s, 2.0);
  expect_finite_metrics(r.metrics);
}

}  // namespace
}  // namespace vsclab

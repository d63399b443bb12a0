// Simulator: accuracy against closed-form solutions, orders of the steppers, sampling and
// holds, PI loops, configuration errors, failed runs, determinism and metrics.
// Suites are named simulator* so that `ctest -R simulator` selects them.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "sim_support.h"
#include "vsclab/controllers/passive.h"
#include "vsclab/controllers/pi.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/error.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/filters/integrator.h"
#include "vsclab/core/simulator.h"
#include "vsclab/plants/mass_spring_damper.h"

namespace vsclab {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

/// Closed-form response of m x'' + c x' + k x = F (underdamped) from (x0, v0).
struct MsdExact {
  double m, c, k, F, x0, v0;
  double xs() const { return F / k; }
  double sigma() const { return c / (2 * m); }
  double wn2() const { return k / m; }
  double wd() const { return std::sqrt(wn2() - sigma() * sigma()); }
  double x(double t) const {
    const double y0 = x0 - xs(), s = sigma(), w = wd();
    return xs() + std::exp(-s * t) * (y0 * std::cos(w * t) + (v0 + s * y0) / w * std::sin(w * t));
  }
  double v(double t) const {
    const double y0 = x0 - xs(), s = sigma(), w = wd();
    return std::exp(-s * t) * (v0 * std::cos(w * t) - (s * v0 + wn2() * y0) / w * std::sin(w * t));
  }
};

ClosedLoop msd_loop(const MassSpringDamperParams& p, std::shared_ptr<const Controller> c) {
  ClosedLoop loop;
  loop.plant = std::make_shared<MassSpringDamper>(p);
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::move(c);
  return loop;
}

std::shared_ptr<const Controller> passive(double u0) {
  return std::make_shared<Passive>(PassiveParams{.u0 = u0});
}

// ---------------------------------------------------------------------------------------------
// Accuracy against closed-form solutions

TEST(simulatorMsd, SignalNames) {
  Simulator sim(msd_loop({}, passive(0.0)), settings(1.0, 1e-3));
  EXPECT_EQ(
      sim.signal_names(),
      (std::vector<std::string>{"t", "reference_0", "reference_1", "y_measured_0", "y_measured_1",
                                "y_0", "y_1", "command", "actuator", "plant_input"}));
  EXPECT_EQ(sim.num_states(), 2);
  EXPECT_EQ(sim.num_steps(), 1000);

  ClosedLoop loop = msd_loop({}, passive(0.0));
  loop.filters.push_back(std::make_shared<FirstOrderLag>());
  RunSettings s = settings(1.0, 1e-3);
  s.record_states = true;
  Simulator with_states(std::move(loop), s);
  EXPECT_EQ(
      with_states.signal_names(),
      (std::vector<std::string>{"t", "reference_0", "reference_1", "y_measured_0", "y_measured_1",
                                "y_0", "y_1", "command", "filter1", "actuator", "plant_input",
                                "plant.x", "plant.v", "filter1.x0"}));
  EXPECT_EQ(with_states.num_states(), 3);
}

TEST(simulatorRecording, RecordStatesAlsoRecordsTheControllerMemory) {
  // The PI's memory is its integral term: after the sample at t_k it holds
  // ki · Σ_{j<=k} T err_j (no clamping with these limits), which the row of t_k records.
  const PiParams pp{.kp = 2.0, .ki = 30.0};
  RunSettings s = settings(0.5, 1e-3);
  s.reference = 0.1;
  s.record_states = true;
  const MemorySink out = run_ok(Simulator(msd_loop({}, std::make_shared<Pi>(pp)), s));
  ASSERT_EQ(out.columns.back(), "memory.integral");
  const auto y_m = out.column("y_measured_0"), integral = out.column("memory.integral");
  double expected = 0.0;
  for (std::size_t k = 0; k < y_m.size(); ++k) {
    expected += pp.ki * 1e-3 * (s.reference - y_m[k]);
    EXPECT_NEAR(integral[k], expected, 1e-12 * std::max(1.0, std::fabs(expected))) << "row " << k;
  }
  EXPECT_GT(std::fabs(integral.back()), 1e-3);  // the integral did move
  s.record_states = false;
  const MemorySink without = run_ok(Simulator(msd_loop({}, std::make_shared<Pi>(pp)), s));
  EXPECT_EQ(std::count(without.columns.begin(), without.columns.end(), "memory.integral"), 0);
}

TEST(simulatorMsd, FreeResponseMatchesClosedForm) {
  // m = 1, c = 2, k = 100: ω_n = 10 rad/s, ζ = 0.1.
  const MassSpringDamperParams p{.x0_m = 1.0};
  RunSettings s = settings(2.0, 1e-3);
  s.record_states = true;
  const MemorySink out = run_ok(Simulator(msd_loop(p, passive(0.0)), s));
  ASSERT_EQ(out.rows.size(), 2001u);
  const MsdExact ex{1.0, 2.0, 100.0, 0.0, 1.0, 0.0};
  const auto t = out.column("t"), y = out.column("y_0"), v = out.column("plant.v");
  double worst = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t[k], static_cast<double>(k) * 1e-3);
    worst = std::max({worst, std::fabs(y[k] - ex.x(t[k])), std::fabs(v[k] - ex.v(t[k])) / 10.0});
  }
  // RK4 phase error per step ≈ (ω h)^5 / 120 ≈ 8e-13; over 2000 steps ≈ 2e-9 of the unit amplitude.
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(worst, 0.0);  // it is a numerical solution: not bit-equal to the formula
}

TEST(simulatorMsd, ForcedResponseMatchesClosedForm) {
  const double F = 5.0;  // static deflection F/k = 0.05 m
  const MemorySink out = run_ok(Simulator(msd_loop({}, passive(F)), settings(2.0, 1e-3)));
  const MsdExact ex{1.0, 2.0, 100.0, F, 0.0, 0.0};
  const auto t = out.column("t"), y = out.column("y_0");
  double worst = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) worst = std::max(worst, std::fabs(y[k] - ex.x(t[k])));
  // As above, scaled by the amplitude F/k = 0.05.
  EXPECT_LT(worst, 1e-8 * 0.05);
  // The open-loop chain: constant command through the ideal gain, no saturation, exact sensor.
  for (const auto& r : out.rows) {
    EXPECT_EQ(r[out.index("command")], F);
    EXPECT_EQ(r[out.index("actuator")], F);
    EXPECT_EQ(r[out.index("plant_input")], F);
    EXPECT_EQ(r[out.index("y_measured_0")], r[out.index("y_0")]);
    EXPECT_EQ(r[out.index("reference_0")], 0.0);
  }
}

TEST(simulatorMsd, DisturbanceAddsToTheInput) {
  // u + d = 3 + 2 gives the same motion as u = 5.
  const MemorySink a =
      run_ok(Simulator(msd_loop({.disturbance_N = 2.0}, passive(3.0)), settings(1.0, 1e-3)));
  const MsdExact ex{1.0, 2.0, 100.0, 5.0, 0.0, 0.0};
  const auto t = a.column("t"), y = a.column("y_0");
  for (std::size_t k = 0; k < t.size(); ++k) ASSERT_NEAR(y[k], ex.x(t[k]), 5e-10) << t[k];
  EXPECT_EQ(a.column("plant_input").back(),
            3.0);  // the disturbance is not part of the applied input
}

TEST(simulatorMsd, NonZeroStartTime) {
  RunSettings s = settings(1.5, 1e-3);
  s.t0_s = 1.0;
  s.t_eval_start_s = 1.0;
  const MemorySink out = run_ok(Simulator(msd_loop({.x0_m = 1.0}, passive(0.0)), s));
  ASSERT_EQ(out.rows.size(), 501u);
  EXPECT_EQ(out.rows.front()[0], 1.0);
  EXPECT_DOUBLE_EQ(out.rows.back()[0], 1.5);
  // The plant is autonomous: the response is the one from t = 0, shifted.
  const MsdExact ex{1.0, 2.0, 100.0, 0.0, 1.0, 0.0};
  EXPECT_NEAR(out.rows.back()[out.index("y_0")], ex.x(0.5), 1e-9);
}

TEST(simulatorMsd, FilterChainStepResponse) {
  // Constant command 1 through a lag τ = 0.1 s: filter1 = 1 − e^{−t/τ}.
  ClosedLoop loop = msd_loop({}, passive(1.0));
  loop.filters.push_back(std::make_shared<FirstOrderLag>());
  const MemorySink out = run_ok(Simulator(std::move(loop), settings(0.5, 1e-3)));
  const auto t = out.column("t"), f = out.column("filter1"), a = out.column("actuator");
  for (std::size_t k = 0; k < t.size(); ++k) {
    // RK4 on a decay with h/τ = 0.01: relative error per step ≈ 1e-12; < 1e-9 over the run.
    ASSERT_NEAR(f[k], 1.0 - std::exp(-t[k] / 0.1), 1e-9) << t[k];
    ASSERT_EQ(a[k], f[k]);  // ideal gain 1 on the filter output
  }
}

// ---------------------------------------------------------------------------------------------
// Orders of accuracy

/// Error of (x, v/ω_n) at t_end for the free MSD response (x0 = 1) with the given stepper.
double end_error(const std::string& stepper, double h) {
  RunSettings s = settings(1.0, h, stepper);
  s.record_states = true;
  const MemorySink out = run_ok(Simulator(msd_loop({.x0_m = 1.0}, passive(0.0)), s));
  const MsdExact ex{1.0, 2.0, 100.0, 0.0, 1.0, 0.0};
  const auto& last = out.rows.back();
  EXPECT_DOUBLE_EQ(last[0], 1.0);
  const double ex_ = last[out.index("plant.x")] - ex.x(1.0);
  const double ev = (last[out.index("plant.v")] - ex.v(1.0)) / 10.0;
  return std::hypot(ex_, ev);
}

double observed_order(const std::string& stepper, double h) {
  const double e1 = end_error(stepper, h), e2 = end_error(stepper, h / 2);
  ::testing::Test::RecordProperty(stepper + "_error_h", fmt::format("{}", e1));
  ::testing::Test::RecordProperty(stepper + "_error_h2", fmt::format("{}", e2));
  return std::log2(e1 / e2);
}

// The error of the whole state (x, v/ω_n) is used, not of x alone, so that the leading error
// term cannot vanish at t_end. ω_n h ≤ 0.2 keeps the next term of the error expansion within a
// few per cent, and the errors (≥ 1e-6) are far above round-off.
TEST(simulatorOrder, Rk4IsFourthOrder) { EXPECT_NEAR(observed_order("rk4", 0.02), 4.0, 0.3); }
TEST(simulatorOrder, MidpointIsSecondOrder) {
  EXPECT_NEAR(observed_order("midpoint", 2e-3), 2.0, 0.2);
}
TEST(simulatorOrder, EulerIsFirstOrder) { EXPECT_NEAR(observed_order("euler", 1e-3), 1.0, 0.15); }

TEST(simulatorOrder, HigherOrderIsMoreAccurateAtTheSameStep) {
  const double h = 5e-3;
  const double e_euler = end_error("euler", h), e_mid = end_error("midpoint", h),
               e_rk4 = end_error("rk4", h);
  EXPECT_LT(e_mid, e_euler / 10);
  EXPECT_LT(e_rk4, e_mid / 10);
  EXPECT_GT(e_rk4, 1e-13);  // above round-off: the comparison means something
}

// ---------------------------------------------------------------------------------------------
// Sampling and holds

// A stiff, well-damped MSD under PI: m = 1, c = 20, k = 100; kp = 100, ki = 1000 gives the
// continuous characteristic polynomial s³ + 20 s² + 200 s + 1000 = (s + 10)(s² + 10 s + 100).
const MassSpringDamperParams kStiff{
    .mass_kg = 1.0, .damping_N_s_per_m = 20.0, .stiffness_N_per_m = 100.0};

TEST(simulatorZoh, CommandIsHeldBetweenControllerSamples) {
  const double h = 1e-3;
  const double kp = 100.0, ki = 1000.0, r = 0.01;
  ClosedLoop loop = msd_loop(kStiff, std::make_shared<Pi>(PiParams{.kp = kp, .ki = ki}));
  loop.controller_slot.sample_period_s = 10 * h;
  RunSettings s = settings(1.0, h);
  s.reference = r;
  const MemorySink out = run_ok(Simulator(std::move(loop), s));
  const auto u = out.column("command"), ym = out.column("y_measured_0"), y = out.column("y_0");
  ASSERT_EQ(u.size(), 1001u);
  int changes_at_samples = 0;
  double integral = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    ASSERT_EQ(ym[k], y[k]);  // exact sensor, sampled every step
    if (k % 10 != 0) {
      ASSERT_EQ(u[k], u[k - 1]) << "command changed between samples at step " << k;
    } else {
      // The PI law with the controller period T = 10 h (not the integration step).
      const double e = r - ym[k];
      ASSERT_NEAR(u[k], kp * e + integral, 1e-12) << "step " << k;
      integral += ki * (10 * h) * e;
      if (k > 0) changes_at_samples += u[k] != u[k - 1];
    }
  }
  // The plant moves, so the command changes at (nearly) every one of the 100 sample instants.
  EXPECT_GE(changes_at_samples, 95);
}

TEST(simulatorZoh, ControllerEveryStepByDefault) {
  const MemorySink out = run_ok(
      Simulator(msd_loop(kStiff, std::make_shared<Pi>(PiParams{.kp = 100.0, .ki = 1000.0})), [] {
        RunSettings s = settings(0.2, 1e-3);
        s.reference = 0.01;
        return s;
      }()));
  const auto u = out.column("command");
  int changes = 0;
  for (std::size_t k = 1; k < u.size(); ++k) changes += u[k] != u[k - 1];
  EXPECT_GE(changes, 195);
}

TEST(simulatorSensor, SamplePeriodHoldsTheMeasurement) {
  const double h = 1e-3;
  ClosedLoop loop = msd_loop({.x0_m = 1.0}, passive(0.0));
  loop.sensor = Sensor({.sample_period_s = {5 * h}});
  const MemorySink out = run_ok(Simulator(std::move(loop), settings(0.5, h)));
  const auto ym = out.column("y_measured_0"), y = out.column("y_0");
  for (std::size_t k = 0; k < y.size(); ++k) {
    ASSERT_EQ(ym[k], y[k - k % 5]) << "step " << k;
    if (k % 5 == 0 && k > 0) {
      EXPECT_NE(ym[k], ym[k - 1]) << "step " << k;
    }
  }
}

TEST(simulatorSensor, NoisePeriodHoldsTheNoise) {
  const double h = 1e-3;
  const Sensor sensor(
      {.noise = "uniform", .amplitude = {0.01}, .noise_period_s = {20 * h}, .seed = 4});
  ClosedLoop loop = msd_loop({.x0_m = 1.0}, passive(0.0));
  loop.sensor = sensor;
  const MemorySink out = run_ok(Simulator(std::move(loop), settings(0.5, h)));
  const auto ym = out.column("y_measured_0"), y = out.column("y_0");
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double expected = sensor.measure(0, k / 20, y[k]);  // noise j = floor(k h / (20 h))
    ASSERT_EQ(ym[k], expected) << "step " << k;
    // Measured every step (y moves) but with the noise held for 20 steps.
    if (k % 20 != 0) {
      EXPECT_NEAR(ym[k] - y[k], ym[k - 1] - y[k - 1], 1e-15);
    } else if (k > 0) {
      EXPECT_GT(std::fabs((ym[k] - y[k]) - (ym[k - 1] - y[k - 1])), 1e-12);
    }
  }
}

TEST(simulatorSensor, NoiseIndexFollowsTheMeasurementSamples) {
  const double h = 1e-3;
  const Sensor sensor(
      {.noise = "gaussian", .std_dev = {0.01}, .sample_period_s = {5 * h}, .seed = 9});
  ClosedLoop loop = msd_loop({.x0_m = 1.0}, passive(0.0));
  loop.sensor = sensor;
  const MemorySink out = run_ok(Simulator(std::move(loop), settings(0.2, h)));
  const auto ym = out.column("y_measured_0"), y = out.column("y_0");
  for (std::size_t k = 0; k < y.size(); ++k) {
    const std::size_t k0 = k - k % 5;
    const double expected = sensor.measure(0, k0 / 5, y[k0]);
    ASSERT_EQ(ym[k], expected) << "step " << k;
  }
}

// ---------------------------------------------------------------------------------------------
// PI loops

RunSettings pi_settings(double t_end, double r) {
  RunSettings s = settings(t_end, 1e-3);
  s.reference = r;
  return s;
}

TEST(simulatorPi, IntegralActionRemovesAConstantDisturbance) {
  MassSpringDamperParams p = kStiff;
  p.disturbance_N = 5.0;
  const double r = 0.02;
  RunResult res;
  const MemorySink pi =
      run_ok(Simulator(msd_loop(p, std::make_shared<Pi>(PiParams{.kp = 100.0, .ki = 1000.0})),
                       pi_settings(4.0, r)),
             &res);
  // Slowest closed-loop mode e^{−5t}: after 4 s the transient is ~ e^{−20} of the initial error.
  EXPECT_LT(std::fabs(pi.column("y_0").back() - r), 1e-3 * r);
  // The command settles at the force that balances spring and disturbance: k r − d.
  EXPECT_NEAR(pi.column("command").back(), 100.0 * r - 5.0, 1e-3);

  // Without integral action the steady-state error is (k r − d) / (k + kp) ≠ 0.
  const MemorySink p_only = run_ok(Simulator(
      msd_loop(p, std::make_shared<Pi>(PiParams{.kp = 100.0, .ki = 0.0})), pi_settings(4.0, r)));
  EXPECT_NEAR(p_only.column("y_0").back() - r, (5.0 - 100.0 * r) / (100.0 + 100.0), 1e-6)
      << "P-only steady state";
  EXPECT_GT(std::fabs(p_only.column("y_0").back() - r),
            100 * std::fabs(pi.column("y_0").back() - r));
}

TEST(simulatorPi, ClampingAntiWindupLimitsOvershoot) {
  // The reference needs u = k r = 1.5 in steady state, just inside the limit 1.6, but the
  // transient wants far more (kp r alone is 1.5): the command saturates for a long while.
  const double r = 0.015, limit = 1.6;
  auto run = [&](const std::string& aw) {
    const PiParams pp{
        .kp = 100.0, .ki = 1000.0, .u0 = 0.0, .u_min = -limit, .u_max = limit, .anti_windup = aw};
    return run_ok(Simulator(msd_loop(kStiff, std::make_shared<Pi>(pp)), pi_settings(6.0, r)));
  };
  const MemorySink clamp = run("clamping"), none = run("none");
  for (const MemorySink* out : {&clamp, &none}) {
    const auto u = out->column("command");
    EXPECT_LE(*std::max_element(u.begin(), u.end()), limit);
    EXPECT_GE(*std::min_element(u.begin(), u.end()), -limit);
    EXPECT_EQ(*std::max_element(u.begin(), u.end()), limit) << "the limit is reached";
    EXPECT_LT(std::fabs(out->column("y_0").back() - r), 1e-3 * r);
  }
  const auto yc = clamp.column("y_0"), yn = none.column("y_0");
  const double over_clamp = *std::max_element(yc.begin(), yc.end()) - r;
  const double over_none = *std::max_element(yn.begin(), yn.end()) - r;
  ::testing::Test::RecordProperty("overshoot_clamping", fmt::format("{}", over_clamp));
  ::testing::Test::RecordProperty("overshoot_none", fmt::format("{}", over_none));
  // Wind-up stores integral while saturated and releases it as overshoot.
  EXPECT_LT(over_clamp, 0.5 * over_none);
}

TEST(simulatorSaturation, AppliedInputIsClamped) {
  ClosedLoop loop = msd_loop({}, passive(1.0));
  loop.saturation = Saturation({.lower = -0.5, .upper = 0.5});
  RunResult res;
  const MemorySink out = run_ok(Simulator(std::move(loop), settings(5.0, 1e-3)), &res);
  for (const auto& r : out.rows) {
    ASSERT_EQ(r[out.index("actuator")], 1.0);
    ASSERT_EQ(r[out.index("plant_input")], 0.5);
  }
  EXPECT_EQ(res.metrics.saturation_fraction, 1.0);
  EXPECT_EQ(res.metrics.effort_peak, 0.5);
  EXPECT_EQ(res.metrics.command_peak, 1.0);
  EXPECT_NEAR(out.column("y_0").back(), 0.5 / 100.0,
              1e-4);  // static deflection of the clamped force
}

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
  const Simulator sim(msd_loop({.x0_m = 1.0}, passive(0.0)), settings(1.0, 1e-3));
  MemorySink sink;
  const RunResult a = sim.run(&sink), b = sim.run();
  EXPECT_EQ(a.metrics.rms_error, b.metrics.rms_error);
  EXPECT_EQ(a.steps, 1000);
  EXPECT_EQ(b.t_stop_s, 1.0);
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

// ---------------------------------------------------------------------------------------------
// Determinism

Simulator noisy_pi_simulator() {
  ClosedLoop loop = msd_loop(kStiff, std::make_shared<Pi>(PiParams{.kp = 100.0, .ki = 1000.0}));
  loop.sensor =
      Sensor({.noise = "gaussian", .std_dev = {1e-4}, .noise_period_s = {2e-3}, .seed = 12});
  loop.controller_slot.sample_period_s = 1e-3;
  loop.filters.push_back(std::make_shared<FirstOrderLag>(FirstOrderLagParams{.tau_s = 0.02}));
  RunSettings s = settings(2.0, 1e-4);
  s.reference = 0.01;
  s.record_states = true;
  return Simulator(std::move(loop), s);
}

TEST(simulatorDeterminism, TwoRunsAreBitIdentical) {
  const Simulator sim = noisy_pi_simulator();
  RunResult ra, rb;
  const MemorySink a = run_ok(sim, &ra), b = run_ok(sim, &rb);
  ASSERT_EQ(a.rows.size(), 20001u);
  EXPECT_TRUE(a.rows == b.rows);
  EXPECT_EQ(ra.metrics.rms_error, rb.metrics.rms_error);
  EXPECT_EQ(ra.metrics.command_tv_per_s, rb.metrics.command_tv_per_s);
  // The noise does reach the loop (otherwise this test would prove little).
  const auto ym = a.column("y_measured_0"), y = a.column("y_0");
  EXPECT_NE(ym[1234], y[1234]);
}

TEST(simulatorDeterminism, ConcurrentRunsAgreeWithASerialRun) {
  const Simulator sim = noisy_pi_simulator();
  const MemorySink serial = run_ok(sim);
  constexpr int kThreads = 3;
  std::vector<MemorySink> sinks(kThreads);
  std::vector<RunResult> results(kThreads);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i)
    threads.emplace_back([&, i] { results[i] = sim.run(&sinks[i]); });
  for (auto& t : threads) t.join();
  for (int i = 0; i < kThreads; ++i) {
    EXPECT_TRUE(results[i].ok) << results[i].reason;
    EXPECT_TRUE(sinks[i].rows == serial.rows) << "thread " << i;
  }
}

// ---------------------------------------------------------------------------------------------
// Metrics

TEST(simulatorMetrics, StaticEquilibrium) {
  const double F = 3.0, k = 100.0, r = 0.01;
  RunSettings s = settings(1.0, 1e-3);
  s.reference = r;
  RunResult res;
  const MemorySink out = run_ok(Simulator(msd_loop({.x0_m = F / k}, passive(F)), s), &res);
  const Metrics& m = res.metrics;
  // The plant sits at x = F/k up to the rounding of k·(F/k) ≈ 1e-16 N.
  EXPECT_NEAR(m.max_abs_error, F / k - r, 1e-12);
  EXPECT_NEAR(m.rms_error, F / k - r, 1e-12);
  EXPECT_NEAR(m.mean_output, F / k, 1e-12);
  EXPECT_LT(m.std_output, 1e-12);
  EXPECT_NEAR(m.min_output, F / k, 1e-12);
  EXPECT_NEAR(m.max_output, F / k, 1e-12);
  // The default surface is the error: sigma's metrics are the error's.
  EXPECT_EQ(m.max_abs_sigma, m.max_abs_error);
  EXPECT_NEAR(m.rms_sigma, m.rms_error, 1e-15);
  EXPECT_EQ(m.command_rms, F);
  EXPECT_EQ(m.command_peak, F);
  EXPECT_EQ(m.command_tv_per_s, 0.0);
  EXPECT_EQ(m.effort_rms, F);
  EXPECT_EQ(m.saturation_fraction, 0.0);
  EXPECT_TRUE(m.plant_names.empty());  // the mass-spring-damper declares no metric of its own
  EXPECT_EQ(m.eval_samples, 1001.0);
  EXPECT_DOUBLE_EQ(m.eval_duration_s, 1.0);
  // Default band 2 % of |r| = 2e-4 m; the error 0.02 m is never inside it.
  EXPECT_TRUE(std::isnan(m.reaching_time_s)) << m.reaching_time_s;

  s.reach_band = 0.05;  // always inside: reached at once
  EXPECT_EQ(Simulator(msd_loop({.x0_m = F / k}, passive(F)), s).run().metrics.reaching_time_s, 0.0);
}

TEST(simulatorMetrics, ReachingTimeIsTheLastEntryIntoTheBand) {
  // Step response of the lightly damped MSD (ζ = 0.1) towards r = F/k: it crosses the ±10 %
  // band several times before staying inside.
  const double F = 1.0, r = 0.01, band = 0.001, h = 1e-3;
  RunSettings s = settings(5.0, h);
  s.reference = r;
  s.reach_band = band;
  RunResult res;
  const MemorySink out = run_ok(Simulator(msd_loop({}, passive(F)), s), &res);
  const auto t = out.column("t"), y = out.column("y_0");
  std::size_t last_outside = 0;
  int entries = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    if (std::fabs(y[k] - r) > band) last_outside = k;
    if (k > 0 && std::fabs(y[k] - r) <= band && std::fabs(y[k - 1] - r) > band) ++entries;
  }
  ASSERT_GE(entries, 3)
      << "the response must enter the band repeatedly for this test to mean something";
  ASSERT_LT(last_outside + 1, y.size());
  EXPECT_EQ(res.metrics.reaching_time_s, t[last_outside + 1]);
  // Against the closed form on the same grid (the numerical error, ~1e-11, can move it by one
  // step at most if a sample sits right on the band edge).
  const MsdExact ex{1.0, 2.0, 100.0, F, 0.0, 0.0};
  std::size_t last_exact = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::fabs(ex.x(t[k]) - r) > band) last_exact = k;
  EXPECT_NEAR(res.metrics.reaching_time_s, t[last_exact + 1], 1.01 * h);
  // The envelope 1.005 · r · e^{−t} drops below the band at t ≈ 2.3 s.
  EXPECT_GT(res.metrics.reaching_time_s, 1.5);
  EXPECT_LT(res.metrics.reaching_time_s, 2.4);
}

TEST(simulatorMetrics, WindowedMetricsMatchTheRecordedSignals) {
  const double r = 0.01, t_eval = 0.3;
  RunSettings s = pi_settings(1.0, r);
  s.t_eval_start_s = t_eval;
  ClosedLoop loop = msd_loop(kStiff, std::make_shared<Pi>(PiParams{.kp = 100.0, .ki = 1000.0}));
  loop.controller_slot.sample_period_s = 5e-3;
  RunResult res;
  const MemorySink out = run_ok(Simulator(std::move(loop), s), &res);
  const auto t = out.column("t"), y = out.column("y_0"), u = out.column("command"),
             pin = out.column("plant_input");
  double max_e = 0, t_max = 0, sum_e2 = 0, sum_u2 = 0, tv = 0, sum_y = 0, peak_u = 0;
  std::size_t n = 0;
  for (std::size_t k = 300; k < t.size(); ++k) {  // t_k = k h ≥ 0.3 s
    const double e = y[k] - r;
    if (n == 0 || std::fabs(e) > max_e) max_e = std::fabs(e), t_max = t[k];
    sum_e2 += e * e, sum_u2 += u[k] * u[k], sum_y += y[k];
    peak_u = std::max(peak_u, std::fabs(u[k]));
    if (k > 300) tv += std::fabs(u[k] - u[k - 1]);
    ++n;
  }
  const Metrics& m = res.metrics;
  EXPECT_EQ(m.eval_samples, 701.0);
  EXPECT_NEAR(m.eval_duration_s, 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(m.max_abs_error, max_e);
  EXPECT_DOUBLE_EQ(m.t_max_abs_error_s, t_max);
  EXPECT_NEAR(m.rms_error, std::sqrt(sum_e2 / n), 1e-12 * r);
  EXPECT_NEAR(m.mean_output, sum_y / n, 1e-12 * r);
  EXPECT_NEAR(m.command_rms, std::sqrt(sum_u2 / n), 1e-12);
  EXPECT_DOUBLE_EQ(m.command_peak, peak_u);
  EXPECT_GT(tv, 0.0);
  EXPECT_NEAR(m.command_tv_per_s, tv / 0.7, 1e-9 * tv);
  EXPECT_DOUBLE_EQ(m.effort_peak, *std::max_element(pin.begin() + 300, pin.end()));
  // The window excludes the start: the error at t = 0 (|0 − r|) is larger than anything after 0.3
  // s.
  EXPECT_LT(m.max_abs_error, r);
}

TEST(simulatorMetrics, ExceedancesAndProfile) {
  // Free MSD response around r = 0: |x| > 0.5 in intervals around the first peaks only.
  RunSettings s = settings(2.0, 1e-3);
  s.exceed_band = 0.5;
  s.profile_window_s = 0.5;
  RunResult res;
  const MemorySink out = run_ok(Simulator(msd_loop({.x0_m = 1.0}, passive(0.0)), s), &res);
  const auto t = out.column("t"), y = out.column("y_0");
  // Count the intervals from the signal.
  int intervals = 0, above = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    const bool in = std::fabs(y[k]) > 0.5;
    above += in;
    if (in && (k == 0 || std::fabs(y[k - 1]) <= 0.5)) ++intervals;
  }
  ASSERT_GT(intervals, 1);
  ASSERT_EQ(res.metrics.exceedances.size(), static_cast<std::size_t>(intervals));
  EXPECT_NEAR(res.metrics.exceed_fraction, static_cast<double>(above) / y.size(), 1e-15);
  EXPECT_EQ(res.metrics.exceedances.front().t_start_s, 0.0);
  EXPECT_EQ(res.metrics.exceedances.front().peak_abs_error, 1.0);
  for (const auto& e : res.metrics.exceedances) {
    EXPECT_LE(e.t_start_s, e.t_peak_s);
    EXPECT_LE(e.t_peak_s, e.t_end_s);
    EXPECT_GT(e.peak_abs_error, 0.5);
  }
  // Four windows of 0.5 s covering [0, 2]; the maxima decay with the envelope e^{−t}.
  ASSERT_EQ(res.metrics.profile.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(res.metrics.profile[i].t_start_s, 0.5 * i, 1e-12);
    EXPECT_NEAR(res.metrics.profile[i].t_end_s, 0.5 * (i + 1), 1e-12);
    if (i > 0) {
      EXPECT_LT(res.metrics.profile[i].max_abs_error, res.metrics.profile[i - 1].max_abs_error);
    }
    EXPECT_LE(res.metrics.profile[i].max_abs_error, res.metrics.max_abs_error);
  }
  EXPECT_EQ(res.metrics.profile[0].max_abs_error, 1.0);
}

}  // namespace
}  // namespace vsclab

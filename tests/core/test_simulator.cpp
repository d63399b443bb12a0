// Simulator: accuracy against closed-form solutions, orders of the steppers, sampling and
// holds, and PI loops. Suites are named simulator* so that `ctest -R simulator` selects them
// (test_simulator_config.cpp, test_simulator_metrics.cpp: the others).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sim_support.h"
#include "simulator_test_support.h"
#include "vsclab/controllers/pi.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/simulator.h"

namespace vsclab {
namespace {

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

}  // namespace
}  // namespace vsclab

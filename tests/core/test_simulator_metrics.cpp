// Simulator: determinism (repeated and concurrent runs give the same bits) and the metrics
// (static equilibrium, reaching time, the evaluation window, exceedances and the profile).
// Suites are named simulator* so that `ctest -R simulator` selects them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "sim_support.h"
#include "simulator_test_support.h"
#include "vsclab/controllers/pi.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/simulator.h"

namespace vsclab {
namespace {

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

// The general loop (closed_loop.h): reference sources and their derivatives on a vector
// measurement, input and output disturbances, sliding surfaces, per-channel sensors, plant
// metrics, direct feedthrough, the reaching time's origin, and what the Simulator refuses.
// Suites are named loop* (`ctest -R loop`).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "sim_support.h"
#include "vsclab/controllers/first_order_smc.h"
#include "vsclab/controllers/passive.h"
#include "vsclab/controllers/pi.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/sources/constant_source.h"
#include "vsclab/core/surfaces/error_surface.h"
#include "vsclab/core/surfaces/linear_surface.h"
#include "vsclab/plants/double_integrator.h"
#include "vsclab/plants/mass_spring_damper.h"

namespace vsclab {
namespace {

/// r = a t² (ṙ = 2 a t, r̈ = 2 a): a source whose derivatives are known.
class Parabola final : public Source {
 public:
  explicit Parabola(double a) : Source("parabola", 2), a_(a) {}

 private:
  SourceValue do_evaluate(double t) const override { return {a_ * t * t, 2 * a_ * t, 2 * a_}; }
  double a_;
};

/// r = sin(ω t), value only (no derivative in closed form, as noise or a table).
class ValueOnly final : public Source {
 public:
  explicit ValueOnly(double w) : Source("value_only", 0), w_(w) {}

 private:
  SourceValue do_evaluate(double t) const override { return {std::sin(w_ * t), 0.0, 0.0}; }
  double w_;
};

std::shared_ptr<const Source> constant(double v) {
  return std::make_shared<ConstantSource>(ConstantSourceParams{.value = v});
}

ClosedLoop double_integrator_loop(std::shared_ptr<const Controller> c,
                                  std::vector<double> x0 = {1.0, -2.0}) {
  ClosedLoop loop;
  loop.plant = std::make_shared<DoubleIntegrator>(DoubleIntegratorParams{.x0 = std::move(x0)});
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::move(c);
  return loop;
}

std::shared_ptr<const Controller> smc(double K) {
  return std::make_shared<FirstOrderSmc>(FirstOrderSmcParams{.K = K, .phi = 0.0, .u0 = 0.0});
}

TEST(loopReference, OneSourceGivesTheChannelsItsDerivatives) {
  ClosedLoop loop = double_integrator_loop(std::make_shared<Passive>(PassiveParams{.u0 = 0.0}));
  loop.reference = {std::make_shared<Parabola>(0.5)};
  const MemorySink out = run_ok(Simulator(std::move(loop), settings(1.0, 1e-2)));
  const auto t = out.column("t"), r0 = out.column("reference_0"), r1 = out.column("reference_1");
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(r0[k], 0.5 * t[k] * t[k]);
    EXPECT_EQ(r1[k], t[k]);  // ṙ: the phase-variable form, y = (x, ẋ)
  }
}

TEST(loopReference, OneSourcePerChannelAndTheErrorOfTheTrackedChannel) {
  ClosedLoop loop =
      double_integrator_loop(std::make_shared<Passive>(PassiveParams{.u0 = 0.0}), {0.25, 0.0});
  loop.reference = {constant(1.0), constant(7.0)};
  RunResult res;
  const MemorySink out = run_ok(Simulator(std::move(loop), settings(1.0, 1e-2)), &res);
  EXPECT_EQ(out.column("reference_1").front(), 7.0);
  // No input: x1 stays 0.25; the metrics track channel 0, e = 0.25 − 1.
  EXPECT_DOUBLE_EQ(res.metrics.max_abs_error, 0.75);
  EXPECT_DOUBLE_EQ(res.metrics.mean_output, 0.25);
}

TEST(loopReference, ASourceWithoutDerivativesCannotFeedTwoChannels) {
  ClosedLoop loop = double_integrator_loop(smc(2.0));
  loop.reference = {std::make_shared<ValueOnly>(1.0)};
  const std::string m = config_error_message([&] { Simulator(loop, settings(1.0, 1e-3)); });
  EXPECT_TRUE(has(m, "gives 0 derivative(s)")) << m;
  EXPECT_TRUE(has(m, "one reference per channel")) << m;
  loop.reference = {std::make_shared<ValueOnly>(1.0), constant(0.0)};
  EXPECT_NO_THROW(Simulator(loop, settings(1.0, 1e-3)));
  loop.reference = {constant(0.0), constant(0.0), constant(0.0)};
  EXPECT_TRUE(has(config_error_message([&] { Simulator(loop, settings(1.0, 1e-3)); }),
                  "give one (for every channel) or 2"));
}

TEST(loopSurface, LinearSurfaceSlidesOnTheDoubleIntegrator) {
  // σ = 1.5 x1 + x2 with u = −2 sgn σ: reaching, then x1 decays as e^{−1.5 t}; the sampled relay
  // keeps |σ| within K h (first-order sliding accuracy).
  const double h = 1e-3;
  ClosedLoop loop = double_integrator_loop(smc(2.0));
  loop.surface = std::make_shared<LinearSurface>(LinearSurfaceParams{.c = {1.5, 1.0}});
  RunSettings s = settings(6.0, h);
  s.t_eval_start_s = 3.0;
  RunResult res;
  const MemorySink out = run_ok(Simulator(std::move(loop), s), &res);
  const auto t = out.column("t"), sigma = out.column("sigma"), x1 = out.column("y_0");
  const auto x2 = out.column("y_1");
  for (std::size_t k = 0; k < t.size(); ++k) ASSERT_EQ(sigma[k], 1.5 * x1[k] + x2[k]);
  EXPECT_LT(res.metrics.max_abs_sigma, 2.0 * 2.0 * h);
  EXPECT_GT(res.metrics.max_abs_sigma, 0.0);
  // On σ = 0: x1(t) = x1(t_r) e^{−1.5 (t − t_r)}.
  const std::size_t k3 = 3000, k6 = 6000;
  EXPECT_NEAR(x1[k6], x1[k3] * std::exp(-1.5 * 3.0), 0.01 * std::fabs(x1[k3]) + 4 * h);
  // σ̇ by differences of the recorded σ.
  double sd = 0.0;
  for (std::size_t k = k3 + 1; k <= k6; ++k)
    sd = std::max(sd, std::fabs(sigma[k] - sigma[k - 1]) / h);
  EXPECT_NEAR(res.metrics.max_abs_sigma_dot, sd, 1e-9 * sd);
}

TEST(loopSurface, ChecksAgainstTheMeasurementAndTheLaw) {
  ClosedLoop loop = double_integrator_loop(smc(2.0));
  loop.surface = std::make_shared<LinearSurface>(LinearSurfaceParams{.c = {1.5, 1.0, 0.2}});
  try {
    Simulator(loop, settings(1.0, 1e-3));
    FAIL() << "a 3-coefficient surface on a 2-output plant was accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.component(), "linear");
    EXPECT_EQ(e.key(), "c");
    EXPECT_TRUE(has(e.what(), "one coefficient per measured channel")) << e.what();
  }
  loop.surface = std::make_shared<ErrorSurface>(ErrorSurfaceParams{.channel = 2});
  EXPECT_THROW(Simulator(loop, settings(1.0, 1e-3)), ParamError);
  loop.surface = std::make_shared<ErrorSurface>(ErrorSurfaceParams{.channel = 1});
  EXPECT_NO_THROW(Simulator(loop, settings(1.0, 1e-3)));
  loop.controller = std::make_shared<Pi>();  // acts on the measurement: no surface
  EXPECT_TRUE(has(config_error_message([&] { Simulator(loop, settings(1.0, 1e-3)); }),
                  "acts on the measurement"));
}

TEST(loopDisturbance, InputDisturbanceIsAddedAfterTheSaturation) {
  // Mass-spring-damper at rest under u = 3 (saturated to 2) and d = 1: the static deflection is
  // (2 + 1)/k; the effort metrics see the applied 2, not the disturbance.
  const double k = 100.0;
  ClosedLoop loop;
  loop.plant = std::make_shared<MassSpringDamper>(MassSpringDamperParams{.x0_m = 3.0 / k});
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::make_shared<Passive>(PassiveParams{.u0 = 3.0});
  loop.saturation = Saturation({.upper = 2.0});
  loop.input_disturbance = {constant(1.0)};
  RunResult res;
  const MemorySink out = run_ok(Simulator(std::move(loop), settings(1.0, 1e-3)), &res);
  EXPECT_EQ(out.column("d_input").back(), 1.0);
  EXPECT_EQ(out.column("plant_input").back(), 2.0);
  EXPECT_NEAR(out.column("y_0").back(), 3.0 / k, 1e-12);
  EXPECT_EQ(res.metrics.effort_peak, 2.0);
}

TEST(loopDisturbance, OutputDisturbanceIsMeasuredButNotInTheMetrics) {
  ClosedLoop loop;
  loop.plant = std::make_shared<MassSpringDamper>(MassSpringDamperParams{.x0_m = 0.5});
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::make_shared<Passive>(PassiveParams{.u0 = 50.0});  // holds x = 0.5
  loop.output_disturbance = {std::make_shared<Parabola>(1.0)};
  RunResult res;
  const MemorySink out = run_ok(Simulator(std::move(loop), settings(1.0, 1e-3)), &res);
  const auto t = out.column("t"), y = out.column("y_0"), ym = out.column("y_measured_0");
  const auto d = out.column("d_output_0");
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(d[k], t[k] * t[k]);
    EXPECT_EQ(ym[k], y[k] + d[k]);
  }
  EXPECT_NEAR(res.metrics.max_output, 0.5, 1e-12);  // the true output
}

TEST(loopSensor, ChannelsHaveTheirOwnNoiseAndClock) {
  ClosedLoop loop = double_integrator_loop(std::make_shared<Passive>(PassiveParams{.u0 = 1.0}));
  loop.sensor =
      Sensor({.noise = "uniform", .amplitude = {0.0, 0.1}, .sample_period_s = {1e-3, 5e-3}});
  const MemorySink out = run_ok(Simulator(std::move(loop), settings(0.5, 1e-3)));
  const auto y0 = out.column("y_0"), y1 = out.column("y_1");
  const auto m0 = out.column("y_measured_0"), m1 = out.column("y_measured_1");
  double noise1 = 0.0;
  for (std::size_t k = 0; k < y0.size(); ++k) {
    EXPECT_EQ(m0[k], y0[k]);           // channel 0: no noise, every step
    const std::size_t k0 = k - k % 5;  // channel 1: held for 5 steps, with noise
    EXPECT_LE(std::fabs(m1[k] - y1[k0]), 0.1);
    noise1 = std::max(noise1, std::fabs(m1[k] - y1[k0]));
    if (k % 5 != 0) {
      EXPECT_EQ(m1[k], m1[k - 1]);
    }
  }
  EXPECT_GT(noise1, 0.05);
  ClosedLoop bad = double_integrator_loop(smc(1.0));
  bad.sensor = Sensor({.amplitude = {0.1, 0.1, 0.1}});
  try {
    Simulator(bad, settings(0.5, 1e-3));
    FAIL() << "three noise amplitudes for two channels were accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.component(), "sensor");
    EXPECT_EQ(e.key(), "amplitude");
  }
}

/// x' = u − x with y = x + u (direct feedthrough), and metrics of its own: one of each kind.
class Feedthrough final : public Plant {
 public:
  Feedthrough() : Plant("feedthrough", 1, 1, 1, true) {}
  std::vector<std::string> metric_signal_names() const override { return {"x", "positive"}; }
  std::vector<PlantMetric> metrics() const override {
    using S = Statistic;
    return {{"x_mean", "m", "", Better::Neither, 0, S::Mean},
            {"x_std", "m", "", Better::Lower, 0, S::StdDev},
            {"x_min", "m", "", Better::Higher, 0, S::Min},
            {"x_max", "m", "", Better::Lower, 0, S::Max},
            {"x_lo", "m", "", Better::Higher, 0, S::MeanMinus3Std},
            {"x_hi", "m", "", Better::Lower, 0, S::MeanPlus3Std},
            {"x_rms", "m", "", Better::Lower, 0, S::Rms},
            {"x_maxabs", "m", "", Better::Lower, 0, S::MaxAbs},
            {"pos_fraction", "1", "", Better::Lower, 1, S::Fraction},
            {"pos_onsets", "1", "", Better::Lower, 1, S::Onsets}};
  }

 private:
  void do_derivatives(double, ConstSpan x, ConstSpan u, Span dx) const override {
    dx[0] = u[0] - x[0];
  }
  void do_output(double, ConstSpan x, ConstSpan u, Span y) const override { y[0] = x[0] + u[0]; }
  void do_initial_state(Span x0) const override { x0[0] = 0.3; }
  void do_metric_signals(double, ConstSpan x, ConstSpan, Span out) const override {
    out[0] = x[0];
    out[1] = x[0] > 0.0 ? 1.0 : 0.0;
  }
};

TEST(loopFeedthrough, OutputAndMetricsUseTheCurrentCommand) {
  // PI on y = x + u: the recorded y of step k is x_k + u_k with the command computed at k (the
  // sensor measured y with the command of step k − 1, before the controller).
  ClosedLoop loop;
  loop.plant = std::make_shared<Feedthrough>();
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::make_shared<Pi>(PiParams{.kp = 0.5, .ki = 2.0});
  RunSettings s = settings(2.0, 1e-3);
  s.reference = 1.0;
  s.record_states = true;
  const MemorySink out = run_ok(Simulator(std::move(loop), s));
  const auto y = out.column("y"), ym = out.column("y_measured"), x = out.column("plant.x0");
  const auto u = out.column("command");
  for (std::size_t k = 1; k < y.size(); ++k) {
    ASSERT_EQ(y[k], x[k] + u[k]) << "step " << k;
    ASSERT_EQ(ym[k], x[k] + u[k - 1]) << "step " << k;
  }
}

TEST(loopPlantMetrics, EachStatisticOfThePlantsSignals) {
  ClosedLoop loop;
  loop.plant = std::make_shared<Feedthrough>();
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::make_shared<Passive>(PassiveParams{.u0 = -0.5});  // x: 0.3 → −0.5
  RunSettings s = settings(3.0, 1e-3);
  s.t_eval_start_s = 0.2;  // x crosses 0 at t = ln(0.8 / 0.5) = 0.47 s, inside the window
  s.record_states = true;
  RunResult res;
  const MemorySink out = run_ok(Simulator(std::move(loop), s), &res);
  const auto x = out.column("plant.x0");
  double n = 0, sum = 0, sum2 = 0, lo = 1e9, hi = -1e9, maxabs = 0, pos = 0, onsets = 0;
  bool was = false;
  for (std::size_t k = 200; k < x.size(); ++k, ++n) {
    sum += x[k], sum2 += x[k] * x[k], lo = std::min(lo, x[k]), hi = std::max(hi, x[k]);
    maxabs = std::max(maxabs, std::fabs(x[k]));
    const bool on = x[k] > 0.0;
    pos += on, onsets += on && !was, was = on;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  const Metrics& m = res.metrics;
  ASSERT_EQ(m.plant_names.size(), 10u);
  EXPECT_NEAR(m.value("x_mean"), mean, 1e-12);
  EXPECT_NEAR(m.value("x_std"), sd, 1e-9);
  EXPECT_EQ(m.value("x_min"), lo);
  EXPECT_EQ(m.value("x_max"), hi);
  EXPECT_NEAR(m.value("x_lo"), mean - 3 * sd, 1e-9);
  EXPECT_NEAR(m.value("x_hi"), mean + 3 * sd, 1e-9);
  EXPECT_NEAR(m.value("x_rms"), std::sqrt(sum2 / n), 1e-12);
  EXPECT_EQ(m.value("x_maxabs"), maxabs);
  EXPECT_EQ(m.value("pos_fraction"), pos / n);
  EXPECT_EQ(m.value("pos_onsets"), onsets);
  EXPECT_GT(pos, 0.0);  // x crosses 0 within the window: the flag statistics mean something
  EXPECT_LT(pos, n);
  EXPECT_TRUE(std::isnan(m.value("no_such_metric")));
  EXPECT_EQ(m.value("max_abs_error"), m.max_abs_error);
  ClosedLoop again;
  again.plant = std::make_shared<Feedthrough>();
  again.actuator = std::make_shared<IdealGain>();
  again.controller = std::make_shared<Passive>();
  const auto desc = Simulator(std::move(again), settings(1.0, 1e-3)).metric_descriptions();
  EXPECT_EQ(desc.size(), metric_infos().size() + 10);
  EXPECT_EQ(desc.back().name, "pos_onsets");
  EXPECT_EQ(desc.back().better, Better::Lower);
}

TEST(loopReaching, CountsFromReachFrom) {
  // The overdamped free response of the mass-spring-damper from x = 1 towards r = 0.
  ClosedLoop loop;
  loop.plant = std::make_shared<MassSpringDamper>(
      MassSpringDamperParams{.damping_N_s_per_m = 20.0, .stiffness_N_per_m = 10.0, .x0_m = 1.0});
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::make_shared<Passive>(PassiveParams{.u0 = 0.0});
  RunSettings s = settings(20.0, 1e-3);
  s.reach_band = 0.05;
  const double from_start = Simulator(loop, s).run().metrics.reaching_time_s;
  s.reach_from_s = 2.0;
  const double from_2 = Simulator(loop, s).run().metrics.reaching_time_s;
  EXPECT_GT(from_start, 2.0);
  EXPECT_NEAR(from_2, from_start - 2.0, 1e-9);
}

TEST(loopChatter, SmoothPiRunHasNoChatteringFrequency) {
  // A well-damped PI step response on the mass-spring-damper: no oscillation, no peak.
  ClosedLoop loop;
  loop.plant = std::make_shared<MassSpringDamper>(
      MassSpringDamperParams{.damping_N_s_per_m = 20.0, .stiffness_N_per_m = 100.0});
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::make_shared<Pi>(PiParams{.kp = 50.0, .ki = 500.0});
  RunSettings s = settings(10.0, 1e-3);
  s.reference = 0.01;
  const RunResult r = Simulator(std::move(loop), s).run();
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(std::isnan(r.metrics.chatter_frequency_hz)) << r.metrics.chatter_frequency_hz;
  // The same loop with a relay chatters at a clear frequency.
  ClosedLoop relay = double_integrator_loop(smc(2.0));
  relay.surface = std::make_shared<LinearSurface>(LinearSurfaceParams{.c = {1.5, 1.0}});
  relay.controller_slot.sample_period_s = 1e-2;
  RunSettings rs = settings(10.0, 1e-3);
  rs.t_eval_start_s = 5.0;
  const RunResult c = Simulator(std::move(relay), rs).run();
  EXPECT_TRUE(std::isfinite(c.metrics.chatter_frequency_hz)) << c.metrics.chatter_frequency_hz;
}

}  // namespace
}  // namespace vsclab

// The chattering predictions (analysis/predictions.h) against simulation of the same loops at
// a small step: the LPRS within 1 % in frequency and 2 % in amplitude for the relay, the
// harmonic balance within 10 % and 25 % wherever its filtering check passes (and the check
// failing where the prediction is off), the exact sampled orbit against a loop whose chattering
// comes from the sampling alone. Suites are named analysis* (`ctest -R analysis`).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "analysis_support.h"
#include "vsclab/controllers/first_order_smc.h"
#include "vsclab/controllers/suboptimal_2vsc.h"
#include "vsclab/controllers/super_twisting.h"
#include "vsclab/core/actuators/second_order.h"
#include "vsclab/core/analysis/lprs.h"
#include "vsclab/core/analysis/predictions.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/filters/integrator.h"
#include "vsclab/core/surfaces/linear_surface.h"
#include "vsclab/plants/double_integrator.h"
#include "vsclab/plants/mass_spring_damper.h"
#include "vsclab/plants/pantograph.h"

namespace example {
void register_twisting(vsclab::Catalog& catalog);  // examples/custom_controller/twisting.cpp
}

namespace vsclab {
namespace {

using analysis::Predictions;

/// A loop, its run settings and the simulated steady oscillation of σ.
struct Case {
  std::string name;
  ClosedLoop loop;
  RunSettings run;
  double t_from = 0.0;  ///< start of the steady window [s]

  Case(std::string n, RunSettings r, double from) : name(std::move(n)), run(r), t_from(from) {}
  Measured simulate() const {
    const MemorySink out = run_ok(Simulator(loop, run));
    return measure(out, "sigma", t_from);
  }
};

void report(const std::string& c, const std::string& by, double w, double a, const Measured& s,
            const std::string& note = "") {
  fmt::print("| {} | {} | {:.5g} | {:.5g} | {:+.2f} % | {:.5g} | {:.5g} | {:+.2f} % | {} |\n", c,
             by, w, s.omega_rad_s, 100.0 * (w - s.omega_rad_s) / s.omega_rad_s, a, s.amplitude,
             100.0 * (a - s.amplitude) / s.amplitude, note);
}

RunSettings run(double t_end, double h, std::int64_t decimation = 1) {
  RunSettings s = settings(t_end, h);
  s.decimation = decimation;
  return s;
}

std::shared_ptr<const Surface> error_surface() { return std::make_shared<ErrorSurface>(); }

/// The law → lag τ = 0.1 → ideal actuator → m ẍ + 2 ẋ + 100 x = u, σ = x: relative degree
/// three, a lightly damped resonance at 10 rad/s.
Case lag_msd(std::shared_ptr<const Controller> law, const std::string& name) {
  Case c(name, run(20.0, 1e-4), 10.0);
  c.loop.plant = std::make_shared<MassSpringDamper>(MassSpringDamperParams{.x0_m = 0.01});
  c.loop.actuator = std::make_shared<IdealGain>();
  c.loop.filters = {std::make_shared<FirstOrderLag>(FirstOrderLagParams{.tau_s = 0.1})};
  c.loop.controller = std::move(law);
  c.loop.surface = error_surface();
  return c;
}

/// The law → lag τ → double integrator (x0 = (x1, 0)) with the surface `c`: the textbook
/// plant with a first-order actuator.
Case lag_double_integrator(std::shared_ptr<const Controller> law, double tau, std::vector<double> c,
                           double x1, const std::string& name) {
  Case k(name, run(10.0, 1e-5, 10), 5.0);
  k.loop.plant = std::make_shared<DoubleIntegrator>(DoubleIntegratorParams{.x0 = {x1, 0.0}});
  k.loop.actuator = std::make_shared<IdealGain>();
  k.loop.filters = {std::make_shared<FirstOrderLag>(FirstOrderLagParams{.tau_s = tau})};
  k.loop.controller = std::move(law);
  k.loop.surface = std::make_shared<LinearSurface>(LinearSurfaceParams{.c = std::move(c)});
  return k;
}

std::shared_ptr<const Controller> smc(double K, double phi = 0.0) {
  return std::make_shared<FirstOrderSmc>(FirstOrderSmcParams{.K = K, .phi = phi, .u0 = 0.0});
}

/// The harmonic-balance solution nearest the simulated frequency (null if there is none).
const analysis::Oscillation* nearest_harmonic_balance(const Predictions& p, const Measured& s) {
  const analysis::Oscillation* nearest = nullptr;
  auto distance = [&](const analysis::Oscillation& x) {
    return std::fabs(std::log(x.omega_rad_s / s.omega_rad_s));
  };
  for (const analysis::Oscillation& o : p.harmonic_balance)
    if (!nearest || distance(o) < distance(*nearest)) nearest = &o;
  return nearest;
}

/// Prints every solution of the harmonic balance and asserts the one nearest the simulated
/// frequency: stable, and within 10 % and 25 % if its filtering check passes. Returns whether
/// that check passes.
bool check_harmonic_balance(const Case& c, const Predictions& p, const Measured& s) {
  EXPECT_FALSE(p.harmonic_balance.empty()) << c.name;
  for (const analysis::Oscillation& o : p.harmonic_balance)
    report(c.name, "harmonic balance", o.omega_rad_s, o.sigma_amplitude, s,
           fmt::format("filtering {:.3f} {}, {}", o.filtering.ratio,
                       o.filtering.passes ? "passes" : "fails", o.stable ? "stable" : "unstable"));
  const analysis::Oscillation* nearest = nearest_harmonic_balance(p, s);
  if (!nearest) return false;
  EXPECT_TRUE(nearest->stable) << c.name;
  const bool accurate = rel(nearest->omega_rad_s, s.omega_rad_s) <= 0.10 &&
                        rel(nearest->sigma_amplitude, s.amplitude) <= 0.25;
  // The check's promise: where it passes, the prediction is within the tolerances.
  EXPECT_TRUE(!nearest->filtering.passes || accurate) << c.name;
  return nearest->filtering.passes;
}

TEST(analysisPredictions, RelayThroughALagAndAResonance) {
  const Case c = lag_msd(smc(1.0), "relay, lag + msd");
  const Predictions p = analysis::analyse(Simulator(c.loop, c.run));
  const Measured s = c.simulate();
  ASSERT_GE(s.crossings, 10);
  EXPECT_TRUE(check_harmonic_balance(c, p, s));  // this loop filters well
  // The LPRS: the exact orbit, one.
  ASSERT_EQ(p.lprs.size(), 1u);
  const analysis::RelayOscillation& l = p.lprs[0];
  report(c.name, "LPRS", l.omega_rad_s, l.sigma_amplitude, s);
  EXPECT_LT(rel(l.omega_rad_s, s.omega_rad_s), 0.01);
  EXPECT_LT(rel(l.sigma_amplitude, s.amplitude), 0.02);
  EXPECT_EQ(l.command_amplitude, 1.0);
  ASSERT_EQ(l.output_amplitudes.size(), 2u);                      // the position and the velocity
  EXPECT_NEAR(l.output_amplitudes[0], l.sigma_amplitude, 1e-12);  // σ = y_0
  // The velocity's: about ω times the position's (within the orbit's distance from a sine).
  EXPECT_NEAR(l.output_amplitudes[1], l.omega_rad_s * l.output_amplitudes[0],
              0.5 * l.omega_rad_s * l.output_amplitudes[0]);
}

/// The relay with hysteresis b, u = −c h, h switching to +1 when σ rises above b and to −1 when
/// it falls below −b: the LPRS's relay, which no built-in law is. Memory: [h].
class HysteresisRelay final : public Controller {
 public:
  HysteresisRelay(double c, double b)
      : Controller("hysteresis_relay", 1, 1, 1, 0, ControllerInput::SlidingVariable),
        c_(c),
        b_(b) {}

 private:
  void do_reset(const ControllerSample& s, Span m, Span) const override {
    m[0] = s.sigma[0] >= 0.0 ? 1.0 : -1.0;
  }
  void do_sample(const ControllerSample& s, Span m, ConstSpan, Span u) const override {
    if (s.sigma[0] > b_) m[0] = 1.0;
    if (s.sigma[0] < -b_) m[0] = -1.0;
    u[0] = -c_ * m[0];
  }
  double c_, b_;
};

TEST(analysisPredictions, LprsWithHysteresis) {
  const double c = 1.0, b = 0.01;
  Case k = lag_msd(std::make_shared<HysteresisRelay>(c, b), "relay with hysteresis, lag + msd");
  const analysis::LinearPart lp = analysis::linear_part(k.loop, k.run);
  analysis::LprsOptions o;
  o.hysteresis = b;
  const auto orbits = analysis::lprs(lp, c, o);
  ASSERT_EQ(orbits.size(), 1u);
  const analysis::RelayOscillation& l = orbits[0];
  // Boiko's frequency equation, Im J(Ω) = −πb/(4c), with J in closed form (A is invertible).
  const std::complex<double> J = analysis::lprs_point(lp.to_sigma, l.omega_rad_s, lp.delay_s);
  EXPECT_NEAR(J.imag(), -std::numbers::pi * b / (4.0 * c), 1e-9);
  EXPECT_TRUE(std::isfinite(J.real()));
  const Measured s = k.simulate();
  ASSERT_GE(s.crossings, 10);
  report(k.name, "LPRS", l.omega_rad_s, l.sigma_amplitude, s);
  EXPECT_LT(rel(l.omega_rad_s, s.omega_rad_s), 0.01);
  EXPECT_LT(rel(l.sigma_amplitude, s.amplitude), 0.02);
  // The hysteresis slows the orbit down (more lag to make up).
  EXPECT_LT(l.omega_rad_s, analysis::lprs(lp, c)[0].omega_rad_s);
}

TEST(analysisPredictions, BoundaryLayerAboveItsCriticalGain) {
  // K/φ = 100 above the critical gain 1/|W(jω₁₈₀)| ≈ 44: an orbit beyond the layer.
  const Case c = lag_msd(smc(1.0, 0.01), "boundary layer, lag + msd");
  const Predictions p = analysis::analyse(Simulator(c.loop, c.run));
  EXPECT_TRUE(p.lprs.empty());  // not a relay
  const Measured s = c.simulate();
  ASSERT_GE(s.crossings, 10);
  EXPECT_TRUE(check_harmonic_balance(c, p, s));
  EXPECT_GT(p.harmonic_balance[0].sigma_amplitude, 0.01);  // beyond the layer φ
}

TEST(analysisPredictions, SubOptimalOnTheDoubleIntegratorWithALag) {
  // σ = x1 of relative degree two, the lag τ: harmonic balance at ωτ = tan(asin β).
  const double tau = 0.05, beta = 0.9;
  const Case c = lag_double_integrator(
      std::make_shared<Suboptimal2Vsc>(Suboptimal2VscParams{.V = 10.0, .beta = beta}), tau,
      {1.0, 0.0}, 0.01, "2-VSC, lag + double integrator");
  const Predictions p = analysis::analyse(Simulator(c.loop, c.run));
  const Measured s = c.simulate();
  ASSERT_GE(s.crossings, 10);
  EXPECT_TRUE(check_harmonic_balance(c, p, s));
  // Without the hold's small delay the frequency is tan(asin β)/τ.
  EXPECT_NEAR(p.harmonic_balance[0].omega_rad_s * tau, std::tan(std::asin(beta)), 2e-3);
}

TEST(analysisPredictions, TwistingOnTheDoubleIntegratorWithALag) {
  Catalog catalog;
  example::register_twisting(catalog);
  std::shared_ptr<const Controller> law =
      catalog.controllers.create("twisting", {{"r1", ParamValue(10.0)}, {"r2", ParamValue(5.0)}});
  Case c = lag_double_integrator(law, 0.05, {1.0, 0.0}, 0.01, "twisting, lag + double integrator");
  c.run = run(40.0, 1e-4);
  c.t_from = 20.0;
  const Predictions p = analysis::analyse(Simulator(c.loop, c.run));
  const Measured s = c.simulate();
  ASSERT_GE(s.crossings, 10);
  EXPECT_TRUE(check_harmonic_balance(c, p, s));
}

TEST(analysisPredictions, SuperTwistingWithAnActuatorLag) {
  // The textbook σ = x2 + 1.5 x1 (relative degree one) behind a lag: super-twisting chatters.
  const Case c = lag_double_integrator(
      std::make_shared<SuperTwisting>(SuperTwistingParams{.C = 2.0, .u0 = 0.0}), 0.01, {1.5, 1.0},
      0.1, "super-twisting, lag + double integrator");
  const Predictions p = analysis::analyse(Simulator(c.loop, c.run));
  const Measured s = c.simulate();
  ASSERT_GE(s.crossings, 10);
  EXPECT_FALSE(check_harmonic_balance(c, p, s));  // docs/chattering.md: "filtering 0.133 fails"
  // The accuracy docs/chattering.md §7 tabulates for this loop: ω +0.50 %, a +0.22 %, printed to
  // 0.01 %, so |error| < 0.505 % and < 0.225 %; and the filtering ratio 0.133, printed to 0.001.
  const analysis::Oscillation* hb = nearest_harmonic_balance(p, s);
  ASSERT_NE(hb, nullptr);
  EXPECT_LT(rel(hb->omega_rad_s, s.omega_rad_s), 0.00505);
  EXPECT_LT(rel(hb->sigma_amplitude, s.amplitude), 0.00225);
  EXPECT_NEAR(hb->filtering.ratio, 0.133, 0.0005);
}

TEST(analysisPredictions, SampledRelayChattersFromTheSamplingAlone) {
  // The relay straight on ẍ + 20 ẋ + 100 x = u, σ = x (relative degree two, no lag), sampled
  // every 1 ms and integrated at 10 µs: in continuous time it would converge with an ever faster
  // switching; the hold makes an orbit of a few samples. The harmonic balance with the delay T/2
  // finds it where the third harmonic is hardly filtered: its check fails.
  Case c("sampled relay, msd", run(3.0, 1e-5), 2.0);
  c.loop.plant = std::make_shared<MassSpringDamper>(
      MassSpringDamperParams{.damping_N_s_per_m = 20.0, .x0_m = 0.01});
  c.loop.actuator = std::make_shared<IdealGain>();
  c.loop.controller = smc(10.0);
  c.loop.controller_slot.sample_period_s = 1e-3;
  c.loop.surface = error_surface();
  const Predictions p = analysis::analyse(Simulator(c.loop, c.run));
  const Measured s = c.simulate();
  ASSERT_GE(s.crossings, 10);
  EXPECT_FALSE(check_harmonic_balance(c, p, s));
  ASSERT_FALSE(p.sampled.empty());
  const analysis::SampledOrbit* seen = nullptr;
  // Many orbits coexist (N = 2 … 24 here, after the screen drops N = 1); the simulation settles
  // on one of them, from its initial state.
  for (const auto& o : p.sampled) {
    EXPECT_LT(o.spectral_radius, 1.0);
    if (rel(o.omega_rad_s, s.omega_rad_s) < 1e-3) seen = &o;
  }
  ASSERT_NE(seen, nullptr) << "the simulated orbit is not among the predicted ones";
  report(c.name,
         fmt::format("sampled orbit N = {} (of {} found, N = {} … {})", seen->half_period_samples,
                     p.sampled.size(), p.sampled.front().half_period_samples,
                     p.sampled.back().half_period_samples),
         seen->omega_rad_s, seen->sigma_amplitude, s);
  EXPECT_LT(rel(seen->sigma_amplitude, s.amplitude), 0.01);
}

/// A paper test's chain (the 2-VSC with the paper's gains → filters → actuator → saturation
/// f_c ≤ 0 → pantograph) frozen at mid-span, at h = 1e-4 s sampled every step, y_ref = 100 N.
Case frozen_paper_test(const std::string& name, std::shared_ptr<const Actuator> actuator,
                       std::vector<std::shared_ptr<const Filter>> filters, double t_end,
                       double t_from) {
  PantographParams pp;
  pp.v_max_m_s = 0.0;
  pp.s0_m = 30.0;
  Case c(name, run(t_end, 1e-4), t_from);
  c.run.reference = 100.0;
  c.loop.plant = std::make_shared<Pantograph>(pp);
  c.loop.actuator = std::move(actuator);
  c.loop.filters = std::move(filters);
  c.loop.controller =
      std::make_shared<Suboptimal2Vsc>(Suboptimal2VscParams{.V = 3000.0, .beta = 0.9});
  c.loop.saturation = Saturation({.upper = 0.0});
  c.loop.surface = error_surface();
  return c;
}

TEST(analysisPredictions, TestOneFrozenChattersFromTheSamplingAlone) {
  // Paper Test 1 frozen at mid-span: 2-VSC → integrator → ideal actuator → saturation →
  // pantograph, sampled every step h = 1e-4 s, y_ref = 100 N. The chattering is the sampled
  // orbit of half-period N = 2 (the command +V, +V, −V, −V), modulated: W has the integrator, so
  // ρ(Φ) = 1 and the orbit is only neutrally stable; its pattern slips (three equal commands)
  // now and then. The harmonic balance's delay model finds an orbit of 1.4 samples per half-
  // period, where its filtering check fails.
  const Case c = frozen_paper_test("Test 1 frozen at mid-span", std::make_shared<IdealGain>(),
                                   {std::make_shared<Integrator>()}, 3.0, 2.0);
  const Predictions p = analysis::analyse(Simulator(c.loop, c.run));
  const MemorySink out = run_ok(Simulator(c.loop, c.run));
  const Measured s = measure(out, "sigma", c.t_from);
  // The harmonic balance's orbit has 2.7 samples per period, where the hold is no delay: it is
  // dropped (screening.h), as is the sampled orbit N = 1 (2 samples per period); the sampled
  // orbits from N = 2 are kept.
  EXPECT_TRUE(p.harmonic_balance.empty());
  int dropped_hb = 0;
  for (const analysis::DroppedOrbit& d : p.dropped) {
    const double samples_per_period = 2.0 * std::numbers::pi / (d.omega_rad_s * 1e-4);
    report(c.name, fmt::format("dropped {} (N = {})", d.method, d.half_period_samples),
           d.omega_rad_s, d.sigma_amplitude, s, d.reason);
    EXPECT_LT(samples_per_period, 4.0) << d.reason;
    EXPECT_EQ(d.reason.rfind("at the sampling frequency", 0), 0u) << d.reason;
    dropped_hb += d.method == "harmonic_balance" ? 1 : 0;
    if (d.method == "sampled_orbit") {
      EXPECT_EQ(d.half_period_samples, 1);
    }
  }
  EXPECT_EQ(dropped_hb, 1);
  for (const auto& o : p.sampled) EXPECT_GE(o.half_period_samples, 2);
  const analysis::SampledOrbit* two = nullptr;
  for (const auto& o : p.sampled) {
    report(c.name, fmt::format("sampled orbit N = {}", o.half_period_samples), o.omega_rad_s,
           o.sigma_sample_amplitude, s);
    if (o.half_period_samples == 2) two = &o;
  }
  ASSERT_NE(two, nullptr);
  EXPECT_NEAR(two->spectral_radius, 1.0, 1e-9);
  ASSERT_EQ(two->command.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(std::fabs(two->command[k]), 3000.0);
    EXPECT_EQ(two->command[(k + 2) % 4], -two->command[k]);
  }
  // The simulated command follows the pattern of N = 2, u_k = −u_{k−2}, at most samples.
  const auto t = out.column("t"), u = out.column("command");
  int in_pattern = 0, total = 0;
  for (std::size_t k = 2; k < t.size(); ++k) {
    if (t[k] < c.t_from) continue;
    ++total;
    in_pattern += u[k] == -u[k - 2] ? 1 : 0;
  }
  const double fraction = static_cast<double>(in_pattern) / total;
  fmt::print("Test 1 frozen: u_k = -u_(k-2) at {:.1f} % of the steady samples\n", 100 * fraction);
  EXPECT_GT(fraction, 0.8);
}

TEST(analysisPredictions, TestTwoFrozenAtMidSpan) {
  // Paper Test 2 frozen at mid-span: 2-VSC → integrator → pre-filter 0.1 s → wire actuator (6)
  // → saturation → pantograph, h = 1e-4 s sampled every step, y_ref = 100 N. The pre-filter and
  // the actuator filter the third harmonic; the harmonic balance predicts the chattering.
  const Case c =
      frozen_paper_test("Test 2 frozen at mid-span",
                        std::make_shared<SecondOrderActuator>(
                            SecondOrderActuatorParams{.omega_n_rad_s = 508.0354, .zeta = 0.1772}),
                        {std::make_shared<Integrator>(),
                         std::make_shared<FirstOrderLag>(FirstOrderLagParams{.tau_s = 0.1})},
                        8.0, 5.0);
  const Predictions p = analysis::analyse(Simulator(c.loop, c.run));
  const Measured s = c.simulate();
  ASSERT_GE(s.crossings, 10);
  EXPECT_TRUE(check_harmonic_balance(c, p, s));
  // A second solution, at a few rad/s, with an amplitude that the saturation would cut: far
  // from the simulated orbit, and its filtering check fails.
  ASSERT_EQ(p.harmonic_balance.size(), 2u);
  EXPECT_LT(p.harmonic_balance[0].omega_rad_s, 10.0);
  EXPECT_FALSE(p.harmonic_balance[0].filtering.passes);
}

TEST(analysisPredictions, TheMedianPeriodAmplitudeOfAModulatedOscillation) {
  // v = (1 + 0.5 sin 2π·0.1 t) sin 2π·100 t over 10 s: half the peak-to-peak is the envelope's
  // largest, 1.5; each period's amplitude is the envelope there, 1000 values of 1 + 0.5 sin φ
  // with φ spread evenly over one turn, whose median is 1 to within half their spacing near it
  // (0.5 · 2π/1000 / 2 = 0.0016); 100 Hz from the crossings.
  std::vector<double> t, v;
  for (int k = 0; k <= 1'000'000; ++k) {
    t.push_back(1e-5 * k);
    v.push_back((1.0 + 0.5 * std::sin(2.0 * std::numbers::pi * 0.1 * t.back())) *
                std::sin(2.0 * std::numbers::pi * 100.0 * t.back() + 0.3));
  }
  const analysis::SteadyOscillation s = analysis::steady_oscillation(t, v);
  EXPECT_NEAR(s.amplitude, 1.5, 1e-3);
  EXPECT_NEAR(s.median_period_amplitude, 1.0, 0.002);
  EXPECT_NEAR(s.frequency_hz, 100.0, 1e-3);
}

}  // namespace
}  // namespace vsclab

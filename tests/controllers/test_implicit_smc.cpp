// The implicit (backward-Euler) sliding-mode laws, smc1_implicit and super_twisting_implicit:
// the one-step solutions against their derivation (implicit_first_order_smc.h,
// implicit_super_twisting.h), then ladders of the sample period h (= the integration step)
// against the explicit laws on the textbook loop, each asserted with a bound derived in the
// comments (the ladders on the pantograph: test_implicit_smc_pantograph.cpp).
//
// Textbook loop (issue 13): ẋ1 = x2, ẋ2 = u + d, d(t) = sin 2t, σ = x2 + 1.5 x1, x(0) = (1, −2),
// K = 2, window t ∈ [3, 6] s (well after reaching). σ̇ = u + p with the drift
// p = d + 1.5 x2 (g = 1), so over one sample, exactly (u held),
//
//   σ_{k+1} = σ_k + h u_k + δ_k,   δ_k = ∫_{t_k}^{t_k+h} p dt,   |ṗ| = |ḋ + 1.5 (u + d)| ≤ Ṗ.
//
// Perfect gain, |σ_k| ≤ h K (the linear zone): u_k = −σ_k/h, hence σ_{k+1} = δ_k and
//   |σ| ≤ h P + h² Ṗ/2     (P = max |p| on the samples; within a step |p| ≤ P + Ṗ (t − t_k)),
//   |u_{k+1} − u_k| = |δ_k − δ_{k−1}|/h ≤ h Ṗ, so command_tv_per_s ≤ Ṗ,
//   |u_k + p(t_k)| = |∫_{t_{k−1}}^{t_k} (p(t_k) − p) dt| / h ≤ h Ṗ/2 (the equivalent control −p,
//   recovered with a delay of half a sample).
// Nominal gain ĝ: u_k = −σ_k/(h ĝ), σ_{k+1} = a σ_k + δ_k with a = 1 − 1/ĝ. For |a| < 1
// (ĝ > 1/2) e_k = σ_k − δ_{k−1}/(1 − a) obeys e_{k+1} = a e_k + a (δ_{k−1} − δ_k)/(1 − a), so
//   σ = (ĝ/g) δ ± E,  E = |a| h² Ṗ / ((1 − a)(1 − |a|)):  a bias of σ by the factor ĝ/g;
// at ĝ = 1/2 (a = −1) nothing damps the alternating mode: the chattering returns
// (TextbookHalvedGainBringsTheChatteringBack gives the loop's exact eigenvalues).
// Explicit relay: σ_k ≤ 0 ⇒ σ_{k+1} ≤ h (K + D), D = max |δ_k|/h, and each sample of one sign
// moves σ by at least h (K − D) towards 0; a run of one sign lasts at most
// R = ⌊(K + D)/(K − D)⌋ + 1 samples and each sign change moves u by 2K, so over N samples
//   command_tv_per_s ≥ 2K (N/R − 2) / ((N − 1) h) ≈ 2K/(R h)  (relay_tv_bound()).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "../core/sim_support.h"
#include "implicit_smc_test_support.h"
#include "vsclab/controllers/first_order_smc.h"
#include "vsclab/controllers/implicit_first_order_smc.h"
#include "vsclab/controllers/implicit_super_twisting.h"
#include "vsclab/controllers/super_twisting.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/sign.h"
#include "vsclab/core/sources/sine_source.h"
#include "vsclab/core/surfaces/linear_surface.h"
#include "vsclab/plants/double_integrator.h"

namespace vsclab {
namespace {

constexpr double kK = 2.0;                   // the switching gain of the textbook loop
constexpr double kWindow = 3.0, kEnd = 6.0;  // the textbook window [s]
const std::vector<double> kSteps{1e-2, 5e-3, 2.5e-3, 1.25e-3};

/// The command of `c` for one σ sampled with period T.
double command(const Controller& c, double sigma, double T, Span memory = {}) {
  const double y[] = {sigma}, r[] = {0.0}, s[] = {sigma};
  double u[1];
  c.sample({0.0, T, y, r, s}, memory, ConstSpan(), u);
  return u[0];
}

TEST(ImplicitSmc, IsTheProjectionInsideAndAtTheSwitchingBoundary) {
  // T g K = 0.1 · 4 · 0.5 = 0.2: the linear zone |σ| ≤ 0.2.
  const double T = 0.1, g = 4.0, K = 0.5, u0 = 0.25;
  const ImplicitFirstOrderSmc c({.K = K, .g = g, .u0 = u0});
  EXPECT_DOUBLE_EQ(command(c, 0.0, T), u0);
  EXPECT_DOUBLE_EQ(command(c, 0.05, T), u0 - 0.05 / (T * g));  // inside: lands on σ = 0
  EXPECT_DOUBLE_EQ(command(c, -0.15, T), u0 + 0.15 / (T * g));
  EXPECT_DOUBLE_EQ(command(c, 0.2, T), u0 - K);  // the boundary: both branches agree
  EXPECT_DOUBLE_EQ(command(c, -0.2, T), u0 + K);
  EXPECT_DOUBLE_EQ(command(c, 0.7, T), u0 - K);  // outside: the relay
  EXPECT_DOUBLE_EQ(command(c, -3.0, T), u0 + K);
  // The predicted σ_{k+1} = σ_k + T g (u − u0) solves σ' + T g K Sgn(σ') ∋ σ_k.
  for (double sigma : {-0.7, -0.2, -0.05, 0.0, 0.13, 0.2, 0.45}) {
    const double next = sigma + T * g * (command(c, sigma, T) - u0);
    if (std::fabs(sigma) <= T * g * K)
      EXPECT_NEAR(next, 0.0, 1e-15) << sigma;
    else
      EXPECT_NEAR(next, sigma - T * g * K * sgn(sigma), 1e-15) << sigma;
  }
  // The sample period is the law's: a longer T widens the linear zone.
  EXPECT_DOUBLE_EQ(command(c, 0.7, 0.5), u0 - 0.7 / (0.5 * g));
}

/// σ = x2 of the double integrator ẋ2 = g u: the nominal model itself, no perturbation.
MemorySink run_nominal(const std::shared_ptr<const Controller>& c, double g, double sigma0,
                       double h, double T) {
  ClosedLoop loop;
  loop.plant =
      std::make_shared<DoubleIntegrator>(DoubleIntegratorParams{.gain = g, .x0 = {0.0, sigma0}});
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = c;
  loop.controller_slot.sample_period_s = T;
  loop.surface = std::make_shared<LinearSurface>(LinearSurfaceParams{.c = {0.0, 1.0}});
  return run_ok(Simulator(std::move(loop), settings(20 * T, h)));
}

TEST(ImplicitSmc, ZeroesSigmaInOneSampleWithAPerfectModel) {
  // g = 3, K = 2, T = 0.01 (sampled every 4 integration steps): T g K = 0.06.
  const double g = 3.0, K = 2.0, T = 0.01, u0 = 0.0;
  for (double sigma0 : {0.06, -0.04, 0.001}) {  // |σ0| ≤ T g K: on the surface after one sample
    const MemorySink out = run_nominal(smc1_implicit(K, g, u0), g, sigma0, T / 4, T);
    const auto sigma = out.column("sigma"), u = out.column("command");
    EXPECT_DOUBLE_EQ(u[0], -sigma0 / (T * g)) << sigma0;
    for (std::size_t k = 4; k < sigma.size(); ++k) ASSERT_NEAR(sigma[k], 0.0, 1e-16) << k;
    for (std::size_t k = 4; k < u.size(); ++k) ASSERT_NEAR(u[k], 0.0, 1e-13) << k;  // no switching
  }
  // From |σ0| = 3.5 T g K: three relay samples of −T g K each, then zero at the fourth.
  const MemorySink out = run_nominal(smc1_implicit(K, g, u0), g, 3.5 * T * g * K, T / 4, T);
  const auto sigma = out.column("sigma");
  for (int j = 1; j <= 3; ++j) EXPECT_NEAR(sigma[4 * j], (3.5 - j) * T * g * K, 1e-15) << j;
  EXPECT_NEAR(sigma[16], 0.0, 1e-15);
  // The explicit relay on the same model never lands: it alternates ±T g K/2 around σ = 0.
  const auto explicit_sigma = run_nominal(smc1(K, u0), g, 0.03, T / 4, T).column("sigma");
  for (std::size_t k = 4; k < explicit_sigma.size(); k += 4)
    EXPECT_NEAR(std::fabs(explicit_sigma[k]), 0.03, 1e-14) << k;
}

TEST(ImplicitSmc, RefusesANonPositiveOrNonFiniteGain) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double g : {0.0, -1.0, std::nan(""), inf}) {
    try {
      ImplicitFirstOrderSmc({.K = 1.0, .g = g, .u0 = 0.0});
      ADD_FAILURE() << "g = " << g << " was accepted";
    } catch (const ParamError& e) {
      EXPECT_EQ(e.key(), "g");
      EXPECT_EQ(e.component(), "smc1_implicit");
    }
  }
  EXPECT_THROW(ImplicitFirstOrderSmc({.K = 0.0, .g = 1.0, .u0 = 0.0}), ParamError);
}

ImplicitSuperTwistingParams sta_params(double lambda, double alpha, double g, double u0) {
  ImplicitSuperTwistingParams p;
  p.lambda = lambda, p.alpha = alpha, p.g = g, p.u0 = u0;
  return p;
}

TEST(ImplicitSuperTwisting, StepSolvesItsGeneralizedEquation) {
  // T = 0.1, g = 2, λ = 1.5, α = 3: a = T g λ = 0.3, b = T² g α = 0.06.
  const double T = 0.1, g = 2.0, lambda = 1.5, alpha = 3.0, u0 = -1.0;
  const ImplicitSuperTwisting c(sta_params(lambda, alpha, g, u0));
  const double a = T * g * lambda, b = T * T * g * alpha;
  for (double sigma : {-1.0, -0.2, -0.01, 0.0, 0.03, 0.3, 2.0})
    for (double w : {-0.5, 0.0, 0.1, 1.0}) {
      double m[] = {w};
      const double v = command(c, sigma, T, m) - u0, w_next = m[0];
      const double z = sigma + T * g * w, next = sigma + T * g * v;  // σ̃_{k+1}
      const double s = (w - w_next) / (T * alpha);                   // the selection of Sgn(σ̃)
      SCOPED_TRACE(fmt::format("sigma = {}, w = {}, z = {}", sigma, w, z));
      EXPECT_LE(std::fabs(s), 1.0 + 1e-12);
      if (std::fabs(z) <= b) {  // the discrete sliding set: σ̃ = 0, b s = z
        EXPECT_NEAR(next, 0.0, 1e-15);
        EXPECT_NEAR(v, w_next, 1e-14);  // v = −λ·0 + w_{k+1}
        EXPECT_NEAR(w_next, -sigma / (T * g), 1e-14);
        EXPECT_NEAR(b * s, z, 1e-14);
        continue;
      }
      // σ̃ = sgn(z) r²: r from the law at k + 1, v = −λ r sgn σ̃ + w_{k+1} (r ≥ 0), and the
      // equation s (r² + a r + b) = z with s = sgn z.
      EXPECT_EQ(s, sgn(z));
      const double r = (w_next - v) * s / lambda;
      EXPECT_GE(r, 0.0);
      const double tol = 1e-14 * (1.0 + std::fabs(z));  // rounding of u − u0 and of σ + T g v
      EXPECT_NEAR(next, s * r * r, tol);
      EXPECT_NEAR(s * (r * r + a * r + b), z, tol);
    }
  // By hand: w = 0, σ = r² + a r + b with r = 0.5 (σ = 0.25 + 0.15 + 0.06 = 0.46):
  // σ̃ = 0.25, w' = −T α = −0.3, v = −λ r + w' = −1.05.
  double m[] = {0.0};
  EXPECT_NEAR(command(c, 0.46, T, m), u0 - 1.05, 1e-14);
  EXPECT_NEAR(m[0], -0.3, 1e-15);
  // The two branches meet at |z| = b: the command is continuous in σ there.
  double m1[] = {0.0}, m2[] = {0.0};
  EXPECT_NEAR(command(c, b * (1 - 1e-9), T, m1), command(c, b * (1 + 1e-9), T, m2), 1e-7);
}

TEST(ImplicitSuperTwisting, SharesTheGainRuleAndRefusesBadParameters) {
  ImplicitSuperTwistingParams p = sta_params(0.0, 0.0, 1.0, 0.0);
  p.C = 4.0;
  const ImplicitSuperTwisting c(p);
  EXPECT_DOUBLE_EQ(c.lambda(), 1.5 * 2.0);
  EXPECT_DOUBLE_EQ(c.alpha(), 1.1 * 4.0);
  for (double g : {0.0, -657.9}) {
    p.g = g;
    try {
      ImplicitSuperTwisting{p};
      ADD_FAILURE() << "g = " << g << " was accepted";
    } catch (const ParamError& e) {
      EXPECT_EQ(e.key(), "g");
    }
  }
  p.g = 1.0, p.alpha = -1.0;
  EXPECT_THROW(ImplicitSuperTwisting{p}, ParamError);
}

// ---------------------------------------------------------------------------------------------
// Ladders

/// One textbook run, reduced to what the bounds of the header need (over the window).
struct Rung {
  double h = 0.0;
  Metrics m;
  double P = 0.0;     ///< max |p| = |d + 1.5 x2| on the samples, from one step before the window
  double Pdot = 0.0;  ///< Ṗ = 2 + 1.5 (max |u_k + d_k| + 2h) ≥ |ḋ + 1.5 (u + d)|
  double D = 0.0;     ///< max |δ_k| / h
  double eq_rms = 0.0, eq_max = 0.0;  ///< RMS and max of u + d + 1.5 x2 over the window
  double N = 0.0;                     ///< samples in the window
  bool in_sliding_set = true;         ///< super_twisting_implicit: u_k = w_{k+1} at every sample
  double alt_first = 0.0, alt_last = 0.0;  ///< max |σ_{k+1} − σ_k| in the window's first, last s
};

MemorySink record_textbook(std::shared_ptr<const Controller> c, double h, RunResult& res) {
  ClosedLoop loop;
  loop.plant = std::make_shared<DoubleIntegrator>(DoubleIntegratorParams{.x0 = {1.0, -2.0}});
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::move(c);
  loop.surface = std::make_shared<LinearSurface>(LinearSurfaceParams{.c = {1.5, 1.0}});
  loop.input_disturbance = {std::make_shared<SineSource>(
      SineSourceParams{.amplitude = 1.0, .frequency_hz = 1.0 / std::numbers::pi})};  // sin 2t
  RunSettings s = settings(kEnd, h);
  s.t_eval_start_s = kWindow;
  s.record_states = true;  // the controller memory (w of the super-twisting)
  return run_ok(Simulator(std::move(loop), s), &res);
}

Rung run_textbook(std::shared_ptr<const Controller> c, double h) {
  RunResult res;
  const MemorySink out = record_textbook(std::move(c), h, res);
  Rung r{.h = h, .m = res.metrics};
  const auto t = out.column("t"), u = out.column("command"), d = out.column("d_input");
  const auto x2 = out.column("y_1"), sigma = out.column("sigma");
  const bool sta = std::ranges::find(out.columns, "memory.w") != out.columns.end();
  const auto w = sta ? out.column("memory.w") : std::vector<double>{};
  double sum2 = 0.0, ud = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < kWindow - 1.5 * h) continue;
    r.P = std::max(r.P, std::fabs(d[k] + 1.5 * x2[k]));
    ud = std::max(ud, std::fabs(u[k] + d[k]));
    if (t[k] < kWindow - 1e-9) continue;
    const double e = u[k] + d[k] + 1.5 * x2[k];
    sum2 += e * e, r.N += 1.0, r.eq_max = std::max(r.eq_max, std::fabs(e));
    if (sta && u[k] != w[k]) r.in_sliding_set = false;
    if (k + 1 == t.size()) continue;
    const double jump = std::fabs(sigma[k + 1] - sigma[k]);
    if (t[k] < kWindow + 1.0) r.alt_first = std::max(r.alt_first, jump);
    if (t[k] >= kEnd - 1.0) r.alt_last = std::max(r.alt_last, jump);
  }
  r.eq_rms = std::sqrt(sum2 / r.N);
  r.Pdot = 2.0 + 1.5 * (ud + 2.0 * h);
  r.D = drift_bound(t, sigma, out.column("plant_input"), h, 1.0, 0.0, kWindow - 1.5 * h);
  return r;
}

std::vector<Rung> ladder(const std::function<std::shared_ptr<const Controller>()>& make) {
  std::vector<Rung> out;
  for (double h : kSteps) out.push_back(run_textbook(make(), h));
  return out;
}

/// Observed orders of `f` along a ladder: each within ±0.3 of `expected`.
template <class F>
void expect_order(const std::vector<Rung>& l, F f, double expected, const char* what) {
  for (std::size_t i = 0; i + 1 < l.size(); ++i)
    EXPECT_NEAR(order(f(l[i]), f(l[i + 1])), expected, 0.3) << what << " at h = " << l[i].h;
}

void print_rungs(const char* title, const std::vector<Rung>& l) {
  fmt::print("{}\n  {:>9} {:>11} {:>6} {:>12} {:>6} {:>11} {:>9} {:>8}\n", title, "h", "max|sigma|",
             "order", "tv_per_s", "order", "rms(u+p)", "max|s|/hP", "P_dot");
  for (std::size_t i = 0; i < l.size(); ++i) {
    const Rung& r = l[i];
    const bool next = i + 1 < l.size();
    fmt::print(
        "  {:>9.3g} {:>11.4g} {:>6} {:>12.4g} {:>6} {:>11.4g} {:>9.4f} {:>8.4f}\n", r.h,
        r.m.max_abs_sigma,
        next ? fmt::format("{:.2f}", order(r.m.max_abs_sigma, l[i + 1].m.max_abs_sigma)) : "",
        r.m.command_tv_per_s,
        next ? fmt::format("{:.2f}", order(r.m.command_tv_per_s, l[i + 1].m.command_tv_per_s)) : "",
        r.eq_rms, r.m.max_abs_sigma / (r.h * r.P), r.Pdot);
  }
}

TEST(ImplicitSmcLadder, TextbookPerfectGainStopsSwitching) {
  const auto ex = ladder([] { return smc1(kK, 0.0); });
  const auto im = ladder([] { return smc1_implicit(kK, 1.0, 0.0); });
  print_rungs("textbook, smc1 (explicit), K = 2", ex);
  print_rungs("textbook, smc1_implicit, K = 2, g = 1 (perfect)", im);
  for (std::size_t i = 0; i < kSteps.size(); ++i) {
    const Rung &e = ex[i], &r = im[i];
    const double h = r.h;
    SCOPED_TRACE(fmt::format("h = {}", h));
    // Implicit: in the linear zone at every sample, σ_{k+1} = δ_k, the command smooth.
    EXPECT_LT(r.m.max_abs_sigma, h * kK);
    EXPECT_LE(r.m.max_abs_sigma, h * r.P + h * h * r.Pdot / 2);
    EXPECT_GE(r.m.max_abs_sigma, h * r.P - h * h * r.Pdot / 2);
    EXPECT_LE(r.m.command_tv_per_s, r.Pdot);
    EXPECT_LE(r.eq_max, h * r.Pdot / 2);  // u = −d − 1.5 x2 to within h Ṗ/2
    // Explicit: the relay's band and its switching.
    ASSERT_LT(e.D, kK);
    EXPECT_LE(e.m.max_abs_sigma, h * (kK + e.D));
    const double tv_min = relay_tv_bound(kK, kK, e.D, 2 * kK, e.N, h);
    EXPECT_GE(e.m.command_tv_per_s, tv_min);
    EXPECT_GE(e.eq_rms, kK - e.P);  // |±K + p| ≥ K − |p|: no equivalent control without a filter
    // Hence the ratio of the total variations is at least tv_min / Ṗ ∝ 1/h.
    const double ratio = e.m.command_tv_per_s / r.m.command_tv_per_s;
    EXPECT_GE(ratio, tv_min / r.Pdot);
    fmt::print("  h = {:.3g}: tv ratio explicit/implicit = {:.1f} (asserted >= {:.1f})\n", h, ratio,
               tv_min / r.Pdot);
  }
  expect_order(
      ex, [](const Rung& r) { return r.m.max_abs_sigma; }, 1.0, "explicit max|sigma|");
  expect_order(
      im, [](const Rung& r) { return r.m.max_abs_sigma; }, 1.0, "implicit max|sigma|");
  expect_order(
      im, [](const Rung& r) { return r.eq_rms; }, 1.0, "implicit rms(u + p)");
  expect_order(
      ex, [](const Rung& r) { return 1.0 / r.m.command_tv_per_s; }, 1.0, "explicit 1/tv");
}

TEST(ImplicitSmcLadder, TextbookWrongButStableGainBiasesSigmaByTheGainRatio) {
  // ĝ > g/2: |a| = |1 − g/ĝ| < 1, σ = (ĝ/g) δ ± E (header): no switching, σ scaled by ĝ/g.
  for (double g_hat : {2.0, 0.6}) {
    const auto im = ladder([g_hat] { return smc1_implicit(kK, g_hat, 0.0); });
    print_rungs(fmt::format("textbook, smc1_implicit, g_hat = {} g", g_hat).c_str(), im);
    const double a = 1.0 - 1.0 / g_hat;
    for (const Rung& r : im) {
      const double h = r.h, E = std::fabs(a) * h * h * r.Pdot / ((1 - a) * (1 - std::fabs(a)));
      SCOPED_TRACE(fmt::format("g_hat = {}, h = {}", g_hat, h));
      EXPECT_LT(r.m.max_abs_sigma, h * g_hat * kK);  // the linear zone of the nominal model
      EXPECT_LE(r.m.max_abs_sigma, g_hat * (h * r.P + h * h * r.Pdot / 2) + E);
      EXPECT_GE(r.m.max_abs_sigma, g_hat * (h * r.P - h * h * r.Pdot / 2) - E);
      // |Δσ| ≤ h² Ṗ / (1 − |a|), u = −σ/(h ĝ): the command stays smooth.
      EXPECT_LE(r.m.command_tv_per_s, r.Pdot / (g_hat * (1 - std::fabs(a))));
    }
    expect_order(
        im, [](const Rung& r) { return r.m.max_abs_sigma; }, 1.0, "max|sigma|");
  }
}

TEST(ImplicitSmcLadder, TextbookHalvedGainBringsTheChatteringBack) {
  // The sampled loop with u_k = −σ_k/(h ĝ) in (x1, x2) is x⁺ = [[1 − 0.75h/ĝ, h − h/(2ĝ)],
  // [−1.5/ĝ, 1 − 1/ĝ]] x: an eigenvalue leaves the unit disc through −1 exactly at ĝ = g/2, for
  // every h. At ĝ = g/2 the eigenvalues are 1 − 1.5 h (the surface's e^{−1.5 t}) and −1: the
  // alternating mode left by the reaching neither grows nor decays, and the command chatters
  // by ±A/(h ĝ), far above the smooth law's total variation bound Ṗ.
  const auto half = ladder([] { return smc1_implicit(kK, 0.5, 0.0); });
  print_rungs("textbook, smc1_implicit, g_hat = 0.5 g", half);
  for (const Rung& r : half) {
    SCOPED_TRACE(fmt::format("h = {}", r.h));
    EXPECT_GT(r.m.command_tv_per_s, 10.0 * r.Pdot);
    EXPECT_NEAR(r.alt_last / r.alt_first, 1.0, 0.05);  // undamped (a stable law: |a|^(1/h)/s)
    fmt::print("  h = {:.3g}: max|sigma_(k+1) - sigma_k| first second {:.4g}, last {:.4g}\n", r.h,
               r.alt_first, r.alt_last);
  }
  // ĝ < g/2 (|a| = 1.22): the linear zone repels, the law is the explicit relay again.
  const auto ex = ladder([] { return smc1(kK, 0.0); });
  const auto low = ladder([] { return smc1_implicit(kK, 0.45, 0.0); });
  print_rungs("textbook, smc1_implicit, g_hat = 0.45 g", low);
  for (std::size_t i = 0; i < kSteps.size(); ++i)
    EXPECT_GE(low[i].m.command_tv_per_s, 0.9 * ex[i].m.command_tv_per_s) << kSteps[i];
}

TEST(ImplicitSuperTwistingLadder, TextbookStaysInTheDiscreteSlidingSet) {
  // C = 4: λ = 3, α = 4.4 for both laws. In the set σ̃ = 0, z_k = δ_{k−1} − δ_{k−2}, |z_k| ≤ h² Ṗ
  // ≤ h² g α = b: the set is invariant while Ṗ ≤ g α, and there σ_{k+1} = δ_k as for smc1_implicit.
  auto params = [] {
    ImplicitSuperTwistingParams p = sta_params(0.0, 0.0, 1.0, 0.0);
    p.C = 4.0;
    return p;
  };
  const auto im = ladder([&] { return std::make_shared<ImplicitSuperTwisting>(params()); });
  const auto ex = ladder([] {
    SuperTwistingParams p;
    p.C = 4.0, p.u0 = 0.0;
    return std::make_shared<SuperTwisting>(p);
  });
  print_rungs("textbook, super_twisting (explicit), C = 4", ex);
  print_rungs("textbook, super_twisting_implicit, C = 4, g = 1", im);
  const double alpha = ImplicitSuperTwisting(params()).alpha();
  for (const Rung& r : im) {
    const double h = r.h;
    SCOPED_TRACE(fmt::format("h = {}", h));
    ASSERT_LT(r.Pdot, alpha);  // the condition of the set's invariance
    EXPECT_TRUE(r.in_sliding_set);
    EXPECT_LE(r.m.max_abs_sigma, h * r.P + h * h * r.Pdot / 2);
    EXPECT_GE(r.m.max_abs_sigma, h * r.P - h * h * r.Pdot / 2);
    EXPECT_LE(r.m.command_tv_per_s, r.Pdot);
  }
  // First order for the implicit law, second order for the explicit one (issue 13's ladder).
  expect_order(
      im, [](const Rung& r) { return r.m.max_abs_sigma; }, 1.0, "implicit max|sigma|");
  expect_order(
      ex, [](const Rung& r) { return r.m.max_abs_sigma; }, 2.0, "explicit max|sigma|");
}

}  // namespace
}  // namespace vsclab

// The implicit first-order law (smc1_implicit) against the explicit relay on the pantograph of
// Test 1's chain: ladders of the sample period T with the perfect and wrong nominal gains, each
// asserted with a bound derived in the header comment of test_implicit_smc.cpp.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "../core/sim_support.h"
#include "implicit_smc_test_support.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/simulator.h"
#include "vsclab/plants/pantograph.h"

namespace vsclab {
namespace {

// ---------------------------------------------------------------------------------------------
// Pantograph, Test 1's chain: smc1 → ideal actuator → saturation f_c ≤ 0 → pantograph, σ = λ − 100
// N, K = 50 N, u0 = −40 N (the static wire force), g = C·B1 = b1/m2; 2 s (0 → 70 km/h), window
// t ≥ 1 s. With σ > 0 the relay commands u0 − K = −90 N (f_c − u0 = −K); with σ < 0 it commands
// u0 + K = +10 N, clipped to f_c = 0 (f_c − u0 = −u0 = 40 N).

constexpr double kPantoK = 50.0, kPantoU0 = -40.0;

struct PantoRung {
  double T = 0.0;
  Metrics m;
  double D = 0.0;        ///< max drift of σ per sample [N of wire force] (drift_bound)
  double N = 0.0;        ///< samples in the window
  double mean_fc = 0.0;  ///< mean wire force f_c over the window [N]
};

PantoRung run_pantograph(std::shared_ptr<const Controller> c, double T) {
  ClosedLoop loop;
  loop.plant = std::make_shared<Pantograph>();
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::move(c);
  loop.saturation = Saturation({.upper = 0.0});
  RunSettings s = settings(2.0, T);
  s.reference = 100.0;
  s.t_eval_start_s = 1.0;
  s.record_aux = false;
  RunResult res;
  const MemorySink out = run_ok(Simulator(std::move(loop), s), &res);
  const auto t = out.column("t"), y = out.column("y"), f = out.column("plant_input");
  std::vector<double> sigma(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) sigma[k] = y[k] - 100.0;
  PantoRung r{.T = T, .m = res.metrics};
  r.D = drift_bound(t, sigma, f, T, Pantograph().cb1(), kPantoU0, 1.0 - 1.5 * T);
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= 1.0 - 1e-9) r.mean_fc += f[k], r.N += 1.0;
  r.mean_fc /= r.N;
  return r;
}

TEST(ImplicitSmcLadder, PantographTestOneChain) {
  const double g = Pantograph().cb1();
  std::vector<PantoRung> ex, im;
  for (double T : {1e-4, 5e-5, 2.5e-5}) {
    ex.push_back(run_pantograph(smc1(kPantoK, kPantoU0), T));
    im.push_back(run_pantograph(smc1_implicit(kPantoK, g, kPantoU0), T));
  }
  fmt::print("pantograph, Test 1's chain, K = 50 N, g = C B1 = {:.2f} 1/s\n", g);
  fmt::print("  {:>8} {:>12} {:>12} {:>11} {:>11} {:>8} {:>8} {:>9} {:>9} {:>8}\n", "T",
             "ex max|s|", "im max|s|", "ex tv/s", "im tv/s", "ex sat", "im sat", "ex f_c", "im f_c",
             "ex D");
  for (std::size_t i = 0; i < ex.size(); ++i)
    fmt::print(
        "  {:>8.3g} {:>12.4g} {:>12.4g} {:>11.4g} {:>11.4g} {:>8.3f} {:>8.3f} {:>9.3f} "
        "{:>9.3f} {:>8.3f}\n",
        ex[i].T, ex[i].m.max_abs_sigma, im[i].m.max_abs_sigma, ex[i].m.command_tv_per_s,
        im[i].m.command_tv_per_s, ex[i].m.saturation_fraction, im[i].m.saturation_fraction,
        ex[i].mean_fc, im[i].mean_fc, ex[i].D);
  for (std::size_t i = 0; i < ex.size(); ++i) {
    const PantoRung &e = ex[i], &r = im[i];
    const double T = r.T;
    SCOPED_TRACE(fmt::format("T = {}", T));
    // Implicit: never leaves its linear zone (no switching), never reaches the saturation.
    EXPECT_LT(r.m.max_abs_sigma, T * g * kPantoK);
    EXPECT_EQ(r.m.saturation_fraction, 0.0);
    // Explicit: the relay's band and its switching (header, with k_down = K, k_up = −u0).
    ASSERT_LT(e.D, -kPantoU0);
    EXPECT_LE(e.m.max_abs_sigma, T * g * (kPantoK + e.D));
    EXPECT_GE(e.m.command_tv_per_s, relay_tv_bound(kPantoK, -kPantoU0, e.D, 2 * kPantoK, e.N, T));
    EXPECT_GT(e.m.saturation_fraction, 0.0);  // the +10 N half of the relay is clipped
    // The relay's bound is 2K (2N/(R+ + R−) − 2)/((N − 1) T) ≈ 6.7e5 N/s at T = 1e-4 (R+ = 1,
    // R− = 2) and grows as 1/T; the implicit law's is the variation of the equivalent control
    // (a few N/s, converging below): four orders of magnitude at least.
    EXPECT_GT(e.m.command_tv_per_s / r.m.command_tv_per_s, 1e4);
  }
  for (std::size_t i = 0; i + 1 < ex.size(); ++i) {
    SCOPED_TRACE(fmt::format("T = {}", ex[i].T));
    // Both bands are first order in T.
    EXPECT_NEAR(order(ex[i].m.max_abs_sigma, ex[i + 1].m.max_abs_sigma), 1.0, 0.3);
    EXPECT_NEAR(order(im[i].m.max_abs_sigma, im[i + 1].m.max_abs_sigma), 1.0, 0.3);
    // The implicit command is the equivalent control one sample late: its variation converges
    // as T → 0 (that of the wire force the plant needs), while the relay's grows as 1/T.
    EXPECT_NEAR(im[i].m.command_tv_per_s / im[i + 1].m.command_tv_per_s, 1.0, 0.1);
    EXPECT_NEAR(order(ex[i].m.command_tv_per_s, ex[i + 1].m.command_tv_per_s), -1.0, 0.3);
    // The relay's mean wire force (its duty cycle) is the equivalent control that the implicit
    // law outputs directly: the two means meet at first order in T.
    EXPECT_NEAR(order(std::fabs(ex[i].mean_fc - im[i].mean_fc),
                      std::fabs(ex[i + 1].mean_fc - im[i + 1].mean_fc)),
                1.0, 0.3);
  }
}

TEST(ImplicitSmcLadder, PantographWrongGain) {
  // In its linear zone the law is u = u0 − σ/(T ĝ): ĝ = 2 g doubles the bias of σ up to O(T)
  // (σ ≈ (ĝ/g) ∫ drift, header) and stays smooth; ĝ = g/2 puts the sampled loop at the stability
  // limit (the eigenvalue 1 − g/ĝ = −1 of the textbook loop), where the plant's other modes
  // decide: here the alternation grows, more so the smaller T, and the chattering returns.
  const double g = Pantograph().cb1();
  std::vector<double> bias_error;
  double tv_half_prev = 0.0;
  fmt::print(
      "pantograph, Test 1's chain, smc1_implicit with a wrong g_hat\n  {:>8} {:>14} {:>14} "
      "{:>12} {:>12} {:>12}\n",
      "T", "max|s| g_hat=g", "max|s| g_hat=2g", "tv/s g_hat=g", "tv/s 2g", "tv/s g/2");
  for (double T : {1e-4, 5e-5, 2.5e-5}) {
    const PantoRung r = run_pantograph(smc1_implicit(kPantoK, g, kPantoU0), T);
    const PantoRung twice = run_pantograph(smc1_implicit(kPantoK, 2 * g, kPantoU0), T);
    const PantoRung half = run_pantograph(smc1_implicit(kPantoK, g / 2, kPantoU0), T);
    fmt::print("  {:>8.3g} {:>14.4g} {:>14.4g} {:>12.4g} {:>12.4g} {:>12.4g}\n", T,
               r.m.max_abs_sigma, twice.m.max_abs_sigma, r.m.command_tv_per_s,
               twice.m.command_tv_per_s, half.m.command_tv_per_s);
    SCOPED_TRACE(fmt::format("T = {}", T));
    EXPECT_LT(twice.m.max_abs_sigma, T * 2 * g * kPantoK);                   // no switching
    EXPECT_NEAR(twice.m.command_tv_per_s / r.m.command_tv_per_s, 1.0, 0.1);  // smooth
    bias_error.push_back(2.0 - twice.m.max_abs_sigma / r.m.max_abs_sigma);
    EXPECT_GT(half.m.command_tv_per_s, r.m.command_tv_per_s);
    EXPECT_GT(half.m.command_tv_per_s, tv_half_prev);  // grows as T shrinks
    tv_half_prev = half.m.command_tv_per_s;
  }
  // The bias factor tends to ĝ/g = 2 at first order in T.
  for (std::size_t i = 0; i + 1 < bias_error.size(); ++i)
    EXPECT_NEAR(order(bias_error[i], bias_error[i + 1]), 1.0, 0.3) << i;
}

}  // namespace
}  // namespace vsclab
